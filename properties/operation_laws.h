// Laws of the mesh operations (generators/): what relabelling, rigid motion, perturbing,
// mirroring, dicing, pillowing and extraction must and must not change. Each takes the mesh
// (valid and analysable) and the operation's parameters, applies the operation itself, and
// returns an empty string when the law holds and a description of the first violation
// otherwise. docs/properties.md says why each must hold.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof::properties {

// The counts and metric values of a mesh's structure that names and geometry cannot change.
struct StructureFingerprint {
  std::uint64_t vertices = 0, hexes = 0;
  std::uint64_t irregular_edges = 0, singular_vertices = 0, curves = 0;
  std::uint64_t corners = 0, links = 0, patches = 0, components = 0;
  std::uint64_t dual_sheets = 0, chords = 0;
  std::uint64_t sheets = 0, main_sheets = 0;
  std::vector<std::uint64_t> sheet_sizes;  // components per base-complex sheet, sorted
  std::uint64_t i2 = 0, i3 = 0;            // summed over the sheets
  double complexity_all = 0, complexity_main = 0, effectiveness = 0;
};

// Throws InvalidMeshError when the structure is not defined on the mesh.
StructureFingerprint structure_fingerprint(const HexMesh& mesh);

// Which fields a comparison looks at. The main sheets are chosen with id-based tie-breaks
// (docs/definitions.md, "Main sheets"), and ids are numbered by smallest member, so the main
// set, ||M_main||_F and effectiveness may change when vertices are renamed; every other field
// is a property of the connectivity alone.
enum class FingerprintScope {
  kEverything,   // all fields (the same vertex numbering: perturb, mirror, rigid motion)
  kUpToLabels,   // all but the main-sheet fields (relabel, extract, which renumbers)
  kBaseComplex,  // singularities, base complex and base-complex sheets, ||M||_F (dice)
};
// Empty when a and b agree on the fields of `scope` (metrics to a relative 1e-9).
std::string compare_fingerprints(const StructureFingerprint& a, const StructureFingerprint& b, FingerprintScope scope);

// relabel(mesh, seed) has the same fingerprint up to labels.
std::string invariant_under_relabel(const HexMesh& mesh, std::uint64_t seed);
// A rotation by `angle` about the y axis followed by a translation leaves the fingerprint.
std::string invariant_under_rigid_motion(const HexMesh& mesh, double angle);
// perturb(mesh, amplitude, seed) has the same fingerprint and stays valid.
std::string invariant_under_perturb(const HexMesh& mesh, double amplitude, std::uint64_t seed);
// mirror(mesh, axis) has the same fingerprint and no inverted hex.
std::string invariant_under_mirror(const HexMesh& mesh, int axis);
// dice(mesh, k) keeps singularities, base complex, base-complex sheets and ||M||_F; it has at
// least as many fine sheets and chords (a Moebius sheet's k copies may join into fewer than k).
std::string base_complex_invariant_under_dice(const HexMesh& mesh, std::uint32_t k);
// validate(relabel(mesh, seed)): same verdict, Euler characteristics, inverted count and
// scaled-Jacobian extremes.
std::string validation_invariant_under_relabel(const HexMesh& mesh, std::uint64_t seed);
// pad(mesh): no irregular boundary edge, one more fine sheet per boundary component, one new
// hex per boundary quad, combinatorially valid (the inset geometry is not part of the law).
std::string padding_moves_boundary_singularities_inside(const HexMesh& mesh);
// pillow(mesh, shrink): one new fine sheet per edge-connected group of pillowed quads (the
// quads between the shrink set and the rest or the outside), one new hex per such quad, and
// the vertex count grows by the vertices of those quads. Holds vacuously when the result is
// not combinatorially valid (a pinched shrink set).
std::string pillow_adds_sheets_and_hexes(const HexMesh& mesh, const std::vector<std::uint8_t>& shrink);
// dice(mesh, k): H' = k^3 H, V' = V + (k-1) E + (k-1)^2 F + (k-1)^3 H, k^2 times the boundary
// quads, the same Euler characteristic, still valid.
std::string dice_multiplies_counts(const HexMesh& mesh, std::uint32_t k);
// Dicing one fine sheet s k times cuts each hex into k^m layers, m = the number of its slots
// on s: H' = sum over hexes of k^m; the other sheets are untouched, so the sheet count grows by
// at most k - 1 (exactly k - 1 when s is orientable).
std::string dice_one_sheet_scales_its_hexes(const HexMesh& mesh, std::uint32_t sheet, std::uint32_t k);
// Dicing fine sheet s twice and extracting one of the two copies gives back a mesh with the
// original's vertex and hex counts and fingerprint (up to labels), whenever extracting s
// itself is accepted.
std::string extract_undoes_dice(const HexMesh& mesh, std::uint32_t sheet);
// Extracting the padding layer of pad(mesh) gives back the original's counts and fingerprint
// (up to labels).
std::string extract_undoes_padding(const HexMesh& mesh);

}  // namespace hexproof::properties
