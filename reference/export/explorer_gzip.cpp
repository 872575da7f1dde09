#include "reference/export/explorer_gzip.h"

#include <libdeflate.h>

#include <memory>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "reference/mesh/errors.h"

namespace hexproof {
namespace {

// libdeflate's fastest level. genus3.vtk's 8.6 MB payload in 1 MB pieces on one loaded core:
// level 1 2.31 MB in 0.12 s, level 4 2.22 MB in 0.21 s, level 6 2.17 MB in 0.33 s (zlib's
// level 1, before: 2.45 MB, twice level 1's time). Writing the page is held to a tenth of the
// analysis (#17), and the gzip is the largest part of it.
constexpr int kLevel = 1;

struct CompressorFree {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

std::string gzip_piece(std::string_view piece) {
  const std::unique_ptr<libdeflate_compressor, CompressorFree> z(libdeflate_alloc_compressor(kLevel));
  if (!z) throw std::runtime_error("explorer payload: out of memory for the compressor");
  std::string out(libdeflate_gzip_compress_bound(z.get(), piece.size()), '\0');
  const std::size_t n = libdeflate_gzip_compress(z.get(), piece.data(), piece.size(), out.data(), out.size());
  if (n == 0) throw std::runtime_error("explorer payload: gzip failed");
  out.resize(n);
  return out;
}

}  // namespace

std::vector<std::string> gzip_pieces(std::string_view data, const std::vector<std::size_t>& cuts) {
  if (data.size() > 0xFFFFFFF0u) throw std::length_error("explorer payload over 4 GB");
  std::vector<std::string_view> pieces;
  std::size_t begin = 0;
  for (std::size_t c : cuts) {
    if (c > data.size() || (begin > 0 && c <= begin)) throw UsageError("gzip_pieces: bad cut");
    if (c > 0) pieces.push_back(data.substr(begin, c - begin));
    begin = c;
  }
  if (pieces.empty() || begin < data.size()) pieces.push_back(data.substr(begin));
  return gzip_each(pieces);
}

std::vector<std::string> gzip_each(const std::vector<std::string_view>& pieces) {
  std::vector<std::string> out(pieces.size());
  tbb::parallel_for(std::size_t{0}, pieces.size(), [&](std::size_t k) { out[k] = gzip_piece(pieces[k]); });
  return out;
}

std::vector<std::size_t> payload_cuts(std::size_t size, std::size_t first, std::size_t block) {
  std::vector<std::size_t> cuts;
  if (size <= block || block == 0) return cuts;
  std::size_t at = first > 0 && first < size ? first : 0;
  if (at > 0) cuts.push_back(at);
  for (at += block; at < size; at += block) cuts.push_back(at);
  return cuts;
}

}  // namespace hexproof
