// The bundled explorer page (explorer/ built by node at configure/build time), embedded in the
// binary by a generated source; a build with HEXPROOF_EXPLORER=OFF embeds none.
#pragma once

#include <string>

namespace hexproof::cli {

bool explorer_available();
// The page template with its data placeholder (empty when !explorer_available()).
const std::string& explorer_template();

}  // namespace hexproof::cli
