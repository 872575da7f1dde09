// The base complex ([Xu18] §3.1 and 4.2): separation surfaces traced from every
// singular edge split the volume into hexahedral components H_B, bounded by patches F_B,
// whose sides are links E_B meeting at corners V_B.
//
// Definitions pinned here (docs/definitions.md, "Base complex"):
// - separation faces: interior faces reached from the interior faces around an irregular
//   edge by crossing regular interior edges to the opposite face of the valence-4 fan; a
//   trace stops at irregular edges and at the boundary. Complex faces = separation faces plus
//   boundary faces.
// - complex edges: irregular edges, and edges around which the number of complex faces is
//   neither 0 nor 2 (surfaces crossing, or a surface meeting the boundary).
// - corners: singular vertices and vertices with a number of complex edges other than 0 or 2.
//   Two complex edges never meet at a bend (share a mesh face) without a third: the hex corner
//   on that face brings one (docs/definitions.md), so no bend rule is needed.
// Every id (component, patch, link, corner) is numbered by its smallest member.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "reference/base_complex/block_occurrences.h"
#include "reference/common/cell_complex_view.h"
#include "reference/common/csr.h"
#include "reference/common/sparse_id_map.h"
#include "reference/mesh/ids.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/topology.h"

namespace hexproof {

struct Link {
  bool closed = false;
  VertexId front, back;  // corner ends; on a closed link both are its first vertex
};

enum class ComponentKind { kCube, kRing, kOther };

struct ComponentInfo {
  std::uint32_t corners = 0;        // |V_g|: distinct base-complex corners among its vertices
  std::uint32_t block_corners = 0;  // block corners counted per hex corner (8 for any block)
  std::uint32_t directions = 0;     // parameter directions found (3 for a block or plain ring)
  bool touches_itself = false;      // some patch has this component on both sides
  // Some vertex, link or patch is met by two of its block corners, edges or faces, or a link
  // of it is a loop through one corner: a block (or ring) glued to itself.
  bool self_touching = false;
  ComponentKind kind = ComponentKind::kOther;
  std::string reason;  // why kind is kOther; for a self-touching block, what is glued
};

class BaseComplex {
 public:
  // Accessors take ids below the matching count (component_count(), patch_count(), ...) and
  // fine-level ids of the topology it was built from; none is range-checked.
  static constexpr std::uint32_t kBoundarySide = detail::CellComplexView::kOutside;  // a patch side with no component

  // Requires a manifold topology (no hex with a repeated vertex, no face on three or more
  // hexes, every edge's hexes one fan) and `sing` built from `topo`. Throws InvalidMeshError
  // naming the first offender for the first (require_manifold_topology), and
  // UsageError (a std::invalid_argument) when `sing` has another topology's edge or vertex count.
  static BaseComplex build(const Topology& topo, const SingularityGraph& sing);

  // --- fine-level membership ---------------------------------------------------------------
  bool face_in_complex(FaceId f) const { return patch_of_face_.contains(f.value); }
  bool face_separating(FaceId f) const { return separation_[f.value] != 0; }
  bool edge_in_complex(EdgeId e) const { return link_of_edge_.contains(e.value); }
  bool vertex_is_corner(VertexId v) const { return corner_[v.value] != 0; }

  // --- counts ------------------------------------------------------------------------------
  std::size_t corner_count() const { return corners_.size(); }
  std::size_t link_count() const { return links_.size(); }
  std::size_t patch_count() const { return patch_faces_.size(); }
  std::size_t component_count() const { return components_.size(); }
  std::size_t separation_face_count() const { return separation_face_count_; }
  std::size_t complex_face_count() const { return patch_faces_.total(); }
  std::size_t complex_edge_count() const { return link_edges_.total(); }
  IdRange<ComponentId> components() const { return id_range<ComponentId>(component_count()); }
  IdRange<PatchId> patches() const { return id_range<PatchId>(patch_count()); }
  IdRange<LinkId> links() const { return id_range<LinkId>(link_count()); }

  // --- entities ----------------------------------------------------------------------------
  std::span<const VertexId> corners() const { return corners_; }
  ComponentId component_of_hex(HexId h) const { return ComponentId(component_of_hex_[h.value]); }
  PatchId patch_of_face(FaceId f) const { return PatchId(patch_of_face_[f.value]); }  // invalid() outside
  LinkId link_of_edge(EdgeId e) const { return LinkId(link_of_edge_[e.value]); }      // invalid() outside
  std::span<const HexId> component_hexes(ComponentId c) const { return component_hexes_[c.value]; }
  std::span<const FaceId> patch_faces(PatchId p) const { return patch_faces_[p.value]; }
  std::span<const EdgeId> link_edges(LinkId l) const { return link_edges_[l.value]; }  // in order
  const Link& link(LinkId l) const { return links_[l.value]; }
  const ComponentInfo& component(ComponentId c) const { return components_[c.value]; }

  // --- relations ---------------------------------------------------------------------------
  // The components on the two sides of a patch, smaller first; kBoundarySide for the outside.
  std::array<ComponentId, 2> patch_components(PatchId p) const {
    return {ComponentId(patch_sides_[p.value][0]), ComponentId(patch_sides_[p.value][1])};
  }
  IdSpan<LinkId> patch_links(PatchId p) const { return IdSpan<LinkId>(patch_links_[p.value]); }
  IdSpan<PatchId> component_patches(ComponentId c) const { return IdSpan<PatchId>(component_patches_[c.value]); }
  IdSpan<LinkId> component_links(ComponentId c) const { return IdSpan<LinkId>(component_links_[c.value]); }

  // --- parameter directions ----------------------------------------------------------------
  // Component-local direction (0..directions-1) of local axis `axis` (0,1,2) of hex h.
  std::uint32_t hex_direction(HexId h, int axis) const { return direction_of_slot_[3 * h.value + axis]; }
  // Direction of component c along which fine edge e runs, or kNone if no hex of c has e.
  std::uint32_t edge_direction(const Topology& topo, EdgeId e, ComponentId c) const;
  // The links of component c running along its direction d (4 each for a cube-like block).
  IdSpan<LinkId> component_direction_links(ComponentId c, std::uint32_t d) const {
    return IdSpan<LinkId>(component_direction_links_[3 * c.value + d]);
  }
  // --- the component as a parametric block (block_occurrences.h) --------------------------
  std::span<const BlockEdge> block_edges(ComponentId c) const { return blocks_.edges[c.value]; }
  PatchId block_face_patch(std::uint32_t block_face) const { return PatchId(blocks_.face_patch[block_face]); }
  std::span<const std::uint32_t> block_faces(ComponentId c) const { return blocks_.faces[c.value]; }
  // Vertices, links and patches met twice or more by the block, increasing; links of the
  // component that leave a corner and come back to it.
  std::span<const VertexId> identified_corners(ComponentId c) const { return identified_corners_[c.value]; }
  IdSpan<LinkId> identified_links(ComponentId c) const { return IdSpan<LinkId>(identified_links_[c.value]); }
  IdSpan<PatchId> identified_patches(ComponentId c) const { return IdSpan<PatchId>(identified_patches_[c.value]); }
  IdSpan<LinkId> loop_links(ComponentId c) const { return IdSpan<LinkId>(loop_links_[c.value]); }
  // An open link whose two ends are one corner.
  bool link_is_loop(LinkId l) const {
    return !links_[l.value].closed && links_[l.value].front == links_[l.value].back;
  }

  // Components as cells, links as elements, patches as sides (valid while this object lives).
  detail::CellComplexView cell_view() const;

 private:
  std::vector<std::uint8_t> separation_;
  std::vector<std::uint8_t> corner_;
  std::vector<VertexId> corners_;
  std::size_t separation_face_count_ = 0;
  std::vector<std::uint32_t> component_of_hex_;
  detail::SparseIdMap patch_of_face_, link_of_edge_;  // most faces and edges are inside blocks
  detail::Csr<HexId> component_hexes_;
  detail::Csr<FaceId> patch_faces_;
  detail::Csr<EdgeId> link_edges_;
  std::vector<Link> links_;
  std::vector<ComponentInfo> components_;
  std::vector<std::array<std::uint32_t, 2>> patch_sides_;
  detail::Csr<std::uint32_t> patch_links_, component_patches_, component_links_;
  std::vector<std::uint32_t> direction_of_slot_;          // 3 per hex
  detail::Csr<std::uint32_t> component_direction_links_;  // rows 3*c + d
  detail::BlockOccurrences blocks_;
  detail::Csr<VertexId> identified_corners_;
  detail::Csr<std::uint32_t> identified_links_, identified_patches_, loop_links_;

  // The steps of build, in order; each fills the members it names.
  std::vector<std::uint8_t> find_complex_faces(const Topology& topo, const SingularityGraph& sing);  // separation_
  void find_corners(const Topology& topo, const SingularityGraph& sing, std::span<const EdgeId> complex_edges);
  void trace_links(const Topology& topo, const std::vector<EdgeId>& complex_edges);  // links_, link_of_edge_
  void find_components(const Topology& topo, const std::vector<std::uint8_t>& in_complex);
  void find_patches(const Topology& topo, const std::vector<std::uint8_t>& in_complex,
                    const std::vector<std::uint8_t>& complex_faces_at);
  void find_patch_sides(const Topology& topo);  // patch_sides_, touches_itself
  void index_patch_and_component_links(const Topology& topo);
  void count_component_corners(const Topology& topo);
  void find_directions(const Topology& topo, const std::vector<std::uint8_t>& in_complex);  // direction_of_slot_
  void index_direction_links(const Topology& topo);
  void classify_components();
  struct Identified;
  void classify_component(std::uint32_t c, Identified& part, std::vector<VertexId>& corners,
                          std::vector<std::uint32_t>& links, std::vector<std::uint32_t>& patches);
};

const char* component_kind_name(ComponentKind k);

}  // namespace hexproof
