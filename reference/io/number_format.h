// Shortest round-trip number formatting for the text writers: std::to_chars gives the
// shortest decimal that reads back to the same double, so write-then-read is exact.
#pragma once

#include <charconv>
#include <cstdint>
#include <string>

namespace hexproof::io {

inline void append_number(std::string& out, double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, result.ptr);
}

inline void append_number(std::string& out, std::uint64_t v) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, result.ptr);
}

}  // namespace hexproof::io
