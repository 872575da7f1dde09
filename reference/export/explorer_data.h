// The data blob of the browser explorer (`hexproof explore`, `analyze --out`): what the page's
// views draw, as little-endian typed arrays in base64, and the JSON report sections its numbers
// come from. Layout of every array: docs/explorer.md ("Data").
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reference/base_complex/base_complex.h"
#include "reference/constraints/constraints.h"
#include "reference/dual/fine_dual.h"
#include "reference/mesh/hex_mesh.h"
#include "reference/report/dual_surfaces_report.h"
#include "reference/report/json_stream.h"
#include "reference/sheets/sheet_decomposition.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/topology.h"

namespace hexproof {

// The stages' results the page shows. `mesh`, `topo` and `validation_json` are always set; the
// analysis pointers are all set (an analysed mesh) or all null (a mesh whose structure is not
// defined: the page then shows the validation only, with `reason`).
struct ExplorerInputs {
  std::string title;             // the mesh file name
  std::string summary;           // the text `hexproof analyze` prints
  std::string reason;            // why the analysis was not done (empty when it was)
  nlohmann::json validation_json;  // the validation report as `hexproof validate --json` writes it
  const HexMesh* mesh = nullptr;
  const Topology* topo = nullptr;
  const SingularityGraph* sing = nullptr;
  const BaseComplex* bc = nullptr;
  const FineDual* dual = nullptr;
  const SheetDecomposition* sheets = nullptr;
  const DualSurfaceAnalyses* duals = nullptr;
  const ConstraintReport* constraints = nullptr;
  // Leave out the arrays the page can rebuild from others (the `derived` flags of the meta).
  // False sends every array as the analysis has it: a larger page, against which the page's own
  // rebuilding is checked (`hexproof explore --all-arrays`, explorer/test/derived_arrays.mjs).
  bool derive = true;

  bool analysed() const { return bc != nullptr; }
};

// The blob: `meta` is {"format": "hexproof-explorer-7", "title", "summary": [lines],
// "analysed", "reason", "report": {...JSON report sections...}, "frame": {"origin", "step"},
// "arrays": {name: {"type": "f32"|"u32"|"u8", "count", "offset", "encoding":
// "plain"|"delta"|"quantized"}}}; `segments` hold the arrays, each at its 4-aligned offset, 4-byte
// ones in byte planes (explorer_data.cpp, docs/explorer.md "Data"). Deterministic: the same inputs give the same bytes.
// The report's long lists (the dual surfaces', the constraints' and the sheets' quality lists)
// stand in `meta` as placeholders of `deferred`, whose writers read the analysis: it must
// outlive the data until the payload is written. explorer_meta gives the whole meta.
struct ExplorerData {
  nlohmann::json meta;
  // The arrays' bytes, in segments one after another (as the parts of the page were made; each
  // but the last a multiple of 4 long): offsets count from the first one's start.
  std::vector<std::string> segments;
  std::size_t first_bytes = 0;  // bytes [0, first_bytes): the arrays the page's first frame draws
  std::shared_ptr<const DeferredJson> deferred;
  std::size_t byte_count() const;
};
// The segments joined (for tests and tools).
std::string explorer_bytes(const ExplorerData& data);

// The part of the page that needs only the dual surfaces and the base complex (their polygons,
// the chord skeletons' codes and the check of the hex complex: a third of the writing on fine
// base complexes), made while the analysis goes on with the constraints
// (AnalysisOptions::beside_constraints), in a low-priority task arena so that it takes only the
// cores the constraints leave idle. explorer_data takes what is done and makes the rest.
class ExplorerHeadStart {
 public:
  ExplorerHeadStart();
  ~ExplorerHeadStart();  // waits for the work
  ExplorerHeadStart(const ExplorerHeadStart&) = delete;
  ExplorerHeadStart& operator=(const ExplorerHeadStart&) = delete;
  // Starts the work on `duals` (once; a second call is ignored). `topo` and `bc` are the
  // analysis's, for the check that the page may rebuild the base complex from corners.
  void start(const Topology& topo, const BaseComplex& bc, const DualSurfaceAnalyses& duals);
  // Stops the work (no new surface is begun: explorer_data codes the rest) and waits for what
  // has begun; an error it met is kept for explorer_data to throw.
  void wait() noexcept;
  struct Work;
  // The finished work when it was made from `duals` (explorer_data's) and not taken before, else
  // null. Waits first; rethrows the work's error. explorer_data uses the work up.
  Work* take(const DualSurfaceAnalyses& duals);

 private:
  std::unique_ptr<Work> work_;
};

// `head_start`, when given, is waited for and used for the arrays it holds.
ExplorerData explorer_data(const ExplorerInputs& in, ExplorerHeadStart* head_start = nullptr);

// What the page carries: the packed payload (meta length as u32 LE, meta JSON, zero padding to
// a multiple of 4, bytes) cut into pieces, each one gzip member in base64, separated by '\n'.
// Up to kExplorerPieceBytes packed bytes it is one piece; beyond, the first piece ends with the
// first frame's arrays (`first_bytes`) and the others are kExplorerPieceBytes long, deflated
// side by side. Only base64 characters and newlines, so nothing in it can end the script element.
inline constexpr std::size_t kExplorerPieceBytes = std::size_t{1} << 20;
std::string explorer_payload(const ExplorerData& data);
// The same pieces one by one (each gzip member in base64), for a writer that streams them.
std::vector<std::string> explorer_payload_pieces(const ExplorerData& data);

// The meta as the page gets it, its deferred lists written out (for tests and tools).
nlohmann::json explorer_meta(const ExplorerData& data);

// One typed array decoded back (for tests and tools), as the page decodes it: the values as
// doubles (exact for u32 and u8; points within half a quantization step, meta.frame.step / 2,
// plus float rounding). Throws std::out_of_range for an unknown name.
std::vector<double> explorer_array(const ExplorerData& data, const std::string& name);

}  // namespace hexproof
