#include "generators/dice.h"

#include <array>
#include <stdexcept>

#include "reference/dual/fine_dual.h"
#include "reference/mesh/errors.h"
#include "reference/topology/topology.h"

namespace hexproof {
namespace {

using u32 = std::uint32_t;

struct P3 {
  double x, y, z;
};
P3 lerp(const P3& a, const P3& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
}

}  // namespace

std::uint32_t sheet_of_edge(const HexMesh& mesh, std::uint32_t a, std::uint32_t b) {
  for (std::uint32_t v : {a, b}) {
    if (v >= mesh.vertex_count()) {
      throw UsageError("vertex " + std::to_string(v) + " does not exist: the mesh has " +
                                  std::to_string(mesh.vertex_count()) + " vertices, numbered from 0");
    }
  }
  const Topology topo = Topology::build(mesh);
  const FineDual dual = FineDual::build(topo);
  for (u32 e = 0; e < topo.edge_count(); ++e) {
    const auto v = topo.edge_vertices(EdgeId(e));
    if ((v[0].value == a && v[1].value == b) || (v[0].value == b && v[1].value == a))
      return dual.sheet_of_edge(EdgeId(e));
  }
  throw UsageError("vertices " + std::to_string(a) + " and " + std::to_string(b) +
                              " are not joined by an edge");
}

HexMesh dice(const HexMesh& mesh, std::uint32_t k, const std::vector<std::uint8_t>& diced_in) {
  if (k == 0) throw UsageError("dice: k must be positive");
  const Topology topo = Topology::build(mesh);
  if (!topo.is_manifold()) throw InputError("dice: the mesh is not manifold");
  const FineDual dual = FineDual::build(topo);
  std::vector<std::uint8_t> diced = diced_in;
  if (diced.empty()) diced.assign(dual.sheet_count(), 1);
  if (diced.size() != dual.sheet_count()) throw UsageError("dice: one flag per sheet expected");
  const std::size_t ne = topo.edge_count(), nf = topo.face_count(), nh = mesh.hex_count();
  auto split = [&](u32 sheet) { return diced[sheet] ? k : 1u; };
  auto point = [&](u32 v) { return P3{mesh.coords[3 * v], mesh.coords[3 * v + 1], mesh.coords[3 * v + 2]}; };

  HexMesh out;
  out.coords = mesh.coords;
  // Edge points, from the smaller end to the larger.
  std::vector<u32> edge_first(ne), edge_n(ne);
  for (u32 e = 0; e < ne; ++e) {
    edge_n[e] = split(dual.sheet_of_edge(EdgeId(e)));
    edge_first[e] = static_cast<u32>(out.vertex_count());
    const auto ends = topo.edge_vertices(EdgeId(e));
    for (u32 i = 1; i < edge_n[e]; ++i) {
      const P3 p = lerp(point(ends[0].value), point(ends[1].value), static_cast<double>(i) / edge_n[e]);
      out.add_vertex(p.x, p.y, p.z);
    }
  }
  // Face points in the frame of face_vertices(f): u along corner 0 -> 1, v along 0 -> 3.
  std::vector<u32> face_first(nf), face_nu(nf), face_nv(nf);
  for (u32 f = 0; f < nf; ++f) {
    const auto fe = topo.face_edges(FaceId(f));
    face_nu[f] = edge_n[fe[0].value];
    face_nv[f] = edge_n[fe[3].value];
    face_first[f] = static_cast<u32>(out.vertex_count());
    const auto c = topo.face_vertices(FaceId(f));
    for (u32 j = 1; j < face_nv[f]; ++j) {
      for (u32 i = 1; i < face_nu[f]; ++i) {
        const double s = static_cast<double>(i) / face_nu[f], t = static_cast<double>(j) / face_nv[f];
        const P3 p =
            lerp(lerp(point(c[0].value), point(c[1].value), s), lerp(point(c[3].value), point(c[2].value), s), t);
        out.add_vertex(p.x, p.y, p.z);
      }
    }
  }
  std::size_t total_hexes = 0;
  for (u32 h = 0; h < nh; ++h) {
    std::size_t n = 1;
    for (int a = 0; a < 3; ++a) n *= split(dual.sheet_of_slot(HexId(h), a));
    total_hexes += n;
  }
  if (total_hexes > kMaxHexes) throw std::length_error("dice: the result would have too many hexes");
  out.hex_vertices.reserve(8 * total_hexes);

  for (u32 h = 0; h < nh; ++h) {
    const auto hv = mesh.hex(HexId(h));
    const u32 n[3] = {split(dual.sheet_of_slot(HexId(h), 0)), split(dual.sheet_of_slot(HexId(h), 1)),
                      split(dual.sheet_of_slot(HexId(h), 2))};
    const u32 interior_first = static_cast<u32>(out.vertex_count());
    // Interior points, trilinear.
    P3 corner[8];
    for (int c = 0; c < 8; ++c) corner[c] = point(hv[c]);
    for (u32 z = 1; z < n[2]; ++z)
      for (u32 y = 1; y < n[1]; ++y)
        for (u32 x = 1; x < n[0]; ++x) {
          const double s = static_cast<double>(x) / n[0], t = static_cast<double>(y) / n[1],
                       r = static_cast<double>(z) / n[2];
          const P3 bottom = lerp(lerp(corner[0], corner[1], s), lerp(corner[3], corner[2], s), t);
          const P3 top = lerp(lerp(corner[4], corner[5], s), lerp(corner[7], corner[6], s), t);
          const P3 p = lerp(bottom, top, r);
          out.add_vertex(p.x, p.y, p.z);
        }
    // Global id of lattice point (x, y, z) of this hex.
    auto id = [&](u32 x, u32 y, u32 z) -> u32 {
      const u32 c[3] = {x, y, z};
      int at_end[3];
      int inner = 0;
      for (int a = 0; a < 3; ++a) {
        at_end[a] = c[a] == 0 ? 0 : c[a] == n[a] ? 1 : -1;
        inner += at_end[a] < 0;
      }
      // Local corner index of an extreme point (x, y, z in {0, n}).
      auto corner_of = [&](int ex, int ey, int ez) {
        static constexpr int kCorner[2][2][2] = {{{0, 4}, {3, 7}}, {{1, 5}, {2, 6}}};  // [x][y][z]
        return kCorner[ex][ey][ez];
      };
      if (inner == 0) return hv[corner_of(at_end[0], at_end[1], at_end[2])];
      if (inner == 3) return interior_first + (x - 1) + (n[0] - 1) * ((y - 1) + (n[1] - 1) * (z - 1));
      if (inner == 1) {
        int axis = 0;
        while (at_end[axis] >= 0) ++axis;
        int lo[3] = {at_end[0], at_end[1], at_end[2]}, hi[3] = {at_end[0], at_end[1], at_end[2]};
        lo[axis] = 0;
        hi[axis] = 1;
        const u32 a = hv[corner_of(lo[0], lo[1], lo[2])], b = hv[corner_of(hi[0], hi[1], hi[2])];
        int le = 0;  // the local edge from corner a to corner b
        for (int e = 0; e < 12; ++e) {
          if ((hv[cell::kEdgeVertices[e][0]] == a && hv[cell::kEdgeVertices[e][1]] == b) ||
              (hv[cell::kEdgeVertices[e][0]] == b && hv[cell::kEdgeVertices[e][1]] == a)) {
            le = e;
          }
        }
        const u32 e = topo.hex_edge(HexId(h), le).value;
        const u32 t = a < b ? c[axis] : n[axis] - c[axis];
        return edge_first[e] + t - 1;
      }
      // On a face: the one axis at an end gives the local face.
      int normal = 0;
      while (at_end[normal] < 0) ++normal;
      const int lf = 2 * normal + at_end[normal];
      const u32 f = topo.hex_face(HexId(h), lf).value;
      const auto g = topo.face_vertices(FaceId(f));
      // Position of the point as corner weights of the face: find the face frame (u, v) of the
      // point from the three corners at (u,v) = (0,0), (1,0), (0,1) in the canonical frame.
      const int a1 = (normal + 1) % 3, a2 = (normal + 2) % 3;
      auto local_corner = [&](u32 vertex, int& e1, int& e2) {
        for (int q1 = 0; q1 < 2; ++q1)
          for (int q2 = 0; q2 < 2; ++q2) {
            int ex[3];
            ex[normal] = at_end[normal];
            ex[a1] = q1;
            ex[a2] = q2;
            if (hv[corner_of(ex[0], ex[1], ex[2])] == vertex) {
              e1 = q1;
              e2 = q2;
            }
          }
      };
      int o1 = 0, o2 = 0, u1 = 0, u2 = 0, w1 = 0, w2 = 0;  // (axis a1, axis a2) corner coordinates
      local_corner(g[0].value, o1, o2);                    // canonical origin
      local_corner(g[1].value, u1, u2);                    // canonical u = 1
      local_corner(g[3].value, w1, w2);                    // canonical v = 1
      // Fractions along the local axes, then onto the canonical ones.
      const u32 p1 = c[a1], p2 = c[a2];
      // Steps from the origin towards a neighbouring corner, along the axis in which they differ.
      auto steps_towards = [&](int to1) -> u32 {
        if (o1 != to1) return o1 == 0 ? p1 : n[a1] - p1;
        return o2 == 0 ? p2 : n[a2] - p2;
      };
      const u32 i = steps_towards(u1), j = steps_towards(w1);
      return face_first[f] + (i - 1) + (face_nu[f] - 1) * (j - 1);
    };
    for (u32 z = 0; z < n[2]; ++z)
      for (u32 y = 0; y < n[1]; ++y)
        for (u32 x = 0; x < n[0]; ++x) {
          out.add_hex({id(x, y, z), id(x + 1, y, z), id(x + 1, y + 1, z), id(x, y + 1, z), id(x, y, z + 1),
                       id(x + 1, y, z + 1), id(x + 1, y + 1, z + 1), id(x, y + 1, z + 1)});
        }
  }
  return out;
}

}  // namespace hexproof
