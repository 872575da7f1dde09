// The boundary and quality constraints of [SJ08] (sections 3.1.2-3.1.6, summarised in 4.1),
// measured on a mesh: which sheets capture each boundary surface, which chords follow each
// feature curve, how many centroids sit at each feature vertex, and per dual sheet its
// orthogonality, curvature, keystoning, density uniformity and topological regularity, plus
// doublets and near-doublets. Every definition is pinned in docs/constraints.md.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "reference/common/csr.h"
#include "reference/common/step_progress.h"
#include "reference/constraints/features.h"
#include "reference/dual/fine_dual.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/topology/topology.h"

namespace hexproof {

// Boundary constraint 1 ([SJ08] §3.1.3), per surface.
struct SurfaceCapture {
  std::uint32_t faces = 0;
  std::vector<std::uint32_t> sheets;    // distinct capturing sheets, increasing
  std::uint32_t patches = 0;            // pieces of the surface captured by one sheet
  std::vector<HexId> transition_hexes;  // increasing; hexes of quads next to a quad of another sheet
  bool satisfied() const { return sheets.size() == 1; }
};

// Boundary constraint 2 (section 3.1.4), per curve.
struct CurveCapture {
  std::vector<std::uint32_t>
      chords;  // distinct chords at the intersection of the two sides' sheets, in curve order of first use
  std::uint32_t uncaptured_edges = 0;  // edges with no such chord
  bool consecutive = true;             // every chord covers one unbroken run of the curve's edges
  bool satisfied() const { return uncaptured_edges == 0 && consecutive && !chords.empty(); }
};

// Boundary constraint 3 (section 3.1.5), per feature vertex.
struct VertexCapture {
  std::uint32_t curves = 0;         // feature edges at the vertex
  std::uint32_t centroids = 0;      // hexes with the vertex as a corner (triple-sheet pairings)
  std::uint32_t sheet_triples = 0;  // distinct (sorted) sheet triples among those hexes
  std::uint32_t needed = 1;         // max(1, curves - 2), after [SJ08] Fig. 8
  bool node = true;                 // a mesh node on the boundary
  bool satisfied() const { return node && centroids >= needed; }
};

// min / mean / max of a value over `count` samples (all 0 when count is 0).
struct Stats {
  std::uint64_t count = 0;
  double min = 0, mean = 0, max = 0;
};

// Quality of one dual sheet (section 3.1.6.1).
struct SheetQuality {
  std::uint32_t hexes = 0, slots = 0;
  Stats orthogonality;  // degrees, per slot: smallest angle between the crossing chord and the chords in the sheet
  Stats curvature;      // degrees, per pair of neighbouring dual quads: angle between their normals
  Stats keystone;       // per slot: smallest shorter/longer ratio of opposite in-sheet edges
  Stats density;        // per slot: smallest thinner/thicker ratio with the next layers along the chord
  std::uint32_t edges = 0, regular_edges = 0;  // sheet edges and the regular ones among them
  double regularity() const { return edges ? static_cast<double>(regular_edges) / edges : 1.0; }
};

struct HexDoublet {
  std::array<HexId, 2> hexes;  // smaller first
  std::uint32_t shared_faces = 0;
};
struct FaceDoublet {
  std::array<FaceId, 2> faces;  // boundary faces sharing two edges, smaller first
  VertexId vertex;              // their common middle vertex (valence 2 on the boundary surface)
};
struct NearDoublet {
  HexId hex;
  EdgeId edge;  // the valence-1 boundary edge between two of its boundary faces
  double interior_deg = 0;
};

struct ConstraintOptions {
  FeatureOptions features;
  // A hex edge in one hex only, between two boundary faces, whose interior angle is at least
  // 180 - this (degrees) makes a near-doublet. Defaults to the feature angle when negative.
  double near_doublet_deg = -1;
  // Hears the fraction done after each measure.
  detail::StepProgress progress;
};

struct ConstraintReport {
  BoundaryFeatures features;
  std::vector<SurfaceCapture> surfaces;  // per surface
  std::vector<CurveCapture> curves;      // per curve
  std::vector<VertexCapture> vertices;   // per feature vertex
  std::vector<SheetQuality> sheets;      // per dual sheet
  std::vector<HexDoublet> hex_doublets;  // sorted
  std::vector<FaceDoublet> face_doublets;
  std::vector<NearDoublet> near_doublets;  // by hex, then edge
  double near_doublet_deg = 30;

  std::uint32_t surfaces_multi_sheet() const;
  std::uint32_t surfaces_satisfied() const;
  std::uint32_t curves_satisfied() const;
  std::uint32_t vertices_satisfied() const;
  bool boundary_satisfied() const;
};

// The capturing sheet of a boundary face: the sheet of its hex's axis normal to the face (the
// layer of hexes parallel to the surface there).
std::uint32_t capturing_sheet(const Topology& topo, const FineDual& dual, FaceId boundary_face);

// The principal axes of a hex (sum of its four edges of each direction, reference_cell.h order).
std::array<std::array<double, 3>, 3> hex_principal_axes(const HexMesh& mesh, HexId h);

// Requires an analysable mesh (require_analysable) and the FineDual built from `topo`.
ConstraintReport measure_constraints(const HexMesh& mesh, const Topology& topo, const FineDual& dual,
                                     const ConstraintOptions& options = {});

// Sheets ranked worst first for one measure (ties by sheet id), at most `limit`.
enum class SheetMeasure { kOrthogonality, kCurvature, kKeystone, kDensity, kRegularity };
std::vector<std::uint32_t> worst_sheets(const ConstraintReport& r, SheetMeasure m, std::size_t limit);

}  // namespace hexproof
