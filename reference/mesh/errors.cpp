#include "reference/mesh/errors.h"

namespace hexproof {
namespace {
std::string format(const std::string& path, ParseError::Where where, std::uint64_t pos, const std::string& message) {
  switch (where) {
    case ParseError::Where::kLine:
      return path + ":" + std::to_string(pos) + ": " + message;
    case ParseError::Where::kByte:
      return path + ": byte " + std::to_string(pos) + ": " + message;
    case ParseError::Where::kFile:
      break;
  }
  return path + ": " + message;
}
}  // namespace

ParseError::ParseError(std::string path, Where where, std::uint64_t position, std::string message)
    : std::runtime_error(format(path, where, position, message)),
      path_(std::move(path)),
      where_(where),
      position_(position),
      message_(std::move(message)) {}

}  // namespace hexproof
