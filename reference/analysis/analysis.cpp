#include "reference/analysis/analysis.h"

#include <exception>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <tbb/global_control.h>

#include "reference/mesh/errors.h"
#include "reference/topology/analysable.h"

using namespace hexproof::validators;

using namespace hexproof::detail;

namespace hexproof {

// Declared in stage order: members are built one after the other and each may view the
// ones above it, which is why the block is heap-allocated and never moved.
struct Analysis::State {
  AnalysisOptions options;
  HexMesh mesh;
  Topology topo;
  ValidationReport validation;
  std::string refusal;
  SeamReport seams;
  bool analysed = false;
  SingularityGraph sing;
  BaseComplex bc;
  FineDual dual;
  std::optional<SheetDecomposition> sheets;
  std::vector<std::unique_ptr<DualSurfaceAnalysis>> duals;
  std::optional<ConstraintReport> constraints;
  // The wait of the work started beside the constraints stage (AnalysisOptions::beside_constraints),
  // which reads the stages above: called before any of them goes.
  std::function<void()> wait_beside;
  State() = default;
  State(const State&) = delete;
  State& operator=(const State&) = delete;
  ~State() {
    if (!wait_beside) return;
    try {
      wait_beside();
    } catch (...) {  // a wait that throws must not end the program from a destructor
    }
  }
};

Analysis::Analysis(std::unique_ptr<State> state) : state_(std::move(state)) {}
Analysis::Analysis(Analysis&&) noexcept = default;
Analysis& Analysis::operator=(Analysis&&) noexcept = default;
Analysis::~Analysis() = default;

const AnalysisOptions& Analysis::options() const { return state_->options; }
const HexMesh& Analysis::mesh() const { return state_->mesh; }
const Topology& Analysis::topology() const { return state_->topo; }
const ValidationReport& Analysis::validation() const { return state_->validation; }
bool Analysis::analysed() const { return state_->analysed; }
const std::string& Analysis::refusal() const { return state_->refusal; }
const SeamReport& Analysis::seams() const { return state_->seams; }

bool Analysis::has(AnalysisStage stage) const {
  if (stage == AnalysisStage::kValidation) return true;
  return state_->analysed && stage <= state_->options.last_stage;
}

namespace {

void require_stage(const Analysis& a, AnalysisStage stage, const char* what) {
  if (!a.has(stage)) throw InternalError(std::string("hexproof::Analysis: ") + what + " was not computed");
}

// Reports the start and the end of one stage to the caller's progress callback.
class StageScope {
 public:
  StageScope(const AnalysisOptions& o, std::string_view name) : o_(o), name_(name) {
    if (o_.progress) o_.progress(name_, false);
  }
  ~StageScope() {
    if (o_.progress) o_.progress(name_, true);
  }
  StageScope(const StageScope&) = delete;
  StageScope& operator=(const StageScope&) = delete;

 private:
  const AnalysisOptions& o_;
  std::string_view name_;
};

}  // namespace

const SingularityGraph& Analysis::singularities() const {
  require_stage(*this, AnalysisStage::kStructure, "the singularity graph");
  return state_->sing;
}
const BaseComplex& Analysis::base_complex() const {
  require_stage(*this, AnalysisStage::kStructure, "the base complex");
  return state_->bc;
}
const FineDual& Analysis::fine_dual() const {
  require_stage(*this, AnalysisStage::kSheets, "the fine dual");
  return state_->dual;
}
const SheetDecomposition& Analysis::sheets() const {
  require_stage(*this, AnalysisStage::kSheets, "the sheet decomposition");
  return *state_->sheets;
}
const std::vector<std::unique_ptr<DualSurfaceAnalysis>>& Analysis::dual_surfaces() const {
  require_stage(*this, AnalysisStage::kDualSurfaces, "the dual surfaces");
  return state_->duals;
}
const ConstraintReport& Analysis::constraints() const {
  require_stage(*this, AnalysisStage::kConstraints, "the constraints report");
  return *state_->constraints;
}

namespace {

void run_structure_stages(Analysis::State& s) {
  const AnalysisOptions& o = s.options;
  {
    StageScope scope(o, "singularities");
    s.sing = SingularityGraph::build(s.topo);
  }
  {
    StageScope scope(o, "base complex");
    s.bc = BaseComplex::build(s.topo, s.sing);
  }
  if (o.last_stage < AnalysisStage::kSheets) return;
  {
    StageScope scope(o, "dual sheets and chords");
    s.dual = FineDual::build(s.topo, StepProgress{o.stage_fraction},
                             o.keep_dual_hex_lists ? DualHexLists::kKeep : DualHexLists::kCountsOnly);
  }
  {
    StageScope scope(o, "base-complex sheets, relations, main sheets");
    s.sheets.emplace(s.bc, o.profile);
  }
  if (o.last_stage < AnalysisStage::kDualSurfaces) return;
  {
    StageScope scope(o, "dual surfaces, 2D base complexes, chords, main chords");
    s.duals = analyse_dual_surfaces(s.mesh, s.topo, s.bc, *s.sheets);
  }
  if (o.last_stage < AnalysisStage::kConstraints) return;
  if (o.beside_constraints) s.wait_beside = o.beside_constraints(s.topo, s.bc, s.duals);
  StageScope scope(o, "constraints");
  ConstraintOptions c;
  c.features.angle_deg = o.constraint_angle_deg;
  c.progress.sink = o.stage_fraction;
  if (s.mesh.feature_tags && o.use_feature_tags) c.features.tags = &*s.mesh.feature_tags;
  s.constraints = measure_constraints(s.mesh, s.topo, s.dual, c);
}

}  // namespace

Analysis analyze(HexMesh mesh, const AnalysisOptions& options) {
  if (!std::isfinite(options.constraint_angle_deg) || options.constraint_angle_deg < 0 ||
      options.constraint_angle_deg > 180)
    throw UsageError("analyze: the constraint angle must be between 0 and 180 degrees");
  std::optional<tbb::global_control> threads;
  if (options.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, options.threads);

  auto s = std::make_unique<Analysis::State>();
  s->options = options;
  s->mesh = std::move(mesh);
  {
    StageScope scope(options, "topology");
    s->topo = Topology::build(s->mesh, StepProgress{options.stage_fraction});
  }
  if (options.validate) {
    StageScope scope(options, "validate");
    ValidateOptions v;
    v.progress.sink = options.stage_fraction;
    s->validation = validate(s->mesh, s->topo, v);
  }
  if (!options.keep_vertex_hexes) s->topo.release_vertex_hexes();
  if (options.last_stage == AnalysisStage::kValidation) return Analysis(std::move(s));
  try {
    require_analysable(s->mesh, s->topo);
  } catch (const InvalidMeshError& e) {
    s->refusal = e.what();
    s->seams = find_seams(s->mesh);
    return Analysis(std::move(s));
  }
  s->analysed = true;
  run_structure_stages(*s);
  return Analysis(std::move(s));
}

}  // namespace hexproof
