// Base64 (RFC 4648, standard alphabet) as VTK XML files use it. Writers of .vtu encode the
// header and the data either as one stream or as separately padded pieces; the reader decodes
// concatenated padded pieces as one byte sequence, so both layouts read the same.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace hexproof::io {

std::string base64_encode(std::string_view bytes);

// Decodes a base64 text piece by piece, skipping whitespace. A group ending in '=' padding
// ends a piece; decoding goes on with the next group.
class Base64Reader {
 public:
  explicit Base64Reader(std::string_view text) : text_(text) {}

  // Appends exactly n decoded bytes to out. False when the text ends first or holds a
  // character outside the alphabet; error_offset() then says where in the text.
  bool read(std::size_t n, std::string& out);

  // An upper bound on the bytes still decodable, for checking declared sizes before reading.
  std::size_t max_bytes_left() const { return (pending_size_ - pending_pos_) + (text_.size() - pos_) / 4 * 3; }
  std::size_t error_offset() const { return error_offset_; }
  // Offset in the text of the next character to decode.
  std::size_t position() const { return pos_; }

 private:
  bool decode_group();

  std::string_view text_;
  std::size_t pos_ = 0;
  unsigned char pending_[3] = {0, 0, 0};
  std::size_t pending_size_ = 0, pending_pos_ = 0;
  std::size_t error_offset_ = 0;
};

}  // namespace hexproof::io
