#include "cli/output.h"

#include <fstream>
#include <iostream>
#include <stdexcept>

namespace hexproof::cli {

void write_json(const nlohmann::json& doc, const std::string& target) {
  const std::string text = doc.dump(2) + "\n";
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
