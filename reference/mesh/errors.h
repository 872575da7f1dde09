// The exception types hexproof throws. The command line catches them and sets the exit code:
// ParseError and UsageError -> 2 (unreadable input), InvalidMeshError -> 1 (read but invalid).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace hexproof {

// A file could not be read. Names the file, the line (text formats) or the byte offset
// (binary data), and the problem.
class ParseError : public std::runtime_error {
 public:
  enum class Where { kLine, kByte, kFile };

  ParseError(std::string path, Where where, std::uint64_t position, std::string message);

  static ParseError at_line(std::string path, std::uint64_t line, std::string message) {
    return {std::move(path), Where::kLine, line, std::move(message)};
  }
  static ParseError at_byte(std::string path, std::uint64_t offset, std::string message) {
    return {std::move(path), Where::kByte, offset, std::move(message)};
  }
  static ParseError in_file(std::string path, std::string message) {
    return {std::move(path), Where::kFile, 0, std::move(message)};
  }

  const std::string& path() const { return path_; }
  Where where() const { return where_; }
  std::uint64_t position() const { return position_; }
  const std::string& message() const { return message_; }

 private:
  std::string path_;
  Where where_;
  std::uint64_t position_;
  std::string message_;
};

// The mesh was read but cannot be processed by the stage that threw (e.g. a face shared by
// three hexes when sheets are asked for).
class InvalidMeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hexproof
