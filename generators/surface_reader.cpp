#include "generators/surface_reader.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "generators/polygon_soup_reader.h"
#include "reference/mesh/errors.h"

namespace hexproof::generators {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

// Sends std::cerr to a string while it lives. Surfaces are read on one thread (the Python
// binding holds the GIL), so nothing else writes to std::cerr meanwhile.
class CerrTo {
 public:
  explicit CerrTo(std::ostringstream& to) : old_(std::cerr.rdbuf(to.rdbuf())) {}
  ~CerrTo() { std::cerr.rdbuf(old_); }
  CerrTo(const CerrTo&) = delete;
  CerrTo& operator=(const CerrTo&) = delete;

 private:
  std::streambuf* old_;
};

// A closed surface has every edge on exactly two polygons. Otherwise an InputError at the first
// polygon (in file order) with an edge on one polygon only, or else on three or more, saying how
// many such edges there are.
void require_closed(const PolygonSoup& soup) {
  struct Side {
    std::uint32_t a, b;  // the edge's points, a < b
    std::uint32_t polygon;
    std::uint32_t from, to;  // as the polygon runs
  };
  std::vector<Side> sides;
  sides.reserve(soup.corners.size());
  for (std::size_t p = 0; p < soup.polygon_count(); ++p) {
    const std::size_t begin = soup.polygon_start[p], n = soup.size_of(p);
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t from = soup.corners[begin + k], to = soup.corners[begin + (k + 1) % n];
      sides.push_back({std::min(from, to), std::max(from, to), static_cast<std::uint32_t>(p), from, to});
    }
  }
  std::sort(sides.begin(), sides.end(),
            [](const Side& x, const Side& y) { return std::tie(x.a, x.b, x.polygon) < std::tie(y.a, y.b, y.polygon); });
  std::size_t open = 0, crowded = 0;
  const Side* first_open = nullptr;
  const Side* first_crowded = nullptr;
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i;
    while (j < sides.size() && sides[j].a == sides[i].a && sides[j].b == sides[i].b) ++j;
    if (j - i == 1) {
      ++open;
      if (!first_open || sides[i].polygon < first_open->polygon) first_open = &sides[i];
    } else if (j - i > 2) {
      ++crowded;
      if (!first_crowded || sides[i].polygon < first_crowded->polygon) first_crowded = &sides[i];
    }
    i = j;
  }
  const auto edge = [&](const Side& s) {
    return "the edge from " + point_text(soup, s.from) + " to " + point_text(soup, s.to) + " of polygon " +
           std::to_string(s.polygon + 1);
  };
  if (first_open) {
    throw InputError(soup.position_of(first_open->polygon) + "the surface is not closed: " + std::to_string(open) +
                     (open == 1 ? " edge lies" : " edges lie") + " on one polygon only, " +
                     (open == 1 ? "" : "for example ") + edge(*first_open));
  }
  if (first_crowded) {
    throw InputError(soup.position_of(first_crowded->polygon) + "the surface is not a closed manifold: " +
                     std::to_string(crowded) + (crowded == 1 ? " edge lies" : " edges lie") +
                     " on three or more polygons, " + (crowded == 1 ? "" : "for example ") + edge(*first_crowded));
  }
}

}  // namespace

TriangleSurface read_surface(const std::filesystem::path& path) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  SoupFormat format{};
  if (soup_format_of(path, format)) {
    const PolygonSoup soup = read_polygon_soup(path, format);
    require_closed(soup);
    points.reserve(soup.point_count());
    for (std::size_t v = 0; v < soup.point_count(); ++v) {
      points.emplace_back(soup.points[3 * v], soup.points[3 * v + 1], soup.points[3 * v + 2]);
    }
    polygons.reserve(soup.polygon_count());
    for (std::size_t p = 0; p < soup.polygon_count(); ++p) {
      polygons.emplace_back(soup.corners.begin() + soup.polygon_start[p],
                            soup.corners.begin() + soup.polygon_start[p + 1]);
    }
  } else {
    // Other formats CGAL reads (.ply, .vtp, .ts ...), without line numbers. CGAL says what
    // went wrong on std::cerr: that goes into the error instead.
    std::ostringstream said;
    bool read = false;
    {
      const CerrTo capture(said);
      read = CGAL::IO::read_polygon_soup(path.string(), points, polygons);
    }
    if (!read || points.empty()) {
      std::string why = said.str();
      why = why.substr(0, why.find('\n'));
      throw ParseError::in_file(path.string(),
                                "cannot read a surface (.off, .obj and .stl are read by hexproof, other formats such "
                                "as .ply by CGAL, which could not read this one" +
                                    (why.empty() ? std::string() : ": " + why) + ")");
    }
  }
  // Points where the surface is not a manifold (two cones touching at their tips) are doubled.
  PMP::orient_polygon_soup(points, polygons);
  CGAL::Surface_mesh<Point> mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (!CGAL::is_closed(mesh)) throw InputError(path.string() + ": the surface is not closed");
  PMP::triangulate_faces(mesh);
  TriangleSurface s;
  std::vector<std::uint32_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  for (auto v : mesh.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(s.points.size() / 3);
    const Point& p = mesh.point(v);
    s.points.insert(s.points.end(), {p.x(), p.y(), p.z()});
  }
  for (auto f : mesh.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k < 3) t[k] = index[v.idx()];
      ++k;
    }
    if (k != 3) throw InternalError(path.string() + ": a face is not a triangle after triangulation");
    s.triangles.push_back(t);
  }
  return s;
}

}  // namespace hexproof::generators
