#include "cli/output.h"

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "reference/io/atomic_file.h"

namespace hexproof::cli {
namespace {

// The names analyze/constraints --out write into their folder (AtomicFile's registry of
// protected inputs still guards any name missing here).
bool is_out_dir_file(const std::string& name) {
  static const char* const kFixed[] = {"report.md",       "base_complex.vtu",  "singularities.vtu",
                                       "sheets.vtu",      "dual_surfaces.vtu", "dual_surfaces_coarse.vtu",
                                       "chords.vtu",      "features.vtu",      "matrix.svg",
                                       "main_matrix.svg", "matrix.png",        "main_matrix.png",
                                       "explorer.html"};
  for (const char* f : kFixed) {
    if (name == f) return true;
  }
  return name.starts_with("chord_matrix_sheet_");
}

// Throws when a file of `out_dir` that --out would replace is one of the inputs (also through a
// link).
void refuse_out_dir_over_inputs(const std::vector<std::string>& inputs, const std::string& out_dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(out_dir, ec)) return;
  for (const auto& entry : std::filesystem::directory_iterator(out_dir, ec)) {
    if (!is_out_dir_file(entry.path().filename().string())) continue;
    for (const std::string& in : inputs) {
      if (!in.empty() && in != "-") io::refuse_same_file(in, entry.path());
    }
  }
}

}  // namespace

void write_json(const nlohmann::json& doc, const std::string& target, const DeferredJson& deferred) {
  // Indented when small enough to read; past a few megabytes (per-entity lists of a large
  // mesh) indentation only multiplies the size, so the document is written compact.
  if (target == "-") {
    write_json_stream(doc, deferred, std::cout, kIndentLimit);
    std::cout << std::flush;
    return;
  }
  io::AtomicFile file(target);
  write_json_stream(doc, deferred, file.stream(), kIndentLimit);
  file.commit();
}

std::string& inputs_text() {
  static std::string text;
  return text;
}

std::string command_inputs() { return inputs_text(); }

void refuse_outputs_over_inputs(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs,
                                const std::string& out_dir) {
  for (const std::string& in : inputs) {
    if (in.empty() || in == "-") continue;
    inputs_text() += (inputs_text().empty() ? "" : ", ") + in;
    io::protect_input(in);
    for (const std::string& out : outputs) {
      if (!out.empty() && out != "-") io::refuse_same_file(in, out);
    }
  }
  if (!out_dir.empty()) refuse_out_dir_over_inputs(inputs, out_dir);
}

}  // namespace hexproof::cli
