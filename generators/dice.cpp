#include "generators/dice.h"

#include <array>
#include <span>
#include <stdexcept>
#include <vector>

#include "reference/dual/fine_dual.h"
#include "reference/mesh/errors.h"
#include "reference/topology/topology.h"

namespace hexproof::generators {
namespace {

using u32 = std::uint32_t;

struct P3 {
  double x, y, z;
};
P3 lerp(const P3& a, const P3& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
}

// Where dice put the new points of the old edges and faces: edge e's points are
// edge_first[e] + (1 .. edge_n[e] - 1) - 1, from its smaller end; face f's (i, j) point, in the
// frame of face_vertices(f) (u along corner 0 -> 1, v along 0 -> 3), is
// face_first[f] + (i - 1) + (face_nu[f] - 1) * (j - 1).
struct SharedPoints {
  std::vector<u32> edge_first, edge_n;
  std::vector<u32> face_first, face_nu, face_nv;
};

P3 point_of(const HexMesh& mesh, u32 v) { return {mesh.coords[3 * v], mesh.coords[3 * v + 1], mesh.coords[3 * v + 2]}; }

// The points of the edges and faces, shared by the hexes around them, appended to `out`.
SharedPoints add_shared_points(const HexMesh& mesh, const Topology& topo, const std::vector<u32>& edge_split,
                               HexMesh& out) {
  const std::size_t ne = topo.edge_count(), nf = topo.face_count();
  SharedPoints sp;
  sp.edge_first.resize(ne);
  sp.edge_n = edge_split;
  for (u32 e = 0; e < ne; ++e) {
    sp.edge_first[e] = static_cast<u32>(out.vertex_count());
    const auto ends = topo.edge_vertices(EdgeId(e));
    for (u32 i = 1; i < sp.edge_n[e]; ++i) {
      const P3 p =
          lerp(point_of(mesh, ends[0].value), point_of(mesh, ends[1].value), static_cast<double>(i) / sp.edge_n[e]);
      out.add_vertex(p.x, p.y, p.z);
    }
  }
  sp.face_first.resize(nf);
  sp.face_nu.resize(nf);
  sp.face_nv.resize(nf);
  for (u32 f = 0; f < nf; ++f) {
    const auto fe = topo.face_edges(FaceId(f));
    sp.face_nu[f] = sp.edge_n[fe[0].value];
    sp.face_nv[f] = sp.edge_n[fe[3].value];
    sp.face_first[f] = static_cast<u32>(out.vertex_count());
    const auto c = topo.face_vertices(FaceId(f));
    for (u32 j = 1; j < sp.face_nv[f]; ++j) {
      for (u32 i = 1; i < sp.face_nu[f]; ++i) {
        const double s = static_cast<double>(i) / sp.face_nu[f], t = static_cast<double>(j) / sp.face_nv[f];
        const P3 p = lerp(lerp(point_of(mesh, c[0].value), point_of(mesh, c[1].value), s),
                          lerp(point_of(mesh, c[3].value), point_of(mesh, c[2].value), s), t);
        out.add_vertex(p.x, p.y, p.z);
      }
    }
  }
  return sp;
}

// Local corner index of an extreme lattice point (each of x, y, z at 0 or at its end).
int corner_of(int ex, int ey, int ez) {
  static constexpr int kCorner[2][2][2] = {{{0, 4}, {3, 7}}, {{1, 5}, {2, 6}}};  // [x][y][z]
  return kCorner[ex][ey][ez];
}

// The (n[0]+1) x (n[1]+1) x (n[2]+1) lattice of one old hex: its own interior points, and the
// ids of the lattice points it shares with its neighbours (corners, edge and face points).
class HexLattice {
 public:
  HexLattice(const HexMesh& mesh, const Topology& topo, const SharedPoints& shared, u32 h, std::array<u32, 3> n)
      : topo_(topo), shared_(shared), h_(h), hv_(mesh.hex(HexId(h))), n_(n) {}

  // The trilinear interior points, appended to `out` (they come right after the shared ones
  // and those of the earlier hexes).
  void add_interior_points(const HexMesh& mesh, HexMesh& out) {
    interior_first_ = static_cast<u32>(out.vertex_count());
    P3 corner[8];
    for (int c = 0; c < 8; ++c) corner[c] = point_of(mesh, hv_[c]);
    for (u32 z = 1; z < n_[2]; ++z) {
      for (u32 y = 1; y < n_[1]; ++y) {
        for (u32 x = 1; x < n_[0]; ++x) {
          const double s = static_cast<double>(x) / n_[0], t = static_cast<double>(y) / n_[1],
                       r = static_cast<double>(z) / n_[2];
          const P3 bottom = lerp(lerp(corner[0], corner[1], s), lerp(corner[3], corner[2], s), t);
          const P3 top = lerp(lerp(corner[4], corner[5], s), lerp(corner[7], corner[6], s), t);
          const P3 p = lerp(bottom, top, r);
          out.add_vertex(p.x, p.y, p.z);
        }
      }
    }
  }

  void add_hexes(HexMesh& out) const {
    for (u32 z = 0; z < n_[2]; ++z) {
      for (u32 y = 0; y < n_[1]; ++y) {
        for (u32 x = 0; x < n_[0]; ++x) {
          out.add_hex({id(x, y, z), id(x + 1, y, z), id(x + 1, y + 1, z), id(x, y + 1, z), id(x, y, z + 1),
                       id(x + 1, y, z + 1), id(x + 1, y + 1, z + 1), id(x, y + 1, z + 1)});
        }
      }
    }
  }

 private:
  // Global id of lattice point (x, y, z).
  u32 id(u32 x, u32 y, u32 z) const {
    const std::array<u32, 3> c = {x, y, z};
    std::array<int, 3> at_end{};  // 0 at the start, 1 at the end, -1 inside, per axis
    int inner = 0;
    for (int a = 0; a < 3; ++a) {
      at_end[a] = c[a] == 0 ? 0 : c[a] == n_[a] ? 1 : -1;
      inner += at_end[a] < 0;
    }
    if (inner == 0) return hv_[corner_of(at_end[0], at_end[1], at_end[2])];
    if (inner == 3) return interior_first_ + (x - 1) + (n_[0] - 1) * ((y - 1) + (n_[1] - 1) * (z - 1));
    if (inner == 1) return edge_point(c, at_end);
    return face_point(c, at_end);
  }

  // A point inside an old edge: the one axis not at an end runs along it.
  u32 edge_point(const std::array<u32, 3>& c, const std::array<int, 3>& at_end) const {
    int axis = 0;
    while (at_end[axis] >= 0) ++axis;
    std::array<int, 3> lo = at_end, hi = at_end;
    lo[axis] = 0;
    hi[axis] = 1;
    const u32 a = hv_[corner_of(lo[0], lo[1], lo[2])], b = hv_[corner_of(hi[0], hi[1], hi[2])];
    int le = 0;  // the local edge from corner a to corner b
    for (int e = 0; e < 12; ++e) {
      if ((hv_[cell::kEdgeVertices[e][0]] == a && hv_[cell::kEdgeVertices[e][1]] == b) ||
          (hv_[cell::kEdgeVertices[e][0]] == b && hv_[cell::kEdgeVertices[e][1]] == a)) {
        le = e;
      }
    }
    const u32 e = topo_.hex_edge(HexId(h_), le).value;
    const u32 t = a < b ? c[axis] : n_[axis] - c[axis];
    return shared_.edge_first[e] + t - 1;
  }

  // A point inside an old face: the one axis at an end gives the local face.
  u32 face_point(const std::array<u32, 3>& c, const std::array<int, 3>& at_end) const {
    int normal = 0;
    while (at_end[normal] < 0) ++normal;
    const int lf = 2 * normal + at_end[normal];
    const u32 f = topo_.hex_face(HexId(h_), lf).value;
    const auto g = topo_.face_vertices(FaceId(f));
    // Position of the point as corner weights of the face: find the face frame (u, v) of the
    // point from the three corners at (u,v) = (0,0), (1,0), (0,1) in the canonical frame.
    const int a1 = (normal + 1) % 3, a2 = (normal + 2) % 3;
    auto local_corner = [&](u32 vertex, int& e1, int& e2) {
      for (int q1 = 0; q1 < 2; ++q1) {
        for (int q2 = 0; q2 < 2; ++q2) {
          std::array<int, 3> ex{};
          ex[normal] = at_end[normal];
          ex[a1] = q1;
          ex[a2] = q2;
          if (hv_[corner_of(ex[0], ex[1], ex[2])] == vertex) {
            e1 = q1;
            e2 = q2;
          }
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
      if (o1 != to1) return o1 == 0 ? p1 : n_[a1] - p1;
      return o2 == 0 ? p2 : n_[a2] - p2;
    };
    const u32 i = steps_towards(u1), j = steps_towards(w1);
    return shared_.face_first[f] + (i - 1) + (shared_.face_nu[f] - 1) * (j - 1);
  }

  const Topology& topo_;
  const SharedPoints& shared_;
  u32 h_;
  std::span<const std::uint32_t, 8> hv_;
  std::array<u32, 3> n_;
  u32 interior_first_ = 0;
};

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
  throw UsageError("vertices " + std::to_string(a) + " and " + std::to_string(b) + " are not joined by an edge");
}

HexMesh dice(const HexMesh& mesh, std::uint32_t k, const std::vector<std::uint8_t>& diced_in) {
  if (k == 0) throw UsageError("dice: k must be positive");
  const Topology topo = Topology::build(mesh);
  if (!topo.is_manifold()) throw InputError("dice: the mesh is not manifold");
  const FineDual dual = FineDual::build(topo);
  std::vector<std::uint8_t> diced = diced_in;
  if (diced.empty()) diced.assign(dual.sheet_count(), 1);
  if (diced.size() != dual.sheet_count()) throw UsageError("dice: one flag per sheet expected");
  auto split = [&](u32 sheet) { return diced[sheet] ? k : 1u; };
  const auto splits_of = [&](u32 h) -> std::array<u32, 3> {
    return {split(dual.sheet_of_slot(HexId(h), 0)), split(dual.sheet_of_slot(HexId(h), 1)),
            split(dual.sheet_of_slot(HexId(h), 2))};
  };

  std::size_t total_hexes = 0;
  for (u32 h = 0; h < mesh.hex_count(); ++h) {
    const std::array<u32, 3> n = splits_of(h);
    total_hexes += std::size_t{n[0]} * n[1] * n[2];
  }
  if (total_hexes > kMaxHexes) throw std::length_error("dice: the result would have too many hexes");

  HexMesh out;
  out.coords = mesh.coords;
  std::vector<u32> edge_split(topo.edge_count());
  for (u32 e = 0; e < edge_split.size(); ++e) edge_split[e] = split(dual.sheet_of_edge(EdgeId(e)));
  const SharedPoints shared = add_shared_points(mesh, topo, edge_split, out);
  out.hex_vertices.reserve(8 * total_hexes);
  for (u32 h = 0; h < mesh.hex_count(); ++h) {
    HexLattice lattice(mesh, topo, shared, h, splits_of(h));
    lattice.add_interior_points(mesh, out);
    lattice.add_hexes(out);
  }
  return out;
}

}  // namespace hexproof::generators
