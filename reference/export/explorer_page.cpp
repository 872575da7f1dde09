#include "reference/export/explorer_page.h"

#include <fstream>
#include <stdexcept>

namespace hexproof {

std::string explorer_page(std::string_view page_template, const nlohmann::json& data) {
  const std::size_t at = page_template.find(kExplorerDataPlaceholder);
  if (at == std::string_view::npos) throw std::invalid_argument("explorer page template has no data placeholder");
  const std::string json = data.dump();
  std::string out;
  out.reserve(page_template.size() + json.size() + 64);
  out.append(page_template.substr(0, at));
  for (std::size_t i = 0; i < json.size(); ++i) {
    out.push_back(json[i]);
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out.push_back('\\');
  }
  out.append(page_template.substr(at + kExplorerDataPlaceholder.size()));
  return out;
}

void write_explorer_page(std::string_view page_template, const nlohmann::json& data,
                         const std::filesystem::path& path) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const std::string page = explorer_page(page_template, data);
  std::ofstream file(path, std::ios::binary);
  file << page;
  file.close();
  if (!file) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace hexproof
