// Derived connectivity of a HexMesh, built once and immutable afterwards. Everything lives in
// flat arrays: CSR (offsets + items) for variable-length incidences, fixed strides otherwise.
//
// Numbering is canonical and independent of any hash order: faces are numbered by their sorted
// vertex quadruple, edges by their sorted vertex pair, both lexicographically.
//
// Construction never rejects a mesh. Combinatorial defects (a face used by three hexes, an edge
// whose hexes do not form one fan, repeated vertices) are recorded so that the validator can
// report them; later stages check `is_manifold()` and refuse with InvalidMeshError.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "reference/common/buffer.h"
#include "reference/common/step_progress.h"
#include "reference/common/csr.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/mesh/ids.h"
#include "reference/mesh/reference_cell.h"

namespace hexproof {

// A half-face: local face `local` of hex `hex` (id 6*hex + local).
struct HalfFace {
  std::uint32_t id;
  HexId hex() const { return HexId(id / 6); }
  int local() const { return static_cast<int>(id % 6); }
};

// One hex in the fan around an edge. `after_face` is the local face (0 or 1 of
// cell::kEdgeFaces[local_edge]) through which the fan continues to the next slot.
struct FanSlot {
  std::uint32_t packed;  // (12*hex + local_edge) * 2 + after_side
  HexId hex() const { return HexId(packed / 24); }
  int local_edge() const { return static_cast<int>((packed / 2) % 12); }
  int after_side() const { return static_cast<int>(packed & 1u); }
  int after_local_face() const { return cell::kEdgeFaces[local_edge()][after_side()]; }
  int before_local_face() const { return cell::kEdgeFaces[local_edge()][after_side() ^ 1]; }
};

class Topology {
 public:
  // Accessors take ids below the matching count (vertex_count(), hex_count(), face_count(),
  // edge_count()); none is range-checked (they run in every per-element loop).
  // Builds the connectivity. Throws InvalidMeshError only when a vertex id is out of range or
  // the mesh exceeds the 32-bit id limits (the readers reject both earlier).
  // The steps run in parallel (TBB); the numbering is the same whatever the thread count.
  // `progress` hears the fraction done after each step.
  static Topology build(const HexMesh& mesh, const detail::StepProgress& progress = {});
  // The Topology views the mesh's hex array: building from a temporary would dangle.
  static Topology build(const HexMesh&& mesh, const detail::StepProgress& progress = {}) = delete;

  // Move-only: a FineDual views this object's arrays, which a move keeps in place and a copy
  // would not (the copy's FineDual would dangle once the original died).
  Topology() = default;
  Topology(const Topology&) = delete;
  Topology& operator=(const Topology&) = delete;
  Topology(Topology&&) noexcept = default;
  Topology& operator=(Topology&&) noexcept = default;
  ~Topology() = default;

  std::size_t vertex_count() const { return vertex_boundary_.size(); }
  std::size_t hex_count() const { return hex_faces_.size() / 6; }
  std::size_t face_count() const { return face_slots_.size() / 2; }
  std::size_t edge_count() const { return edge_offsets_.size() - 1; }
  // Every id of each kind, for `for (FaceId f : topo.faces())`.
  IdRange<VertexId> vertices() const { return id_range<VertexId>(vertex_count()); }
  IdRange<HexId> hexes() const { return id_range<HexId>(hex_count()); }
  IdRange<FaceId> faces() const { return id_range<FaceId>(face_count()); }
  IdRange<EdgeId> edges() const { return id_range<EdgeId>(edge_count()); }

  // --- hexes -------------------------------------------------------------------------------
  std::span<const std::uint32_t, 8> hex_vertices(HexId h) const {
    return std::span<const std::uint32_t, 8>(hex_vertices_.data() + 8 * std::size_t{h.value}, 8);
  }
  FaceId hex_face(HexId h, int local_face) const { return FaceId(hex_faces_[6 * h.value + local_face]); }
  EdgeId hex_edge(HexId h, int local_edge) const { return EdgeId(hex_edges_[12 * h.value + local_edge]); }
  std::span<const std::uint32_t> hex_vertices() const { return hex_vertices_; }  // 8 per hex
  std::span<const std::uint32_t> hex_faces() const { return hex_faces_; }
  std::span<const std::uint32_t> hex_edges() const { return hex_edges_; }

  // --- faces -------------------------------------------------------------------------------
  // The half-faces of a face in increasing id order: 1 on the boundary, 2 inside, more on a
  // non-manifold mesh.
  std::span<const HalfFace> face_halffaces(FaceId f) const {
    const HalfFace* slot = face_slots_.data() + 2 * std::size_t{f.value};
    if (slot[1].id == kOverused) return overflow_[slot[0].id];
    return {slot, slot[1].id == kNoHalfFace ? 1u : 2u};
  }
  std::size_t face_use_count(FaceId f) const { return face_halffaces(f).size(); }
  bool face_on_boundary(FaceId f) const { return face_use_count(f) == 1; }
  // Vertices of the face in the (outward) order of its first half-face.
  std::array<VertexId, 4> face_vertices(FaceId f) const;
  // The face's 4 edges, side k joining corners k and k+1 of face_vertices.
  std::array<EdgeId, 4> face_edges(FaceId f) const;
  // Faces used by more than two hexes, in increasing id order.
  std::span<const FaceId> overused_faces() const { return overused_faces_; }

  // --- edges -------------------------------------------------------------------------------
  // Endpoints, smaller id first.
  std::array<VertexId, 2> edge_vertices(EdgeId e) const;
  // Hexes around the edge in cyclic order (counter-clockwise about smaller->larger vertex on a
  // consistently oriented mesh). Open fans (boundary edges) start at a boundary face.
  std::span<const FanSlot> edge_fan(EdgeId e) const {
    return {fan_items_.data() + edge_offsets_[e.value], fan_items_.data() + edge_offsets_[e.value + 1]};
  }
  std::uint32_t edge_valence(EdgeId e) const { return edge_offsets_[e.value + 1] - edge_offsets_[e.value]; }
  bool edge_on_boundary(EdgeId e) const { return (edge_flags_[e.value] & kBoundary) != 0; }
  // True when the hexes around the edge form one chain (open) or one cycle (closed).
  bool edge_fan_manifold(EdgeId e) const { return (edge_flags_[e.value] & kNonManifold) == 0; }
  bool edge_fan_closed(EdgeId e) const { return (edge_flags_[e.value] & kClosed) != 0; }
  FaceId fan_face_after(FanSlot s) const { return hex_face(s.hex(), s.after_local_face()); }
  FaceId fan_face_before(FanSlot s) const { return hex_face(s.hex(), s.before_local_face()); }
  // Edges whose fan is not a single chain or cycle, in increasing id order.
  std::span<const EdgeId> non_manifold_edges() const { return non_manifold_edges_; }

  // The edge joining a and b (either order), or EdgeId::invalid(): a binary search, since edges
  // are numbered by their sorted vertex pair.
  EdgeId edge_between(VertexId a, VertexId b) const;

  // --- vertices ----------------------------------------------------------------------------
  // Requires has_vertex_hexes() (true unless release_vertex_hexes() was called).
  std::span<const std::uint32_t> vertex_hexes(VertexId v) const {
    return {vertex_hex_items_.data() + vertex_hex_offsets_[v.value],
            vertex_hex_items_.data() + vertex_hex_offsets_[v.value + 1]};
  }
  bool vertex_on_boundary(VertexId v) const { return vertex_boundary_[v.value] != 0; }
  bool has_vertex_hexes() const { return !vertex_hex_offsets_.empty(); }
  // Frees the vertex-to-hex map (about 37 bytes per hex on a grid), for a pipeline whose later
  // stages never read it (hexproof::analyze after validation, AnalysisOptions::keep_vertex_hexes).
  void release_vertex_hexes();

  // --- whole mesh --------------------------------------------------------------------------
  std::size_t boundary_face_count() const { return boundary_face_count_; }
  // No overused face and no non-manifold edge fan.
  bool is_manifold() const { return overused_faces_.empty() && non_manifold_edges_.empty(); }
  // Bytes held by the arrays (for the benchmark's memory report).
  std::size_t memory_bytes() const;

 private:
  friend class TopologyBuilder;
  static constexpr std::uint8_t kBoundary = 1, kNonManifold = 2, kClosed = 4;

  detail::Buffer<std::uint32_t> hex_faces_;  // 6 per hex
  detail::Buffer<std::uint32_t> hex_edges_;  // 12 per hex
  // Face -> half-faces: two slots per face (the second kNoHalfFace on the boundary); a face
  // used by three or more hexes has kOverused there and its row of `overflow_` in the first.
  static constexpr std::uint32_t kNoHalfFace = 0xFFFFFFFFu, kOverused = 0xFFFFFFFEu;
  detail::Buffer<HalfFace> face_slots_;
  detail::Csr<HalfFace> overflow_;
  detail::Buffer<std::uint32_t> edge_offsets_;  // edge -> fan slots (CSR)
  detail::Buffer<FanSlot> fan_items_;
  detail::Buffer<std::uint8_t> edge_flags_;
  detail::Buffer<std::uint32_t> vertex_hex_offsets_;  // vertex -> hexes (CSR)
  detail::Buffer<std::uint32_t> vertex_hex_items_;
  detail::Buffer<std::uint8_t> vertex_boundary_;
  std::vector<FaceId> overused_faces_;
  std::vector<EdgeId> non_manifold_edges_;
  std::size_t boundary_face_count_ = 0;
  // The mesh's hex array, for the vertices of faces and edges. A view, not a copy: the mesh's
  // hexes must outlive the Topology and stay unchanged (moving the HexMesh is fine).
  std::span<const std::uint32_t> hex_vertices_;
};

}  // namespace hexproof
