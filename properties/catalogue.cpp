#include "properties/catalogue.h"

#include "generators/grid.h"
#include "generators/random.h"
#include "properties/complex_properties.h"
#include "properties/cover_rederived.h"
#include "properties/dual_properties.h"
#include "properties/dual_surface_properties.h"
#include "properties/independent_recounts.h"
#include "properties/mesh_recipe.h"
#include "properties/metric_properties.h"
#include "properties/operation_laws.h"
#include "properties/quality_properties.h"
#include "properties/self_touching_properties.h"
#include "properties/sheet_side_properties.h"
#include "properties/structure_properties.h"
#include "properties/topology_properties.h"

using namespace hexproof::generators;

namespace hexproof::properties {
namespace {}  // namespace

std::vector<PropertyResult> check_mesh_properties(const MeshAnalysis& a) {
  const SheetDecomposition& d = *a.sheets;
  std::vector<PropertyResult> out = {
      {"topology", "halffaces_round_trip", halffaces_round_trip(a.mesh, a.topo)},
      {"topology", "fans_chain", fans_chain(a.mesh, a.topo)},
      {"topology", "boundary_edges_have_two_boundary_faces", boundary_edges_have_two_boundary_faces(a.topo)},
      {"topology", "incidence_counts_add_up", incidence_counts_add_up(a.topo)},
      {"dual", "every_hex_on_three_sheet_slots", every_hex_on_three_sheet_slots(a.topo, a.dual)},
      {"dual", "sheet_edges_partition_mesh_edges", sheet_edges_partition_mesh_edges(a.topo, a.dual)},
      {"dual", "chord_faces_partition_faces", chord_faces_partition_faces(a.topo, a.dual)},
      {"dual", "chords_lie_on_their_two_sheets", chords_lie_on_their_two_sheets(a.topo, a.dual)},
      {"dual", "chords_walk_through_shared_faces", chords_walk_through_shared_faces(a.topo, a.dual)},
      {"dual", "no_chord_visits_a_hex_twice_in_a_row", no_chord_visits_a_hex_twice_in_a_row(a.dual)},
      {"dual", "sheets_closed_or_reach_boundary", sheets_closed_or_reach_boundary(a.topo, a.dual)},
      {"dual", "sheet_surfaces_are_surfaces", sheet_surfaces_are_surfaces(a.dual)},
      {"dual", "mitchell_conditions_hold", mitchell_conditions_hold(a.mesh, a.topo)},
      {"base complex", "components_partition_hexes", components_partition_hexes(a.topo, a.bc)},
      {"base complex", "components_are_face_connected_cells", components_are_face_connected_cells(a.topo, a.bc)},
      {"base complex", "patches_have_consistent_sides", patches_have_consistent_sides(a.topo, a.bc)},
      {"base complex", "links_are_chains_between_corners", links_are_chains_between_corners(a.topo, a.bc)},
      {"base complex", "singular_curves_are_uniform_chains", singular_curves_are_uniform_chains(a.topo, a.sing)},
      {"base complex", "singularities_lie_on_the_complex", singularities_lie_on_the_complex(a.topo, a.sing, a.bc)},
      {"base complex", "open_curves_end_at_singular_vertices", open_curves_end_at_singular_vertices(a.sing)},
      {"base complex", "irregular_edges_surrounded_by_complex_faces",
       irregular_edges_surrounded_by_complex_faces(a.topo, a.sing, a.bc)},
      {"base complex", "corners_need_no_bend_rule", corners_need_no_bend_rule(a.topo, a.sing, a.bc)},
      {"base complex", "euler_identity_on_cell_complexes", euler_identity_on_cell_complexes(a.topo, a.bc)},
      {"base complex", "euler_volume_is_half_boundary", euler_volume_is_half_boundary(a.topo)},
      {"base complex", "sheets_are_fine_sheet_link_classes", sheets_are_fine_sheet_link_classes(a.bc, a.dual, d.sheets())},
      {"metric", "matrix_symmetric_nonnegative", matrix_symmetric_nonnegative(d)},
      {"metric", "matrix_entries_follow_the_formula", matrix_entries_follow_the_formula(d)},
      {"metric", "diagonal_entries_follow_the_profile", diagonal_entries_follow_the_profile(d)},
      {"metric", "frobenius_norms_add_up", frobenius_norms_add_up(d)},
      {"metric", "norms_ordered", norms_ordered(d)},
      {"metric", "main_off_diagonal_norm_bounded", main_off_diagonal_norm_bounded(d)},
      {"metric", "main_selection_well_formed", main_selection_well_formed(d)},
      {"metric", "main_sheets_cover_and_are_irredundant", main_sheets_cover_and_are_irredundant(a.bc, d)},
      {"metric", "effectiveness_bounded", effectiveness_bounded(d)},
      {"metric", "relation_counts_recounted", relation_counts_recounted(a.bc, d)},
      {"metric", "main_sheets_rederived", main_sheets_rederived(d)},
      {"metric", "side_patches_recounted", side_patches_recounted(a.bc, d)},
      {"metric", "cube_sheet_sides_are_parallel_pairs", cube_sheet_sides_are_parallel_pairs(a.bc, d)},
      {"quality", "scaled_jacobian_recomputed", scaled_jacobian_recomputed(a.mesh)},
  };
  // Dual surfaces: each property over every sheet's surface, reporting the first violation.
  auto over_duals = [&](auto property) {
    for (const auto& dual : a.duals) {
      std::string v = property(*dual);
      if (!v.empty()) return v;
    }
    return std::string();
  };
  const BaseComplexSheets& sh = d.sheets();
  const std::pair<const char*, std::string> dual_surface_results[] = {
      {"every_visit_is_a_face", over_duals([&](const DualSurfaceAnalysis& x) { return every_visit_is_a_face(a.bc, x.dual()); })},
      {"dual_faces_match_visits",
       over_duals([&](const DualSurfaceAnalysis& x) { return dual_faces_match_visits(sh, x.dual()); })},
      {"dual_crossings_match_intersections",
       over_duals([&](const DualSurfaceAnalysis& x) { return dual_crossings_match_intersections(sh, x.dual()); })},
      {"dual_boundary_matches_sheet", over_duals([&](const DualSurfaceAnalysis& x) {
         return dual_boundary_matches_sheet(a.topo, a.bc, sh, x.dual());
       })},
      {"dual_euler_consistent",
       over_duals([&](const DualSurfaceAnalysis& x) { return dual_euler_consistent(x.dual()); })},
      {"quad_valences_match_euler",
       over_duals([&](const DualSurfaceAnalysis& x) { return quad_valences_match_euler(x.dual().surface); })},
      {"chords_cover_quad_slots", over_duals([&](const DualSurfaceAnalysis& x) { return chords_cover_quad_slots(x); })},
      {"main_chords_rederived",
       over_duals([&](const DualSurfaceAnalysis& x) { return main_sheets_rederived(x.chords()); })},
  };
  for (const auto& [name, violation] : dual_surface_results) out.push_back({"dual surface", name, violation});
  return out;
}

std::vector<PropertyResult> check_operation_laws(const HexMesh& mesh, std::uint64_t seed, bool dice_all) {
  SplitMix64 rng(seed);
  const Topology topo = Topology::build(mesh);
  const auto nh = static_cast<std::uint32_t>(mesh.hex_count());
  const std::uint64_t relabel_seed = rng.next();
  const std::uint64_t perturb_seed = rng.next();
  const double angle = rng.unit() * 6.283185307179586;
  const int axis = static_cast<int>(rng.below(3));
  const auto centre = static_cast<std::uint32_t>(rng.below(nh));
  const auto radius = static_cast<std::uint32_t>(rng.below(3));
  const auto k = static_cast<std::uint32_t>(2 + rng.below(2));
  const auto a = analyse_mesh(mesh);
  const auto sheet = static_cast<std::uint32_t>(rng.below(a->dual.sheet_count()));
  std::vector<PropertyResult> out = {
      {"laws", "invariant_under_relabel", invariant_under_relabel(mesh, relabel_seed)},
      {"laws", "invariant_under_rigid_motion", invariant_under_rigid_motion(mesh, angle)},
      {"laws", "invariant_under_perturb", invariant_under_perturb(mesh, 0.3, perturb_seed)},
      {"laws", "invariant_under_mirror", invariant_under_mirror(mesh, axis)},
      {"laws", "validation_invariant_under_relabel", validation_invariant_under_relabel(mesh, relabel_seed)},
      {"laws", "padding_moves_boundary_singularities_inside", padding_moves_boundary_singularities_inside(mesh)},
      {"laws", "pillow_adds_sheets_and_hexes", pillow_adds_sheets_and_hexes(mesh, hex_ball(topo, centre, radius))},
      {"laws", "dice_one_sheet_scales_its_hexes", dice_one_sheet_scales_its_hexes(mesh, sheet, k)},
      {"laws", "extract_undoes_dice", extract_undoes_dice(mesh, sheet)},
      {"laws", "extract_undoes_padding", extract_undoes_padding(mesh)},
  };
  if (dice_all) {
    out.push_back({"laws", "base_complex_invariant_under_dice", base_complex_invariant_under_dice(mesh, 2)});
    out.push_back({"laws", "dice_multiplies_counts", dice_multiplies_counts(mesh, k)});
  }
  return out;
}

std::vector<std::string> catalogue_names() {
  std::vector<std::string> names;
  const auto a = analyse_mesh(make_grid(1, 1, 1));
  for (const auto& r : check_mesh_properties(*a)) names.push_back(r.name);
  for (const auto& r : check_operation_laws(a->mesh, 0)) names.push_back(r.name);
  return names;
}

}  // namespace hexproof::properties
