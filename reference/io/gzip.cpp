#include "reference/io/gzip.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>

#include "reference/mesh/errors.h"

namespace hexproof::io {
namespace {

// zlib counts in uInt; feed it at most this much at a time.
constexpr std::size_t kChunk = std::size_t{1} << 30;

// One z_stream, ended whatever happens: `window_bits` 15 + 16 for gzip, 15 for zlib (RFC 1950).
class Inflater {
 public:
  explicit Inflater(int window_bits) {
    if (inflateInit2(&z_, window_bits) != Z_OK) throw std::bad_alloc();
  }
  ~Inflater() { inflateEnd(&z_); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;
  z_stream* operator->() { return &z_; }
  z_stream* get() { return &z_; }

 private:
  z_stream z_{};
};

class Deflater {
 public:
  explicit Deflater(int window_bits) {
    if (deflateInit2(&z_, Z_DEFAULT_COMPRESSION, Z_DEFLATED, window_bits, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
      throw std::bad_alloc();
    }
  }
  ~Deflater() { deflateEnd(&z_); }
  Deflater(const Deflater&) = delete;
  Deflater& operator=(const Deflater&) = delete;
  z_stream* operator->() { return &z_; }
  z_stream* get() { return &z_; }

 private:
  z_stream z_{};
};

constexpr int kGzipWindow = 15 + 16;
constexpr int kZlibWindow = 15;

std::string zlib_message(const z_stream& z, int code) {
  if (z.msg != nullptr) return z.msg;
  return "zlib error " + std::to_string(code);
}

// Inflates every gzip member of `in`. With `out` null, only counts the bytes; otherwise writes
// exactly `out_size` bytes to out. Returns the decompressed size.
std::uint64_t inflate_members(std::string_view in, const std::string& path, std::uint64_t max_bytes, unsigned char* out,
                              std::uint64_t out_size) {
  std::array<unsigned char, 1 << 16> scratch;
  std::uint64_t total = 0;
  std::size_t pos = 0;  // start of the current member in `in`
  while (true) {
    Inflater z(kGzipWindow);
    std::size_t consumed = 0;  // bytes of this member handed to zlib so far
    int code = Z_OK;
    while (code != Z_STREAM_END) {
      if (z->avail_in == 0) {
        const std::size_t give = std::min(kChunk, in.size() - pos - consumed);
        if (give == 0) {
          throw ParseError::at_byte(path, in.size(), "gzip data is truncated (the stream ends before its trailer)");
        }
        z->next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data() + pos + consumed));
        z->avail_in = static_cast<uInt>(give);
        consumed += give;
      }
      unsigned char* dst = scratch.data();
      std::size_t room = scratch.size();
      if (out != nullptr) {
        dst = out + total;
        room = static_cast<std::size_t>(std::min<std::uint64_t>(out_size - total, kChunk));
        if (room == 0) {  // more data than the counting pass saw: cannot happen, but stay bounded
          dst = scratch.data();
          room = scratch.size();
        }
      }
      z->next_out = dst;
      z->avail_out = static_cast<uInt>(room);
      code = inflate(z.get(), Z_NO_FLUSH);
      const std::size_t produced = room - z->avail_out;
      if (code != Z_OK && code != Z_STREAM_END && code != Z_BUF_ERROR) {
        const std::size_t at = pos + consumed - z->avail_in;
        throw ParseError::at_byte(path, at, "corrupt gzip data: " + zlib_message(*z.get(), code));
      }
      if (out != nullptr && dst == scratch.data() && produced > 0) {
        throw ParseError::at_byte(path, pos + consumed - z->avail_in, "gzip data changed size between passes");
      }
      total += produced;
      if (total > max_bytes) {
        throw ParseError::at_byte(path, pos + consumed - z->avail_in,
                                  "decompressed size exceeds the limit of " + std::to_string(max_bytes) +
                                      " bytes (the larger of 128 MiB and 100 times the file's size, at most 2 GiB: "
                                      "docs/formats.md, Limits); a decompression bomb?");
      }
    }
    pos += consumed - z->avail_in;
    // Another member may follow; anything else after the last member is an error, except
    // zero padding, which some tools append.
    if (pos >= in.size()) break;
    const std::string_view rest = in.substr(pos);
    if (std::all_of(rest.begin(), rest.end(), [](char c) { return c == '\0'; })) break;
    if (!is_gzip(rest)) throw ParseError::at_byte(path, pos, "trailing garbage after the gzip data");
  }
  return total;
}

}  // namespace

bool is_gzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

std::string gunzip(std::string_view compressed, const std::string& path, std::uint64_t max_bytes) {
  const std::uint64_t size = inflate_members(compressed, path, max_bytes, nullptr, 0);
  if (size > std::numeric_limits<std::size_t>::max() / 2) {
    throw ParseError::in_file(path, "decompressed data too large for this machine");
  }
  std::string out(static_cast<std::size_t>(size), '\0');
  if (size > 0) {
    inflate_members(compressed, path, max_bytes, reinterpret_cast<unsigned char*>(out.data()), size);
  }
  return out;
}

bool zlib_inflate_to(std::string_view compressed, std::uint64_t size,
                     const std::function<void(std::string_view)>& sink) {
  Inflater z(kZlibWindow);
  std::array<unsigned char, 1 << 16> buffer;
  std::size_t in_pos = 0;
  std::uint64_t out_pos = 0;
  while (true) {
    if (z->avail_in == 0 && in_pos < compressed.size()) {
      const std::size_t give = std::min(kChunk, compressed.size() - in_pos);
      z->next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data() + in_pos));
      z->avail_in = static_cast<uInt>(give);
      in_pos += give;
    }
    z->next_out = buffer.data();
    z->avail_out = static_cast<uInt>(buffer.size());
    const int code = inflate(z.get(), Z_NO_FLUSH);
    const std::size_t produced = buffer.size() - z->avail_out;
    if (produced > size - out_pos) return false;  // more than the block claims
    if (produced > 0) sink(std::string_view(reinterpret_cast<const char*>(buffer.data()), produced));
    out_pos += produced;
    if (code == Z_STREAM_END) return out_pos == size;
    if (code != Z_OK && code != Z_BUF_ERROR) return false;
    if (produced == 0 && z->avail_in == 0 && in_pos == compressed.size()) return false;  // truncated
  }
}

bool zlib_inflate_exact(std::string_view compressed, unsigned char* out, std::size_t size) {
  std::size_t written = 0;
  return zlib_inflate_to(compressed, size, [&](std::string_view piece) {
    std::memcpy(out + written, piece.data(), piece.size());
    written += piece.size();
  });
}

std::string gunzip_head(std::string_view compressed, const std::string& path, std::size_t n) {
  Inflater z(kGzipWindow);
  std::string head(n, '\0');
  z->next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  z->avail_in = static_cast<uInt>(std::min(kChunk, compressed.size()));
  z->next_out = reinterpret_cast<Bytef*>(head.data());
  z->avail_out = static_cast<uInt>(n);
  while (z->avail_out > 0) {
    const uInt before_in = z->avail_in, before_out = z->avail_out;
    const int code = inflate(z.get(), Z_NO_FLUSH);
    if (code == Z_STREAM_END) {
      // The next member, if one follows, goes on filling the head.
      const std::string_view rest(reinterpret_cast<const char*>(z->next_in), z->avail_in);
      if (!is_gzip(rest) || inflateReset(z.get()) != Z_OK) break;
      continue;
    }
    if (code != Z_OK && code != Z_BUF_ERROR) {
      throw ParseError::at_byte(path, compressed.size() - z->avail_in,
                                "corrupt gzip data: " + zlib_message(*z.get(), code));
    }
    if (z->avail_in == before_in && z->avail_out == before_out) break;  // wants more input than there is
  }
  head.resize(n - z->avail_out);
  return head;
}

namespace {
std::string deflate_all(std::string_view data, int window_bits) {
  Deflater z(window_bits);
  std::string out;
  std::array<unsigned char, 1 << 16> buffer;
  std::size_t in_pos = 0;
  int code = Z_OK;
  while (code != Z_STREAM_END) {
    if (z->avail_in == 0 && in_pos < data.size()) {
      const std::size_t give = std::min(kChunk, data.size() - in_pos);
      z->next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data() + in_pos));
      z->avail_in = static_cast<uInt>(give);
      in_pos += give;
    }
    z->next_out = buffer.data();
    z->avail_out = static_cast<uInt>(buffer.size());
    code = deflate(z.get(), in_pos == data.size() && z->avail_in == 0 ? Z_FINISH : Z_NO_FLUSH);
    if (code == Z_STREAM_ERROR) throw std::runtime_error("gzip compression failed");
    out.append(reinterpret_cast<const char*>(buffer.data()), buffer.size() - z->avail_out);
  }
  return out;
}
}  // namespace

std::string gzip(std::string_view data) { return deflate_all(data, kGzipWindow); }

std::string zlib_compress(std::string_view data) { return deflate_all(data, kZlibWindow); }

}  // namespace hexproof::io
