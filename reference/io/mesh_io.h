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
#include <optional>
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
  std::string format_detail;         // e.g. "vtk-legacy 3.1 ascii", "medit 1"
  std::vector<std::string> skipped;  // sections skipped, e.g. "Quadrilaterals (422)"
  std::uint64_t retyped_hexes = 0;   // 8-point cells of another declared type read as hexahedra
};

struct ReadResult {
  HexMesh mesh;
  ReadInfo info;
};

// Default cap on the decompressed size of gzip data (whole .gz files and zlib-compressed .vtu
// arrays): 2 GiB. Larger data is refused with a ParseError instead of exhausting memory.
inline constexpr std::uint64_t kDefaultMaxDecompressedBytes = std::uint64_t{2} << 30;

// A second cap, relative to the file's own size, keeps a small file from decoding to gigabytes
// (a 1.5 MB gzip of 1.5 GB of zeros, a VTU zlib block of 1.9 GB): the decompressed data of one
// file (gzip and every zlib array alike) may be at most kMaxInflationRatio times the file's size,
// or kInflationFloorBytes, whichever is larger. Real meshes compress 2 to 10 times.
inline constexpr std::uint64_t kMaxInflationRatio = 100;
inline constexpr std::uint64_t kInflationFloorBytes = std::uint64_t{128} << 20;

struct ReadOptions {
  std::uint64_t max_decompressed_bytes = kDefaultMaxDecompressedBytes;
  std::uint64_t max_inflation_ratio = kMaxInflationRatio;  // 0: no cap relative to the file size
  bool retype_hex = false;  // legacy VTK: read 8-point cells of any declared type as hexahedra
};

// The decompression cap for a file of `file_bytes` bytes: max_decompressed_bytes, lowered to
// max(kInflationFloorBytes, max_inflation_ratio * file_bytes).
std::uint64_t decompression_limit(const ReadOptions& options, std::uint64_t file_bytes);

// Reads a mesh file. The format comes from the extension (format_from_name); when the extension
// is unknown, from the first bytes (sniff_format). gzip data is recognised by its magic bytes
// whatever the name. Throws ParseError (also when the file cannot be opened).
ReadResult read_mesh(const std::filesystem::path& path, const ReadOptions& options = {});

// Reads from bytes already in memory; `name` is used in messages. gzip data (magic 1f 8b) is
// decompressed first, then parsed as `format`. This is what the fuzz harnesses call.
// Throws ParseError.
ReadResult read_mesh_bytes(std::string_view bytes, const std::string& name, MeshFormat format,
                           const ReadOptions& options = {});

// The format the first bytes announce ("MeshVersionFormatted", "# vtk DataFile", "<?xml" /
// "<VTKFile", "OVM ASCII" / "OVMB"), or nullopt. Does not look inside gzip data.
std::optional<MeshFormat> sniff_format(std::string_view bytes);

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
// Output is deterministic: the same mesh and fields give the same bytes. Medit files carry no
// fields. Throws ParseError for an unknown extension (format_from_name), UsageError
// for .ovm (not writable), a non-finite coordinate or a field array of the wrong length, and
// std::runtime_error (with the path) on I/O failure.
void write_mesh(const HexMesh& mesh, const std::filesystem::path& path, const MeshFields& fields = {});

// The bytes write_mesh would write. Throws as write_mesh does, except for I/O.
std::string write_mesh_bytes(const HexMesh& mesh, MeshFormat format, bool gzipped, const MeshFields& fields = {});

// Format from a file name (.mesh, .vtk, .vtu, .ovm, and .ovmb, which the OVM reader refuses
// with a clear message), or throws ParseError naming the unknown extension.
MeshFormat format_from_name(const std::filesystem::path& path, bool* gzipped = nullptr);

// format_from_name for a file to write: also throws UsageError, naming the file,
// for .ovm, which hexproof does not write. Commands call it before reading anything.
MeshFormat writable_format_from_name(const std::filesystem::path& path, bool* gzipped = nullptr);

const char* format_name(MeshFormat f);

}  // namespace hexproof
