// Format names and the extension rules shared by read_mesh and write_mesh.
#include <algorithm>
#include <cctype>

#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"

namespace hexproof {

const char* format_name(MeshFormat f) {
  switch (f) {
    case MeshFormat::kMedit:
      return "medit";
    case MeshFormat::kVtkLegacy:
      return "vtk-legacy";
    case MeshFormat::kVtu:
      return "vtu";
    case MeshFormat::kOvm:
      return "ovm";
  }
  return "unknown";
}

MeshFormat format_from_name(const std::filesystem::path& path, bool* gzipped) {
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  auto ends_with = [&](const std::string& s) {
    return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  const bool gz = ends_with(".gz");
  if (gz) name.resize(name.size() - 3);
  if (gzipped) *gzipped = gz;
  if (ends_with(".mesh")) return MeshFormat::kMedit;
  if (ends_with(".vtk")) return MeshFormat::kVtkLegacy;
  if (ends_with(".vtu")) return MeshFormat::kVtu;
  if (ends_with(".ovm") || ends_with(".ovmb")) return MeshFormat::kOvm;
  throw ParseError::in_file(path.string(), "unknown mesh format (expected .mesh, .vtk, .vtu or .ovm, optionally .gz)");
}

}  // namespace hexproof
