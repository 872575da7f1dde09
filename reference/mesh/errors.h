// The exception types hexproof throws, one per kind of failure. The command line catches them
// and sets the exit code (cli/exit_codes.h):
//   UsageError       -> 2  an argument or option the caller gave is out of its domain
//   ParseError       -> 2  an input file cannot be read (names the file and the line or byte)
//   InputError       -> 2  an input was read but this operation cannot take it (a surface that
//                          is not closed, a mesh that is not manifold for a sheet operation)
//   InvalidMeshError -> 1  an input was read but the stage that threw cannot process it
//   InternalError    -> 4  an invariant of hexproof itself failed: a bug, never the input's fault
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

// A caller's argument is out of its domain: a malformed option value, an empty selection, a
// parameter outside its range. Derives from std::invalid_argument, which it replaces.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// An input was read, but the operation given it cannot use it: a surface that is not closed or
// not orientable, a mesh that is not manifold where a sheet operation needs one. Derives from
// std::invalid_argument, like UsageError, because the input is an argument of the function.
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The mesh was read but cannot be processed by the stage that threw (e.g. a face shared by
// three hexes when sheets are asked for).
class InvalidMeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A condition hexproof's own code guarantees did not hold (a template that does not fit, a
// writer used out of order): the input is not to blame, and the message asks for a report.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace hexproof
