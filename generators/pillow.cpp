#include "generators/pillow.h"

#include <stdexcept>

#include "reference/topology/topology.h"

namespace hexproof {

HexMesh pillow(const HexMesh& mesh, const std::vector<std::uint8_t>& shrink, const PillowOptions& options) {
  const std::size_t nh = mesh.hex_count(), nv = mesh.vertex_count();
  if (shrink.size() != nh) throw std::invalid_argument("pillow: shrink flags must have one entry per hex");
  const Topology topo = Topology::build(mesh);
  if (!topo.is_manifold()) throw std::invalid_argument("pillow: the mesh is not manifold");

  // Pillowed quads, as the shrink-set half-face facing out of the shrink set.
  std::vector<HalfFace> quads;
  for (std::uint32_t f = 0; f < topo.face_count(); ++f) {
    const auto hf = topo.face_halffaces(FaceId(f));
    if (hf.size() == 1) {
      if (options.boundary_quads && shrink[hf[0].hex().value]) quads.push_back(hf[0]);
    } else if (shrink[hf[0].hex().value] != shrink[hf[1].hex().value]) {
      quads.push_back(shrink[hf[0].hex().value] ? hf[0] : hf[1]);
    }
  }
  // Inner copies of the quads' vertices, numbered in increasing original id.
  std::vector<std::uint32_t> copy_of(nv, 0xFFFFFFFFu);
  for (HalfFace hf : quads) {
    for (VertexId v : topo.face_vertices(topo.hex_face(hf.hex(), hf.local()))) copy_of[v.value] = 0;
  }
  HexMesh out;
  out.coords = mesh.coords;
  std::vector<double> centre(3 * nv, 0.0);
  std::vector<std::uint32_t> count(nv, 0);
  for (std::uint32_t h = 0; h < nh; ++h) {
    if (!shrink[h]) continue;
    double c[3] = {0, 0, 0};
    for (std::uint32_t v : mesh.hex(HexId(h))) {
      for (int d = 0; d < 3; ++d) c[d] += mesh.coords[3 * v + d] / 8.0;
    }
    for (std::uint32_t v : mesh.hex(HexId(h))) {
      if (copy_of[v] == 0xFFFFFFFFu) continue;
      for (int d = 0; d < 3; ++d) centre[3 * v + d] += c[d];
      ++count[v];
    }
  }
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (copy_of[v] == 0xFFFFFFFFu) continue;
    copy_of[v] = static_cast<std::uint32_t>(out.vertex_count());
    double p[3];
    for (int d = 0; d < 3; ++d) {
      const double x = mesh.coords[3 * v + d];
      p[d] = x + options.inset * (centre[3 * v + d] / count[v] - x);
    }
    out.add_vertex(p[0], p[1], p[2]);
  }
  out.hex_vertices = mesh.hex_vertices;
  for (std::uint32_t h = 0; h < nh; ++h) {
    if (!shrink[h]) continue;
    for (int i = 0; i < 8; ++i) {
      std::uint32_t& v = out.hex_vertices[8 * std::size_t{h} + i];
      if (copy_of[v] != 0xFFFFFFFFu) v = copy_of[v];
    }
  }
  // New hex behind each quad: inner copy as its bottom, the original quad as its top; the
  // quad's outward order keeps the new hex positively oriented.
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
  return out;
}

HexMesh pad(const HexMesh& mesh, double inset) {
  return pillow(mesh, std::vector<std::uint8_t>(mesh.hex_count(), 1), {true, inset});
}

}  // namespace hexproof
