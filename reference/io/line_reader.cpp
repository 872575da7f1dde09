#include "reference/io/line_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "reference/mesh/errors.h"

namespace hexproof::io {

std::string quoted(std::string_view token) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out = "'";
  const std::size_t shown = std::min<std::size_t>(token.size(), 40);
  for (std::size_t i = 0; i < shown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (shown < token.size()) out += "...";
  out += '\'';
  return out;
}

namespace {
char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }
}  // namespace

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

bool istarts_with(std::string_view text, std::string_view prefix) {
  return text.size() >= prefix.size() && iequals(text.substr(0, prefix.size()), prefix);
}

namespace {
// Drops one leading '+'; false when what is left cannot start a number ("+-1", "++1", "").
bool strip_plus(std::string_view& token) {
  if (!token.empty() && token[0] == '+') {
    token.remove_prefix(1);
    if (!token.empty() && (token[0] == '-' || token[0] == '+')) return false;
  }
  return !token.empty();
}
}  // namespace

bool parse_int64(std::string_view token, std::int64_t& out) {
  if (!strip_plus(token)) return false;
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && ptr == end;
}

DoubleParse parse_double(std::string_view token, double& out) {
  if (!strip_plus(token)) return DoubleParse::kInvalid;
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, out, std::chars_format::general);
  if (ptr != end) return DoubleParse::kInvalid;
  if (ec == std::errc::result_out_of_range) return DoubleParse::kOutOfRange;
  return ec == std::errc() ? DoubleParse::kOk : DoubleParse::kInvalid;
}

std::uint64_t line_of_offset(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 +
         static_cast<std::uint64_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

LineReader::LineReader(std::string_view text, std::string path, char comment)
    : text_(text), path_(std::move(path)), comment_(comment) {
  // A UTF-8 byte order mark (editors on Windows add one) is not part of the first token.
  if (text_.starts_with("\xEF\xBB\xBF")) pos_ = 3;
}

void LineReader::skip_separators() {
  const std::size_t n = text_.size();
  while (pos_ < n) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (is_separator(c)) {
      ++pos_;
    } else if (comment_ != '\0' && c == comment_) {
      while (pos_ < n && text_[pos_] != '\n') ++pos_;
    } else {
      return;
    }
  }
}

bool LineReader::at_end() {
  skip_separators();
  return pos_ >= text_.size();
}

std::string_view LineReader::next(std::string_view what) {
  skip_separators();
  if (pos_ >= text_.size()) {
    token_start_ = pos_;
    token_line_ = line_;
    fail("unexpected end of file while reading " + std::string(what));
  }
  token_start_ = pos_;
  token_line_ = line_;
  const std::size_t n = text_.size();
  while (pos_ < n && !is_separator(text_[pos_])) ++pos_;
  return text_.substr(token_start_, pos_ - token_start_);
}

std::string_view LineReader::peek() {
  skip_separators();
  std::size_t end = pos_;
  while (end < text_.size() && !is_separator(text_[end])) ++end;
  return text_.substr(pos_, end - pos_);
}

std::int64_t LineReader::read_int(std::string_view what) {
  const std::string_view token = next(what);
  std::int64_t value = 0;
  if (!parse_int64(token, value)) {
    fail("expected an integer for " + std::string(what) + ", found " + quoted(token));
  }
  return value;
}

double LineReader::read_double(std::string_view what) {
  const std::string_view token = next(what);
  double value = 0;
  switch (parse_double(token, value)) {
    case DoubleParse::kOk:
      break;
    case DoubleParse::kOutOfRange:
      fail(std::string(what) + " " + quoted(token) + " is out of the range of a double");
    case DoubleParse::kInvalid:
      fail("expected a number for " + std::string(what) + ", found " + quoted(token));
  }
  if (!std::isfinite(value)) {
    fail(std::string(what) + " is not finite (" + quoted(token) + "); NaN and infinite coordinates are refused");
  }
  return value;
}

std::uint64_t LineReader::read_count(std::string_view what, std::uint64_t tokens_per_item, std::uint64_t max_count) {
  const std::int64_t count = read_int(std::string(what) + " count");
  if (count < 0) fail("negative " + std::string(what) + " count " + std::to_string(count));
  const auto n = static_cast<std::uint64_t>(count);
  if (n > max_count) {
    fail(std::string(what) + " count " + std::to_string(n) + " exceeds the limit of " + std::to_string(max_count));
  }
  // n items need at least 2 * tokens_per_item * n - 1 bytes.
  const std::uint64_t left = bytes_left();
  if (tokens_per_item > 0 && n > (left + 1) / (2 * tokens_per_item)) {
    fail(std::string(what) + " count " + std::to_string(n) + " needs at least " +
         std::to_string(2 * tokens_per_item * n - 1) + " more bytes but only " + std::to_string(left) +
         " are left in the file");
  }
  return n;
}

void LineReader::skip_line() {
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
  }
}

std::string_view LineReader::rest_of_line() {
  const std::size_t start = pos_;
  token_start_ = pos_;
  token_line_ = line_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  std::size_t end = pos_;
  if (end > start && text_[end - 1] == '\r') --end;
  skip_line();
  return text_.substr(start, end - start);
}

void LineReader::seek(std::size_t offset) {
  offset = std::min(offset, text_.size());
  if (offset > pos_) {
    line_ += static_cast<std::uint64_t>(std::count(text_.begin() + static_cast<std::ptrdiff_t>(pos_),
                                                   text_.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
    pos_ = offset;
  }
}

void LineReader::fail(const std::string& message) const {
  if (byte_positions_) throw ParseError::at_byte(path_, token_start_, message);
  throw ParseError::at_line(path_, token_line_, message);
}

void LineReader::fail_at_line(std::uint64_t line, const std::string& message) const {
  throw ParseError::at_line(path_, line, message);
}

void LineReader::fail_at_byte(std::uint64_t offset, const std::string& message) const {
  throw ParseError::at_byte(path_, offset, message);
}

void LineReader::fail_at_offset(std::size_t offset, const std::string& message) const {
  if (byte_positions_) throw ParseError::at_byte(path_, offset, message);
  throw ParseError::at_line(path_, line_of_offset(text_, offset), message);
}

}  // namespace hexproof::io
