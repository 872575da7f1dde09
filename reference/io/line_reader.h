// A line-numbered tokenizer over a whole file held in memory, shared by the text readers.
// Tokens are separated by spaces, tabs, CR, LF, VT and FF (so CRLF files and tab-separated
// columns need nothing special); numbers are converted with std::from_chars. Every failure is
// a ParseError naming the file and the line of the offending token, or its byte offset once
// the reader has been switched to byte positions (binary legacy VTK).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace hexproof::io {

// A token made safe for an error message: at most 40 characters, bytes outside printable
// ASCII written as \xNN, wrapped in single quotes.
std::string quoted(std::string_view token);

// ASCII case-insensitive comparison.
bool iequals(std::string_view a, std::string_view b);
bool istarts_with(std::string_view text, std::string_view prefix);

// Whole-token conversions: false unless the entire token is a number of that kind. A leading
// '+' is accepted (from_chars alone refuses it).
bool parse_int64(std::string_view token, std::int64_t& out);
enum class DoubleParse { kOk, kInvalid, kOutOfRange };
DoubleParse parse_double(std::string_view token, double& out);

constexpr bool is_separator(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// 1-based line of a byte offset: counts the newlines before it (used on error paths only).
std::uint64_t line_of_offset(std::string_view text, std::size_t offset);

class LineReader {
 public:
  // `comment` starts a comment running to the end of the line when it begins a token
  // ('#' for Medit and OVM), or '\0' for none.
  LineReader(std::string_view text, std::string path, char comment = '\0');

  // For text cut out of a larger file: the line number of its first byte.
  void set_first_line(std::uint64_t line) { line_ = token_line_ = line; }

  const std::string& path() const { return path_; }
  std::string_view text() const { return text_; }

  // Skips separators and comments; true when no token is left.
  bool at_end();
  // The next token; at the end of the file fails with "unexpected end of file while reading
  // <what>".
  std::string_view next(std::string_view what);
  // The next token without consuming it; empty at the end of the file.
  std::string_view peek();

  // Line of the last token read (1-based), and the byte offsets around it.
  std::uint64_t line() const { return token_line_; }
  std::size_t token_offset() const { return token_start_; }
  std::size_t offset() const { return pos_; }
  std::size_t bytes_left() const { return text_.size() - pos_; }

  std::int64_t read_int(std::string_view what);
  // Rejects NaN and infinities: "<what> is not finite".
  double read_double(std::string_view what);
  // A non-negative count of items of `tokens_per_item` tokens each, at most `max_count`, and
  // small enough that the items fit in the bytes left (each token needs at least one
  // character and one separator). Checked before the caller allocates anything.
  std::uint64_t read_count(std::string_view what, std::uint64_t tokens_per_item, std::uint64_t max_count);

  // Moves to just after the next '\n' (or to the end of the file).
  void skip_line();
  // The rest of the current line without its line end, moving past the line end.
  std::string_view rest_of_line();
  // Moves forward to an absolute offset (binary data), counting the lines skipped.
  void seek(std::size_t offset);

  // After this, errors name byte offsets instead of lines (binary files, where line numbers
  // mean little).
  void use_byte_positions() { byte_positions_ = true; }

  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail_at_line(std::uint64_t line, const std::string& message) const;
  [[noreturn]] void fail_at_byte(std::uint64_t offset, const std::string& message) const;
  // At the position of an earlier token (an offset from token_offset()).
  [[noreturn]] void fail_at_offset(std::size_t offset, const std::string& message) const;

 private:
  void skip_separators();

  std::string_view text_;
  std::string path_;
  char comment_;
  std::size_t pos_ = 0;
  std::uint64_t line_ = 1;  // line of pos_
  std::size_t token_start_ = 0;
  std::uint64_t token_line_ = 1;
  bool byte_positions_ = false;
};

}  // namespace hexproof::io
