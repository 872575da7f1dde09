#include "reference/io/base64.h"

#include <array>
#include <cstdint>

namespace hexproof::io {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

constexpr std::array<std::int8_t, 256> make_decode_table() {
  std::array<std::int8_t, 256> t{};
  for (auto& v : t) v = -1;
  for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(kAlphabet[i])] = static_cast<std::int8_t>(i);
  return t;
}
constexpr auto kDecode = make_decode_table();

constexpr bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

}  // namespace

std::string base64_encode(std::string_view bytes) {
  // Sized once and written through a pointer: appending a character at a time checked the
  // string's room four times per three bytes (a third of an explorer page's encoding time).
  std::string out((bytes.size() + 2) / 3 * 4, '=');
  char* o = out.data();
  const auto* in = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3, o += 4) {
    const std::uint32_t v = std::uint32_t{in[i]} << 16 | std::uint32_t{in[i + 1]} << 8 | in[i + 2];
    o[0] = kAlphabet[v >> 18 & 63];
    o[1] = kAlphabet[v >> 12 & 63];
    o[2] = kAlphabet[v >> 6 & 63];
    o[3] = kAlphabet[v & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    const std::uint32_t v = std::uint32_t{in[i]} << 16 | (rest == 2 ? std::uint32_t{in[i + 1]} << 8 : 0);
    o[0] = kAlphabet[v >> 18 & 63];
    o[1] = kAlphabet[v >> 12 & 63];
    if (rest == 2) o[2] = kAlphabet[v >> 6 & 63];  // the rest stays '='
  }
  return out;
}

bool Base64Reader::decode_group() {
  int values[4];
  int count = 0, padding = 0;
  while (count < 4) {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
    if (pos_ >= text_.size()) {
      error_offset_ = pos_;
      return false;
    }
    const char c = text_[pos_];
    if (c == '=') {
      // Padding only in the last two places of a group, after at least two characters.
      if (count < 2) {
        error_offset_ = pos_;
        return false;
      }
      ++padding;
      values[count++] = 0;
    } else {
      const int v = kDecode[static_cast<unsigned char>(c)];
      if (v < 0 || padding > 0) {
        error_offset_ = pos_;
        return false;
      }
      values[count++] = v;
    }
    ++pos_;
  }
  const std::uint32_t v = static_cast<std::uint32_t>(values[0]) << 18 | static_cast<std::uint32_t>(values[1]) << 12 |
                          static_cast<std::uint32_t>(values[2]) << 6 | static_cast<std::uint32_t>(values[3]);
  pending_[0] = static_cast<unsigned char>(v >> 16);
  pending_[1] = static_cast<unsigned char>(v >> 8);
  pending_[2] = static_cast<unsigned char>(v);
  pending_size_ = 3 - static_cast<std::size_t>(padding);
  pending_pos_ = 0;
  return true;
}

bool Base64Reader::read(std::size_t n, std::string& out) {
  if (n > max_bytes_left()) {
    error_offset_ = text_.size();
    return false;
  }
  const std::size_t start = out.size();
  std::size_t at = start;
  out.resize(start + n);
  while (n > 0) {
    // Fast path: whole groups of four alphabet characters straight into the output.
    if (pending_pos_ == pending_size_) {
      const auto* text = reinterpret_cast<const unsigned char*>(text_.data());
      while (n >= 3 && pos_ + 4 <= text_.size()) {
        const int a = kDecode[text[pos_]], b = kDecode[text[pos_ + 1]], c = kDecode[text[pos_ + 2]],
                  d = kDecode[text[pos_ + 3]];
        if ((a | b | c | d) < 0) break;
        const std::uint32_t v = static_cast<std::uint32_t>(a) << 18 | static_cast<std::uint32_t>(b) << 12 |
                                static_cast<std::uint32_t>(c) << 6 | static_cast<std::uint32_t>(d);
        out[at++] = static_cast<char>(v >> 16);
        out[at++] = static_cast<char>(v >> 8);
        out[at++] = static_cast<char>(v);
        pos_ += 4;
        n -= 3;
      }
      if (n == 0) break;
    }
    if (pending_pos_ == pending_size_ && !decode_group()) {
      out.resize(start);
      return false;
    }
    while (n > 0 && pending_pos_ < pending_size_) {
      out[at++] = static_cast<char>(pending_[pending_pos_++]);
      --n;
    }
  }
  return true;
}

}  // namespace hexproof::io
