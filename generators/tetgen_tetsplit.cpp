#include "generators/tetgen_tetsplit.h"

#include <tetgen.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "generators/tets_to_hexes.h"
#include "reference/common/union_find.h"
#include "reference/mesh/errors.h"

namespace hexproof::generators {

double largest_enclosed_volume(const TriangleSurface& surface) {
  // The divergence theorem per connected piece: a sixth of the sum of its triangles' triple
  // products. Each piece is taken on its own, since a piece facing inward would cancel another.
  const std::size_t n = surface.points.size() / 3;
  detail::UnionFind pieces(n);
  for (const auto& t : surface.triangles) {
    pieces.unite(t[0], t[1]);
    pieces.unite(t[0], t[2]);
  }
  std::vector<double> six_v(n, 0.0);  // by the piece's root
  const auto p = [&](std::uint32_t i) { return &surface.points[3 * std::size_t{i}]; };
  for (const auto& t : surface.triangles) {
    const double *a = p(t[0]), *b = p(t[1]), *c = p(t[2]);
    six_v[pieces.find(t[0])] +=
        a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  double largest = 0;
  for (double v : six_v) largest = std::max(largest, std::abs(v) / 6);
  return largest;
}

namespace {
// `value` rounded up to 3 significant digits, so that printing it with %.3g never gives less.
double round_up_3_digits(double value) {
  const double scale = std::pow(10.0, std::floor(std::log10(value)) - 2);
  return std::ceil(value / scale) * scale;
}
}  // namespace

HexMesh tetsplit(const TriangleSurface& surface, const TetgenOptions& options) {
  // Below 1 the bound can be out of reach, and TetGen then refines for ever (0.9 on the
  // sphere never ends); its own guarantee starts at 2, and 1 is met in practice.
  if (options.max_radius_edge > 0 && options.max_radius_edge < 1) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "tetsplit: a radius-edge bound of %g may never be met (TetGen would not stop); use 0 (no quality "
                  "refinement) or at least 1",
                  options.max_radius_edge);
    throw UsageError(text);
  }
  // Every tet holds at most the volume bound, and the largest piece of the solid at least is
  // meshed, so TetGen makes at least its volume / bound tets: refused here when their hexes
  // could not be numbered, rather than after TetGen has spent the memory and the hours on them.
  if (options.max_volume > 0) {
    const double volume = largest_enclosed_volume(surface);
    const double least_hexes = 4 * volume / options.max_volume;
    if (!(least_hexes <= static_cast<double>(kMaxHexes))) {
      char text[256];
      std::snprintf(text, sizeof text,
                    "tetsplit: a volume bound of %g asks for at least %.3g tetrahedra in a solid of volume %g, "
                    "more than hexproof's limit of %zu hexes allows (4 per tet); this check passes a bound of at "
                    "least %.3g",
                    options.max_volume, least_hexes / 4, volume, kMaxHexes,
                    round_up_3_digits(4 * volume / static_cast<double>(kMaxHexes)));
      throw UsageError(text);
    }
  }
  tetgenio in, out;  // tetgenio frees its arrays with delete[]: allocate them with new[]
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(surface.points.size() / 3);
  in.pointlist = new REAL[surface.points.size()];
  for (std::size_t i = 0; i < surface.points.size(); ++i) in.pointlist[i] = surface.points[i];
  in.numberoffacets = static_cast<int>(surface.triangles.size());
  in.facetlist = new tetgenio::facet[surface.triangles.size()];
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    tetgenio::facet& f = in.facetlist[t];
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    f.numberofholes = 0;
    f.holelist = nullptr;
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) f.polygonlist[0].vertexlist[k] = static_cast<int>(surface.triangles[t][k]);
  }
  // p: piecewise linear complex, Q: quiet, q: quality, a: volume bound.
  std::string switches = "pQ";
  char buf[64];
  if (options.max_radius_edge > 0) {
    std::snprintf(buf, sizeof buf, "q%.6g", options.max_radius_edge);
    switches += buf;
  }
  if (options.max_volume > 0) {
    std::snprintf(buf, sizeof buf, "a%.6g", options.max_volume);
    switches += buf;
  }
  std::vector<char> sw(switches.begin(), switches.end());
  sw.push_back('\0');
  try {
    tetrahedralize(sw.data(), &in, &out);
  } catch (int code) {
    throw InputError("TetGen failed (code " + std::to_string(code) + "): the surface may be open or self-intersecting");
  }
  if (out.numberoftetrahedra <= 0) throw InputError("TetGen produced no tetrahedra");
  std::vector<double> points(out.pointlist, out.pointlist + 3 * out.numberofpoints);
  std::vector<std::uint32_t> tets(4 * static_cast<std::size_t>(out.numberoftetrahedra));
  for (std::size_t t = 0; t < static_cast<std::size_t>(out.numberoftetrahedra); ++t) {
    for (int k = 0; k < 4; ++k)
      tets[4 * t + k] = static_cast<std::uint32_t>(out.tetrahedronlist[t * out.numberofcorners + k]);
  }
  return split_tets(points, tets);
}

}  // namespace hexproof::generators
