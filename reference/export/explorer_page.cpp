#include "reference/export/explorer_page.h"

#include <fstream>
#include <stdexcept>

namespace hexproof {

std::string explorer_page(std::string_view page_template, std::string_view payload) {
  const std::size_t at = page_template.find(kExplorerDataPlaceholder);
  if (at == std::string_view::npos) throw std::invalid_argument("explorer page template has no data placeholder");
  std::string out;
  out.reserve(page_template.size() + payload.size());
  out.append(page_template.substr(0, at));
  out.append(payload);
  out.append(page_template.substr(at + kExplorerDataPlaceholder.size()));
  return out;
}

void write_explorer_page(std::string_view page_template, const ExplorerData& data, const std::filesystem::path& path) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const std::string page = explorer_page(page_template, explorer_payload(data));
  std::ofstream file(path, std::ios::binary);
  file << page;
  file.close();
  if (!file) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace hexproof
