#include "cli/explorer_output.h"

#include <cstdio>

#include "cli/explorer_template.h"
#include "reference/export/explorer_page.h"

namespace hexproof::cli {

bool write_explorer_file(const ExplorerInputs& inputs, const std::filesystem::path& path) {
  if (!explorer_available()) {
    std::fprintf(stderr, "hexproof: note: built without the explorer (HEXPROOF_EXPLORER=OFF), no %s\n",
                 path.string().c_str());
    return false;
  }
  write_explorer_page(explorer_template(), explorer_data(inputs), path);
  return true;
}

}  // namespace hexproof::cli
