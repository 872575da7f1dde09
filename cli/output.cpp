#include "cli/output.h"

#include <fstream>
#include <iostream>
#include <stdexcept>

namespace hexproof::cli {

void write_json(const nlohmann::json& doc, const std::string& target, const DeferredJson& deferred) {
  // Indented when small enough to read; past a few megabytes (per-entity lists of a large
  // mesh) indentation only multiplies the size, so the document is written compact.
  if (target == "-") {
    write_json_stream(doc, deferred, std::cout, kIndentLimit);
    std::cout << std::flush;
    return;
  }
  std::ofstream out(target, std::ios::binary);
  write_json_stream(doc, deferred, out, kIndentLimit);
  out.close();
  if (!out) throw std::runtime_error("cannot write " + target);
}

}  // namespace hexproof::cli
