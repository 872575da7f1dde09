// Fixed-size binary numbers in either byte order, as legacy VTK (always big-endian) and VTK XML
// (byte_order attribute) store them. Loads go through memcpy, so unaligned data is fine.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

namespace hexproof::io {

enum class ScalarType { kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kInt64, kUInt64, kFloat32, kFloat64 };

constexpr std::size_t scalar_size(ScalarType t) {
  switch (t) {
    case ScalarType::kInt8:
    case ScalarType::kUInt8:
      return 1;
    case ScalarType::kInt16:
    case ScalarType::kUInt16:
      return 2;
    case ScalarType::kInt32:
    case ScalarType::kUInt32:
    case ScalarType::kFloat32:
      return 4;
    case ScalarType::kInt64:
    case ScalarType::kUInt64:
    case ScalarType::kFloat64:
      return 8;
  }
  return 1;
}
constexpr bool is_floating(ScalarType t) { return t == ScalarType::kFloat32 || t == ScalarType::kFloat64; }

// VTK XML type names: Int8 ... UInt64, Float32, Float64 (and the older Char/UChar/Int/Float
// spellings some writers use).
std::optional<ScalarType> vtu_scalar_type(std::string_view name);
// Legacy VTK type names (case-insensitive): unsigned_char, char, short, int, long, float,
// double, vtkIdType, vtktypeint8 ... vtktypefloat64. `bit` is not a ScalarType (it is packed).
std::optional<ScalarType> legacy_scalar_type(std::string_view name);

inline std::uint64_t load_uint(const unsigned char* p, std::size_t size, bool big_endian) {
  std::uint64_t v = 0;
  if (big_endian) {
    for (std::size_t i = 0; i < size; ++i) v = v << 8 | p[i];
  } else {
    for (std::size_t i = size; i-- > 0;) v = v << 8 | p[i];
  }
  return v;
}

// The value at p as a double (integers converted exactly when they fit in 53 bits).
double load_as_double(const unsigned char* p, ScalarType t, bool big_endian);

// The value at p as an integer; false for a float that is not an integer, or a UInt64 above
// INT64_MAX.
bool load_as_int(const unsigned char* p, ScalarType t, bool big_endian, std::int64_t& out);

inline void append_uint(std::string& out, std::uint64_t v, std::size_t size, bool big_endian) {
  char bytes[8];
  for (std::size_t i = 0; i < size; ++i) {
    const std::size_t shift = 8 * (big_endian ? size - 1 - i : i);
    bytes[i] = static_cast<char>(v >> shift & 0xff);
  }
  out.append(bytes, size);
}
inline void append_double(std::string& out, double v, bool big_endian) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  append_uint(out, bits, 8, big_endian);
}
inline void append_float(std::string& out, float v, bool big_endian) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, 4);
  append_uint(out, bits, 4, big_endian);
}

}  // namespace hexproof::io
