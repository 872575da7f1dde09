// Reading and writing hex meshes. The format is chosen from the file name (.mesh, .vtk, .vtu,
// .ovm, each optionally followed by .gz); reading also sniffs the first bytes when the
// extension is unknown.
//
// Every reader throws ParseError naming the file, the line (or byte offset in binary data) and
// the problem. Declared counts are checked against the bytes left before anything is
// allocated, every vertex index against the vertex count, and non-hex cells are refused with
// their index and type.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "reference/mesh/hex_mesh.h"

namespace hexproof {

enum class MeshFormat { kMedit, kVtkLegacy, kVtu, kOvm };

// What a reader learnt besides the mesh itself.
struct ReadInfo {
  MeshFormat format = MeshFormat::kMedit;
  bool gzipped = false;
  std::string format_detail;           // e.g. "vtk-legacy 3.1 ascii", "medit 1"
  std::vector<std::string> skipped;     // sections skipped, e.g. "Quadrilaterals (422)"
};

struct ReadResult {
  HexMesh mesh;
  ReadInfo info;
};

// Reads a mesh file. Throws ParseError.
ReadResult read_mesh(const std::filesystem::path& path);

// Reads from bytes already in memory; `name` is used for the format and in messages.
// This is what the fuzz harnesses call. Throws ParseError.
ReadResult read_mesh_bytes(std::string_view bytes, const std::string& name, MeshFormat format);

// A named array attached to points or cells when writing .vtu (and .vtk).
struct DataArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  // written as Float64
};
struct IntArray {
  std::string name;
  int components = 1;
  std::vector<std::int64_t> values;  // written as Int64
};
struct MeshFields {
  std::vector<DataArray> point_data, cell_data;
  std::vector<IntArray> point_ints, cell_ints;
};

// Writes a mesh; format from the extension (.mesh, .vtk = binary legacy, .vtu; + .gz).
// Throws std::runtime_error (with the path) on I/O failure.
void write_mesh(const HexMesh& mesh, const std::filesystem::path& path, const MeshFields& fields = {});

// Format from a file name, or throws ParseError naming the unknown extension.
MeshFormat format_from_name(const std::filesystem::path& path, bool* gzipped = nullptr);

const char* format_name(MeshFormat f);

}  // namespace hexproof
