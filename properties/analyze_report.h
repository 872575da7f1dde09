// The whole report `hexproof analyze FILE --json -` writes (file, format, validation,
// structure, dual surfaces, constraints with the default feature angle), built from a mesh file
// without the command line: crosscheck writes it as a case's reference.json, so that the
// README's "reference.json is `hexproof analyze mesh.mesh --json -`" holds to the byte.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "reference/matrix/complexity_matrix.h"

namespace hexproof::properties {

// `file` is the name written as "file" (the path the command would be given). Throws what
// read_mesh throws.
nlohmann::json analyze_report(const std::filesystem::path& path, const std::string& file,
                              MetricProfile profile = MetricProfile::kPaper);

}  // namespace hexproof::properties
