// Reads a hex mesh, runs hexproof's analysis and prints its base-complex components and main
// sheets: what a project checking its own implementation against hexproof starts from.
#include <cstdio>
#include <exception>

#include "reference/analysis/analysis.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: structure_summary MESH\n");
    return 2;
  }
  try {
    hexproof::AnalysisOptions options;
    options.last_stage = hexproof::AnalysisStage::kSheets;  // no dual surfaces, no constraints
    const hexproof::Analysis a = hexproof::analyze(hexproof::read_mesh(argv[1]).mesh, options);
    std::printf("%zu hexes, %s\n", a.mesh().hex_count(), a.validation().valid() ? "valid" : "invalid");
    if (!a.analysed()) {
      std::printf("not analysable: %s\n", a.refusal().c_str());
      return 1;
    }
    std::printf("components: %zu\n", static_cast<std::size_t>(a.base_complex().component_count()));
    std::printf("base-complex sheets: %zu\n", static_cast<std::size_t>(a.sheets().sheets().sheet_count()));
    std::printf("main sheets:");
    for (const hexproof::SheetId s : a.sheets().main().main) std::printf(" %u", static_cast<unsigned>(s.value));
    std::printf("\n||M||_F of the main sheets: %.4f\n", a.sheets().main().main_metrics.frobenius);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "structure_summary: %s\n", e.what());
    return 2;
  }
}
