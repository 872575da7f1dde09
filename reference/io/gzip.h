// gzip (.gz) and zlib streams through zlib, bounded so that a decompression bomb fails with a
// ParseError instead of exhausting memory.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace hexproof::io {

// The two magic bytes every gzip member starts with.
bool is_gzip(std::string_view bytes);

// Decompresses a gzip file (one or more concatenated members). The data is inflated twice:
// once into a small scratch buffer to learn the size (so nothing large is allocated for a
// bomb), then into an exactly sized string. Throws ParseError naming `path` and the byte offset
// in the compressed data when the data is corrupt or truncated, and when the decompressed size
// exceeds `max_bytes`.
std::string gunzip(std::string_view compressed, const std::string& path, std::uint64_t max_bytes);

// The first `n` decompressed bytes of a gzip file (fewer when it is shorter), inflated without
// looking further: enough to tell a mesh from garbage before the whole file is decompressed.
// Throws ParseError naming `path` when those bytes are corrupt.
std::string gunzip_head(std::string_view compressed, const std::string& path, std::size_t n);

// Inflates one zlib stream (RFC 1950) that must decompress to exactly `size` bytes, handing them
// to `sink` in pieces of at most 64 KiB as they come, so nothing of the size of the output is
// allocated here. Returns false when the stream is corrupt, truncated, or of another size
// (pieces already handed over are then to be discarded).
bool zlib_inflate_to(std::string_view compressed, std::uint64_t size,
                     const std::function<void(std::string_view)>& sink);

// Inflates one zlib stream (RFC 1950, as in VTK's vtkZLibDataCompressor blocks) into
// `out[0, size)`, which must be exactly the decompressed size. Returns false when the stream is
// corrupt or does not decompress to exactly `size` bytes.
bool zlib_inflate_exact(std::string_view compressed, unsigned char* out, std::size_t size);

// Largest output a deflate stream of `compressed_size` bytes can produce (deflate's ratio is at
// most 1032:1), used to refuse absurd declared sizes before allocating.
constexpr std::uint64_t max_inflated_size(std::uint64_t compressed_size) { return compressed_size * 1032 + 1024; }

// One zlib stream (RFC 1950) of `data`, as a vtkZLibDataCompressor block holds.
std::string zlib_compress(std::string_view data);

// gzip-compresses deterministically: no file name, modification time 0, default level.
std::string gzip(std::string_view data);

}  // namespace hexproof::io
