// write_mesh and write_mesh_bytes: pick the writer, gzip when asked, write the file.
#include <stdexcept>

#include "reference/io/atomic_file.h"
#include "reference/io/gzip.h"
#include "reference/io/medit_writer.h"
#include "reference/io/mesh_io.h"
#include "reference/io/vtk_writer.h"
#include "reference/io/vtu_writer.h"
#include "reference/mesh/errors.h"

namespace hexproof {

std::string write_mesh_bytes(const HexMesh& mesh, MeshFormat format, bool gzipped, const MeshFields& fields) {
  std::string bytes;
  switch (format) {
    case MeshFormat::kMedit:
      bytes = io::write_medit(mesh);
      break;
    case MeshFormat::kVtkLegacy:
      bytes = io::write_vtk_legacy(mesh, fields);
      break;
    case MeshFormat::kVtu:
      bytes = io::write_vtu(mesh, fields);
      break;
    case MeshFormat::kOvm:
      throw UsageError("writing OpenVolumeMesh is not supported; write .mesh, .vtk or .vtu");
  }
  return gzipped ? io::gzip(bytes) : bytes;
}

MeshFormat writable_format_from_name(const std::filesystem::path& path, bool* gzipped) {
  const MeshFormat format = format_from_name(path, gzipped);
  if (format == MeshFormat::kOvm) {
    throw UsageError(path.string() + ": writing OpenVolumeMesh is not supported; write .mesh, .vtk or .vtu");
  }
  return format;
}

void write_mesh(const HexMesh& mesh, const std::filesystem::path& path, const MeshFields& fields) {
  bool gzipped = false;
  const MeshFormat format = writable_format_from_name(path, &gzipped);
  const std::string bytes = write_mesh_bytes(mesh, format, gzipped, fields);
  io::write_file_atomically(path, bytes);  // never a half-written file, never over an input
}

}  // namespace hexproof
