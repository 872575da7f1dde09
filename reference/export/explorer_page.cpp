#include "reference/export/explorer_page.h"

#include <stdexcept>

#include "reference/io/atomic_file.h"
#include "reference/mesh/errors.h"

namespace hexproof {

std::string explorer_page(std::string_view page_template, std::string_view payload) {
  const std::size_t at = page_template.find(kExplorerDataPlaceholder);
  if (at == std::string_view::npos) throw UsageError("explorer page template has no data placeholder");
  std::string out;
  out.reserve(page_template.size() + payload.size());
  out.append(page_template.substr(0, at));
  out.append(payload);
  out.append(page_template.substr(at + kExplorerDataPlaceholder.size()));
  return out;
}

void write_explorer_page(std::string_view page_template, const ExplorerData& data, const std::filesystem::path& path) {
  if (path.has_parent_path()) io::make_output_folder(path.parent_path());
  io::write_file_atomically(path, explorer_page(page_template, explorer_payload(data)));
}

}  // namespace hexproof
