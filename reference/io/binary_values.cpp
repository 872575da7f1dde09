#include "reference/io/binary_values.h"

#include <cmath>
#include <limits>

#include "reference/io/line_reader.h"

namespace hexproof::io {

std::optional<ScalarType> vtu_scalar_type(std::string_view name) {
  struct Entry {
    std::string_view name;
    ScalarType type;
  };
  static constexpr Entry kTypes[] = {
      {"Int8", ScalarType::kInt8},       {"UInt8", ScalarType::kUInt8},   {"Int16", ScalarType::kInt16},
      {"UInt16", ScalarType::kUInt16},   {"Int32", ScalarType::kInt32},   {"UInt32", ScalarType::kUInt32},
      {"Int64", ScalarType::kInt64},     {"UInt64", ScalarType::kUInt64}, {"Float32", ScalarType::kFloat32},
      {"Float64", ScalarType::kFloat64}, {"Char", ScalarType::kInt8},     {"UChar", ScalarType::kUInt8},
      {"Short", ScalarType::kInt16},     {"UShort", ScalarType::kUInt16}, {"Int", ScalarType::kInt32},
      {"UInt", ScalarType::kUInt32},     {"Float", ScalarType::kFloat32}, {"Double", ScalarType::kFloat64},
  };
  for (const auto& e : kTypes) {
    if (e.name == name) return e.type;
  }
  return std::nullopt;
}

std::optional<ScalarType> legacy_scalar_type(std::string_view name) {
  struct Entry {
    std::string_view name;
    ScalarType type;
  };
  // vtkIdType is written as 32-bit int by VTK's legacy writer; long as 64 bits (LP64).
  static constexpr Entry kTypes[] = {
      {"unsigned_char", ScalarType::kUInt8},
      {"char", ScalarType::kInt8},
      {"signed_char", ScalarType::kInt8},
      {"unsigned_short", ScalarType::kUInt16},
      {"short", ScalarType::kInt16},
      {"unsigned_int", ScalarType::kUInt32},
      {"int", ScalarType::kInt32},
      {"unsigned_long", ScalarType::kUInt64},
      {"long", ScalarType::kInt64},
      {"unsigned_long_long", ScalarType::kUInt64},
      {"long_long", ScalarType::kInt64},
      {"float", ScalarType::kFloat32},
      {"double", ScalarType::kFloat64},
      {"vtkIdType", ScalarType::kInt32},
      {"vtktypeint8", ScalarType::kInt8},
      {"vtktypeuint8", ScalarType::kUInt8},
      {"vtktypeint16", ScalarType::kInt16},
      {"vtktypeuint16", ScalarType::kUInt16},
      {"vtktypeint32", ScalarType::kInt32},
      {"vtktypeuint32", ScalarType::kUInt32},
      {"vtktypeint64", ScalarType::kInt64},
      {"vtktypeuint64", ScalarType::kUInt64},
      {"vtktypefloat32", ScalarType::kFloat32},
      {"vtktypefloat64", ScalarType::kFloat64},
  };
  for (const auto& e : kTypes) {
    if (iequals(e.name, name)) return e.type;
  }
  return std::nullopt;
}

namespace {
std::int64_t sign_extend(std::uint64_t v, std::size_t size) {
  if (size == 8) return static_cast<std::int64_t>(v);
  const std::uint64_t sign = std::uint64_t{1} << (8 * size - 1);
  return static_cast<std::int64_t>((v ^ sign) - sign);
}
}  // namespace

double load_as_double(const unsigned char* p, ScalarType t, bool big_endian) {
  const std::size_t size = scalar_size(t);
  const std::uint64_t bits = load_uint(p, size, big_endian);
  switch (t) {
    case ScalarType::kFloat32: {
      float f;
      const auto b = static_cast<std::uint32_t>(bits);
      std::memcpy(&f, &b, 4);
      return f;
    }
    case ScalarType::kFloat64: {
      double d;
      std::memcpy(&d, &bits, 8);
      return d;
    }
    case ScalarType::kUInt8:
    case ScalarType::kUInt16:
    case ScalarType::kUInt32:
    case ScalarType::kUInt64:
      return static_cast<double>(bits);
    default:
      return static_cast<double>(sign_extend(bits, size));
  }
}

bool load_as_int(const unsigned char* p, ScalarType t, bool big_endian, std::int64_t& out) {
  const std::size_t size = scalar_size(t);
  if (is_floating(t)) {
    const double d = load_as_double(p, t, big_endian);
    // Only exact integers in a safe range.
    if (!(d >= -9.0e15 && d <= 9.0e15) || std::trunc(d) != d) return false;
    out = static_cast<std::int64_t>(d);
    return true;
  }
  const std::uint64_t bits = load_uint(p, size, big_endian);
  switch (t) {
    case ScalarType::kUInt8:
    case ScalarType::kUInt16:
    case ScalarType::kUInt32:
      out = static_cast<std::int64_t>(bits);
      return true;
    case ScalarType::kUInt64:
      if (bits > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return false;
      out = static_cast<std::int64_t>(bits);
      return true;
    default:
      out = sign_extend(bits, size);
      return true;
  }
}

}  // namespace hexproof::io
