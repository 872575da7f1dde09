// The one entry point of the pipeline: hexproof::analyze runs every stage on a mesh, in folder
// order (topology, validation, singularities, base complex, fine dual, base-complex sheets with
// relations, matrix and main sheets, dual surfaces with their chords, constraints), and returns
// an Analysis that owns all of them. The command line, the Python module, the properties and
// the tests call it instead of wiring the stages by hand.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "reference/base_complex/base_complex.h"
#include "reference/constraints/constraints.h"
#include "reference/dual/fine_dual.h"
#include "reference/dual_surface/dual_surface_analysis.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/mesh/seams.h"
#include "reference/sheets/sheet_decomposition.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/topology.h"
#include "validators/validate.h"

namespace hexproof {

// The stages in pipeline order; a run stops after `AnalysisOptions::last_stage`.
enum class AnalysisStage {
  kValidation,    // topology and the validity checks only
  kStructure,     // + singularity graph and base complex
  kSheets,        // + fine dual (sheets, chords), base-complex sheets, relations, matrix, main sheets
  kDualSurfaces,  // + the dual surface of every base-complex sheet with its chords and main chords
  kConstraints,   // + the boundary and quality constraints (everything)
};

struct AnalysisOptions {
  MetricProfile profile = MetricProfile::kPaper;
  AnalysisStage last_stage = AnalysisStage::kConstraints;
  // Constraints: the feature angle (degrees), and whether the mesh's feature tags (Medit
  // Edges/Ridges/Corners) are used when it has them.
  double constraint_angle_deg = 30.0;
  bool use_feature_tags = true;
  // False skips the validity checks (validation() is then an empty report), for callers that
  // have validated the mesh already or only need the structure.
  bool validate = true;
  // False frees the topology's vertex-to-hex map once validation is done (no later stage reads
  // it; about 37 bytes per hex): topology().vertex_hexes() must not be called on the result.
  bool keep_vertex_hexes = true;
  // False builds the fine dual without its sheet and chord hex lists (DualHexLists::kCountsOnly,
  // about 24 bytes per hex), for callers that read only its counts (the JSON without lists).
  bool keep_dual_hex_lists = true;
  // Worker threads for the parallel stages; 0 means every core. Results never depend on it.
  unsigned threads = 0;
  // Called with a stage's name when it starts and again, with `done` set, when it ends.
  std::function<void(std::string_view stage, bool done)> progress;
  // Called during the long stages (topology, validate, fine dual, constraints) with the
  // fraction of the current stage done, after each of its steps.
  std::function<void(double fraction)> stage_fraction;
  // Work on the dual surfaces to run beside the constraints stage (which uses the cores only in
  // part): called with them (and the topology and base complex) once they are made, it starts
  // that work on TBB's threads and returns a function that waits for it (and does not throw).
  // The Analysis calls that function before its stages go (when it is destroyed, also when a
  // later step throws), so the work never outlives what it reads; whatever the work writes to
  // must outlive the Analysis. The explorer's chord arrays (cli/explore_command.cpp) are made
  // this way.
  std::function<std::function<void()>(const Topology& topo, const BaseComplex& bc,
                                      const std::vector<std::unique_ptr<DualSurfaceAnalysis>>& duals)>
      beside_constraints;
};

// Everything computed on one mesh. Safe to move and return by value: the stages live in one
// heap block that never moves, so the views they hold into each other stay valid.
class Analysis {
 public:
  Analysis(Analysis&&) noexcept;
  Analysis& operator=(Analysis&&) noexcept;
  ~Analysis();

  const AnalysisOptions& options() const;
  const HexMesh& mesh() const;
  const Topology& topology() const;
  const validators::ValidationReport& validation() const;

  // False when the structure is not defined on this mesh (see require_analysable); then only
  // mesh(), topology() and validation() may be called, and refusal() says why.
  bool analysed() const;
  const std::string& refusal() const;
  // When refused: the unstitched seams of the mesh (seams.h), which the refusal names; empty otherwise.
  const SeamReport& seams() const;
  // Whether `stage` was computed: analysed() and stage <= options().last_stage.
  bool has(AnalysisStage stage) const;

  // Each throws InternalError (a std::logic_error) when its stage was not computed (has() is false).
  const SingularityGraph& singularities() const;
  const BaseComplex& base_complex() const;
  const FineDual& fine_dual() const;
  const SheetDecomposition& sheets() const;
  const std::vector<std::unique_ptr<DualSurfaceAnalysis>>& dual_surfaces() const;
  const ConstraintReport& constraints() const;

  struct State;  // the stages themselves; defined in analysis.cpp

 private:
  explicit Analysis(std::unique_ptr<State> state);
  friend Analysis analyze(HexMesh mesh, const AnalysisOptions& options);
  std::unique_ptr<State> state_;
};

// Runs the pipeline on `mesh` (taken over by the Analysis). Never throws for a mesh that is
// invalid or cannot be analysed: validation() lists the defects and refusal() the reason.
// Throws UsageError for bad options (a negative or non-finite angle).
Analysis analyze(HexMesh mesh, const AnalysisOptions& options = {});

}  // namespace hexproof
