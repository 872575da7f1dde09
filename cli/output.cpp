#include "cli/output.h"

#include <fstream>
#include <iostream>
#include <stdexcept>

namespace hexproof::cli {

void write_json(const nlohmann::json& doc, const std::string& target) {
  // Indented when small enough to read; past a few megabytes (per-entity lists of a large
  // mesh) indentation only multiplies the size, so the document is written compact.
  std::string text = doc.dump();
  if (text.size() < kIndentLimit) text = doc.dump(2);
  text += "\n";
  if (target == "-") {
    std::cout << text << std::flush;
    return;
  }
  std::ofstream out(target, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + target);
}

}  // namespace hexproof::cli
