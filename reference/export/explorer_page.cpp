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

// The page goes straight to the file, piece by piece (no copy of the whole page in memory).
void write_explorer_page(std::string_view page_template, const ExplorerData& data, const std::filesystem::path& path) {
  const std::size_t at = page_template.find(kExplorerDataPlaceholder);
  if (at == std::string_view::npos) throw UsageError("explorer page template has no data placeholder");
  const std::vector<std::string> pieces = explorer_payload_pieces(data);
  if (path.has_parent_path()) io::make_output_folder(path.parent_path());
  io::AtomicFile file(path);
  file.write(page_template.substr(0, at));
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (k > 0) file.write("\n");
    file.write(pieces[k]);
  }
  file.write(page_template.substr(at + kExplorerDataPlaceholder.size()));
  file.commit();
}

}  // namespace hexproof
