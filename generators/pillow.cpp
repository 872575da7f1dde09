#include "generators/pillow.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "generators/smooth.h"
#include "reference/mesh/errors.h"
#include "reference/mesh/ids.h"
#include "reference/topology/topology.h"
#include "validators/geometric_checks.h"

using namespace hexproof::validators;

namespace hexproof::generators {
namespace {

// Moving the inner copies towards the average centroid of their shrink-set hexes is right on
// fine meshes but can leave a coarse, curved or concave shrink set (a ring of six hexes, the
// re-entrant corner of a polycube): the average lies outside, and a hex folds or goes flat.
// The copies of such hexes are moved instead straight inwards, against the average outward
// normal of their pillowed quads, by `inset` times their shortest edge, and that step is halved
// while a hex at them stays non-positive. Copies whose hexes were all positive keep their
// place (so meshes that were fine stay byte-identical).
void repair_inner_copies(const HexMesh& mesh, const Topology& topo, const std::vector<HalfFace>& quads,
                         const std::vector<std::uint32_t>& copy_of, double inset, HexMesh& out) {
  const Topology result = Topology::build(out);
  const std::size_t nv = mesh.vertex_count();
  std::vector<std::uint32_t> bad;
  auto collect_bad = [&](const std::vector<std::uint32_t>& hexes) {
    bad.clear();
    for (std::uint32_t h : hexes) {
      if (!(hex_geometry(hex_points(out, HexId(h))).scaled_jacobian > 0)) bad.push_back(h);
    }
  };
  std::vector<std::uint32_t> touched;  // hexes at some inner copy
  for (auto v = static_cast<std::uint32_t>(nv); v < out.vertex_count(); ++v) {
    for (std::uint32_t h : result.vertex_hexes(VertexId(v))) touched.push_back(h);
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  collect_bad(touched);
  if (bad.empty()) return;

  // Inward directions (minus the sum of the outward area vectors of the pillowed quads at the
  // vertex) and step lengths, by original vertex.
  std::vector<double> inward(3 * nv, 0.0), step(nv, 1e300);
  for (HalfFace hf : quads) {
    const auto hex = mesh.hex(hf.hex());
    Point3 c[4];
    for (int k = 0; k < 4; ++k) c[k] = mesh.point(VertexId(hex[cell::kFaceVertices[hf.local()][k]]));
    const double a[3] = {c[2].x - c[0].x, c[2].y - c[0].y, c[2].z - c[0].z};
    const double b[3] = {c[3].x - c[1].x, c[3].y - c[1].y, c[3].z - c[1].z};
    const double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t v = hex[cell::kFaceVertices[hf.local()][k]];
      for (int d = 0; d < 3; ++d) inward[3 * v + d] -= n[d];
    }
  }
  for (VertexId v : mesh.vertices()) {
    if (copy_of[v.value] == kNone) continue;
    for (std::uint32_t h : topo.vertex_hexes(v)) {
      const auto hv = mesh.hex(HexId(h));
      for (const auto& e : cell::kEdgeVertices) {
        if (hv[e[0]] != v.value && hv[e[1]] != v.value) continue;
        const Point3 p = mesh.point(VertexId(hv[e[0]])), q = mesh.point(VertexId(hv[e[1]]));
        step[v.value] = std::min(step[v.value], std::hypot(p.x - q.x, p.y - q.y, p.z - q.z));
      }
    }
    const double len = std::hypot(inward[3 * v.value], inward[3 * v.value + 1], inward[3 * v.value + 2]);
    for (int d = 0; d < 3; ++d) inward[3 * v.value + d] = len > 0 ? inward[3 * v.value + d] / len : 0.0;
  }
  std::vector<std::uint32_t> original(out.vertex_count() - nv);  // inner copy -> original vertex
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (copy_of[v] != kNone) original[copy_of[v] - nv] = v;
  }
  std::vector<double> scale(original.size(), 0.0);  // 0: still at the centroid placement
  std::vector<std::uint32_t> movers;
  for (int round = 0; round < 12 && !bad.empty(); ++round) {
    movers.clear();
    for (std::uint32_t h : bad) {
      for (std::uint32_t w : out.hex(HexId(h))) {
        if (w >= nv) movers.push_back(w);
      }
    }
    std::sort(movers.begin(), movers.end());
    movers.erase(std::unique(movers.begin(), movers.end()), movers.end());
    for (std::uint32_t w : movers) {
      double& f = scale[w - nv];
      f = f == 0 ? 1.0 : f * 0.5;
      const std::uint32_t v = original[w - nv];
      for (int d = 0; d < 3; ++d) {
        out.coords[3 * std::size_t{w} + d] = mesh.coords[3 * v + d] + f * inset * step[v] * inward[3 * v + d];
      }
    }
    collect_bad(touched);
  }
}

// Removes from `offset` its components along the unit normals of the boundary faces at v
// (orthonormalised, near-parallel ones skipped): on a flat boundary the move stays in the plane,
// along a straight boundary edge it stays on the edge, at a boundary corner it vanishes.
void slide_along_boundary(const HexMesh& mesh, const Topology& topo, std::uint32_t v, double* offset) {
  double basis[3][3];
  int dims = 0;
  for (std::uint32_t h : topo.vertex_hexes(VertexId(v))) {
    for (int f = 0; f < 6 && dims < 3; ++f) {
      if (!topo.face_on_boundary(topo.hex_face(HexId(h), f))) continue;
      const auto& fv = cell::kFaceVertices[f];
      const auto hv = mesh.hex(HexId(h));
      if (hv[fv[0]] != v && hv[fv[1]] != v && hv[fv[2]] != v && hv[fv[3]] != v) continue;
      Point3 c[4];
      for (int k = 0; k < 4; ++k) c[k] = mesh.point(VertexId(hv[fv[k]]));
      const double a[3] = {c[2].x - c[0].x, c[2].y - c[0].y, c[2].z - c[0].z};
      const double b[3] = {c[3].x - c[1].x, c[3].y - c[1].y, c[3].z - c[1].z};
      double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
      for (int i = 0; i < dims; ++i) {
        const double dot = n[0] * basis[i][0] + n[1] * basis[i][1] + n[2] * basis[i][2];
        for (int d = 0; d < 3; ++d) n[d] -= dot * basis[i][d];
      }
      const double len = std::hypot(n[0], n[1], n[2]);
      const double size = std::hypot(a[0], a[1], a[2]) * std::hypot(b[0], b[1], b[2]);
      if (!(len > 1e-6 * size)) continue;  // parallel to a normal already taken
      for (int d = 0; d < 3; ++d) basis[dims][d] = n[d] / len;
      ++dims;
    }
  }
  for (int i = 0; i < dims; ++i) {
    const double dot = offset[0] * basis[i][0] + offset[1] * basis[i][1] + offset[2] * basis[i][2];
    for (int d = 0; d < 3; ++d) offset[d] -= dot * basis[i][d];
  }
}

// The pillowed quads, as the shrink-set half-face facing out of the shrink set (boundary faces
// of the shrink set too when `boundary_quads`).
std::vector<HalfFace> pillowed_quads(const Topology& topo, const std::vector<std::uint8_t>& shrink,
                                     bool boundary_quads) {
  std::vector<HalfFace> quads;
  for (FaceId f : topo.faces()) {
    const auto hf = topo.face_halffaces(f);
    if (hf.size() == 1) {
      if (boundary_quads && shrink[hf[0].hex().value]) quads.push_back(hf[0]);
    } else if (hf.size() == 2 && shrink[hf[0].hex().value] != shrink[hf[1].hex().value]) {
      quads.push_back(shrink[hf[0].hex().value] ? hf[0] : hf[1]);
    }
  }
  return quads;
}

// Adds to `out` an inner copy of every vertex of the quads, numbered in increasing original id,
// moved by `inset` towards the mean centre of its shrink-set hexes; returns vertex -> copy
// (0xFFFFFFFF where none).
std::vector<std::uint32_t> add_inner_copies(const HexMesh& mesh, const Topology& topo,
                                            const std::vector<std::uint8_t>& shrink,
                                            const std::vector<HalfFace>& quads, const PillowOptions& options,
                                            HexMesh& out) {
  const std::size_t nv = mesh.vertex_count();
  std::vector<std::uint32_t> copy_of(nv, 0xFFFFFFFFu);
  for (HalfFace hf : quads) {
    for (VertexId v : topo.face_vertices(topo.hex_face(hf.hex(), hf.local()))) copy_of[v.value] = 0;
  }
  std::vector<double> centre(3 * nv, 0.0);
  std::vector<std::uint32_t> count(nv, 0);
  for (HexId h : mesh.hexes()) {
    if (!shrink[h.value]) continue;
    double c[3] = {0, 0, 0};
    for (std::uint32_t v : mesh.hex(h)) {
      for (int d = 0; d < 3; ++d) c[d] += mesh.coords[3 * v + d] / 8.0;
    }
    for (std::uint32_t v : mesh.hex(h)) {
      if (copy_of[v] == 0xFFFFFFFFu) continue;
      for (int d = 0; d < 3; ++d) centre[3 * v + d] += c[d];
      ++count[v];
    }
  }
  for (VertexId v : mesh.vertices()) {
    if (copy_of[v.value] == 0xFFFFFFFFu) continue;
    copy_of[v.value] = static_cast<std::uint32_t>(out.vertex_count());
    double offset[3];
    for (int d = 0; d < 3; ++d) {
      const double x = mesh.coords[3 * v.value + d];
      offset[d] = options.inset * (centre[3 * v.value + d] / count[v.value] - x);
    }
    // Without the boundary quads the copy of a boundary vertex stays on the boundary (it is a
    // corner of the shrink set's own boundary quads): slide it along the boundary faces there.
    if (!options.boundary_quads && topo.vertex_on_boundary(v)) slide_along_boundary(mesh, topo, v.value, offset);
    const double* x = &mesh.coords[3 * std::size_t{v.value}];
    out.add_vertex(x[0] + offset[0], x[1] + offset[1], x[2] + offset[2]);
  }
  return copy_of;
}

// The shrink-set hexes moved onto the inner copies, and a new hex behind each quad: the inner
// copy as its bottom, the original quad as its top (the quad's outward order keeps the new hex
// positively oriented).
void add_pillow_hexes(const HexMesh& mesh, const std::vector<std::uint8_t>& shrink,
                      const std::vector<HalfFace>& quads, const std::vector<std::uint32_t>& copy_of, HexMesh& out) {
  out.hex_vertices = mesh.hex_vertices;
  for (std::uint32_t h = 0; h < mesh.hex_count(); ++h) {
    if (!shrink[h]) continue;
    for (int i = 0; i < 8; ++i) {
      std::uint32_t& v = out.hex_vertices[8 * std::size_t{h} + i];
      if (copy_of[v] != 0xFFFFFFFFu) v = copy_of[v];
    }
  }
  for (HalfFace hf : quads) {
    const auto hex = mesh.hex(hf.hex());
    std::array<std::uint32_t, 8> v{};
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t outer = hex[cell::kFaceVertices[hf.local()][k]];
      v[k] = copy_of[outer];
      v[4 + k] = outer;
    }
    out.add_hex(v);
  }
}

// Smooths the inner copies (vertices from `first_copy` on) that are not on the boundary.
void smooth_inner_copies(HexMesh& out, std::size_t first_copy, int passes) {
  const Topology result = Topology::build(out);
  std::vector<std::uint32_t> inner;
  for (auto v = static_cast<std::uint32_t>(first_copy); v < out.vertex_count(); ++v) {
    if (!result.vertex_on_boundary(VertexId(v))) inner.push_back(v);
  }
  smooth_vertices(out, result, inner, passes);
}

}  // namespace

HexMesh pillow(const HexMesh& mesh, const std::vector<std::uint8_t>& shrink, const PillowOptions& options,
               std::vector<std::uint32_t>* inner_copy_of) {
  if (shrink.size() != mesh.hex_count()) throw UsageError("pillow: shrink flags must have one entry per hex");
  if (!(options.inset > 0 && options.inset < 1)) throw UsageError("pillow: the inset must be in (0, 1)");
  if (options.smooth_passes < 0) throw UsageError("pillow: the smoothing passes must be >= 0");
  const Topology topo = Topology::build(mesh);
  if (!topo.is_manifold()) throw InputError("pillow: the mesh is not manifold");

  const std::vector<HalfFace> quads = pillowed_quads(topo, shrink, options.boundary_quads);
  HexMesh out;
  out.coords = mesh.coords;
  const std::vector<std::uint32_t> copy_of = add_inner_copies(mesh, topo, shrink, quads, options, out);
  add_pillow_hexes(mesh, shrink, quads, copy_of, out);
  repair_inner_copies(mesh, topo, quads, copy_of, options.inset, out);
  if (inner_copy_of) *inner_copy_of = copy_of;
  if (options.smooth_passes > 0) smooth_inner_copies(out, mesh.vertex_count(), options.smooth_passes);
  return out;
}

std::size_t pillowed_quad_count(const HexMesh& mesh, const std::vector<std::uint8_t>& shrink, bool boundary_quads) {
  if (shrink.size() != mesh.hex_count())
    throw UsageError("pillow: shrink flags must have one entry per hex");
  return pillowed_quads(Topology::build(mesh), shrink, boundary_quads).size();
}

HexMesh pad(const HexMesh& mesh, double inset) {
  return pillow(mesh, std::vector<std::uint8_t>(mesh.hex_count(), 1), {true, inset, 0});
}

}  // namespace hexproof::generators
