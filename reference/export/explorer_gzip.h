// The explorer payload's compression: gzip made of fixed-size blocks deflated side by side (each
// block primed with the 32 KB before it, as pigz does), so writing a page uses every thread
// while the bytes stay the same whatever the thread count. Base64 is left to io::base64_encode.
#pragma once

#include <string>
#include <string_view>

namespace hexproof {

// One gzip member (no name, mtime 0) at zlib's fastest level that any inflater reads back to
// `data`. Deterministic: the block size is fixed, so the output does not depend on threads.
std::string gzip_blocks(std::string_view data);

}  // namespace hexproof
