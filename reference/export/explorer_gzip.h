// The explorer payload's compression: the payload cut into pieces at given offsets, each piece
// its own gzip member (libdeflate), deflated side by side on every thread. The pieces depend
// only on the data and the cuts, so the bytes are the same whatever the thread count. Base64 is
// left to io::base64_encode.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace hexproof {

// One gzip member (no name, mtime 0) per piece data[cuts[k - 1], cuts[k]) (cuts increasing,
// inside the data; a last piece runs to the end), at libdeflate's fastest level: twice as fast
// as zlib's and 6% smaller on the explorer's payloads. Each inflates back on its own.
std::vector<std::string> gzip_pieces(std::string_view data, const std::vector<std::size_t>& cuts);
// The same for pieces given one by one (each a gzip member of its own).
std::vector<std::string> gzip_each(const std::vector<std::string_view>& pieces);

// The cuts of an explorer payload: one piece when it is at most `block` bytes long; otherwise a
// first piece [0, first) (what the page's first frame needs; empty `first` = none) and blocks of
// `block` bytes after it.
std::vector<std::size_t> payload_cuts(std::size_t size, std::size_t first, std::size_t block);

}  // namespace hexproof
