#include "reference/export/explorer_gzip.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <tbb/parallel_for.h>
#include <zlib.h>

namespace hexproof {
namespace {

constexpr std::size_t kBlock = std::size_t{1} << 20;  // 1 MB: a few blocks per thread on large pages
constexpr std::size_t kWindow = 32768;                // deflate's window: the dictionary of a block

struct Deflated {
  std::string bytes;
  uLong crc = 0;
};

// Raw deflate of data[begin, end), primed with the window before it; every block but the last
// ends on a byte boundary (a sync flush) so the blocks concatenate into one deflate stream.
Deflated deflate_block(std::string_view data, std::size_t begin, std::size_t end) {
  z_stream z{};
  if (deflateInit2(&z, Z_BEST_SPEED, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("explorer payload: deflateInit2 failed");
  const auto* in = reinterpret_cast<const Bytef*>(data.data());
  if (begin > 0) {
    const std::size_t from = begin - std::min(begin, kWindow);
    deflateSetDictionary(&z, in + from, static_cast<uInt>(begin - from));
  }
  Deflated out;
  out.bytes.resize(deflateBound(&z, static_cast<uLong>(end - begin)) + 16);
  z.next_in = const_cast<Bytef*>(in + begin);
  z.avail_in = static_cast<uInt>(end - begin);
  z.next_out = reinterpret_cast<Bytef*>(out.bytes.data());
  z.avail_out = static_cast<uInt>(out.bytes.size());
  const bool last = end == data.size();
  const int rc = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
  const bool done = last ? rc == Z_STREAM_END : rc == Z_OK && z.avail_in == 0 && z.avail_out > 0;
  out.bytes.resize(z.total_out);
  deflateEnd(&z);
  if (!done) throw std::runtime_error("explorer payload: deflate failed");
  out.crc = crc32(0L, in + begin, static_cast<uInt>(end - begin));
  return out;
}

void put_le32(std::string& out, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) out += static_cast<char>((v >> (8 * b)) & 0xFFu);
}

}  // namespace

std::string gzip_blocks(std::string_view data) {
  if (data.size() > 0xFFFFFFF0u) throw std::length_error("explorer payload over 4 GB");
  const std::size_t blocks = std::max<std::size_t>(1, (data.size() + kBlock - 1) / kBlock);
  std::vector<Deflated> parts(blocks);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    parts[b] = deflate_block(data, b * kBlock, std::min(data.size(), (b + 1) * kBlock));
  });
  // gzip header: magic, deflate, no flags, mtime 0, no extra flags, OS unknown (255).
  std::string out("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\xff", 10);
  std::size_t size = out.size() + 8;
  for (const Deflated& p : parts) size += p.bytes.size();
  out.reserve(size);
  uLong crc = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    out += parts[b].bytes;
    const std::size_t length = std::min(data.size(), (b + 1) * kBlock) - std::min(data.size(), b * kBlock);
    crc = b == 0 ? parts[b].crc : crc32_combine(crc, parts[b].crc, static_cast<z_off_t>(length));
  }
  put_le32(out, static_cast<std::uint32_t>(crc));
  put_le32(out, static_cast<std::uint32_t>(data.size()));
  return out;
}

}  // namespace hexproof
