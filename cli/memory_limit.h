// --max-memory: a hard cap on the memory hexproof may allocate, so a run on an unknown input
// either finishes within it or stops with "out of memory" naming that input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace hexproof::cli {

// The smallest cap accepted: below it the program itself (code, thread stacks) does not fit.
inline constexpr std::uint64_t kMinMemoryLimit = std::uint64_t{64} << 20;

// "1500000", "512K", "300M", "2G", "1.5G" (K, M, G, T are powers of 1024; an optional trailing
// "B" or "iB" is accepted) as bytes; nullopt for anything else.
std::optional<std::uint64_t> parse_byte_size(std::string_view text);

// Caps the process's data segment and private writable mappings (RLIMIT_DATA) at `bytes`: an
// allocation past it fails with std::bad_alloc, which main reports. Returns false, with errno
// set, when the system refuses. The heap's growth step goes back to glibc's default (128 KiB).
bool limit_memory(std::uint64_t bytes);

// Makes every allocation of at least 1 MiB its own mapping, returned to the system when freed.
// glibc otherwise raises that threshold each time such a block is freed, so a stage's freed
// per-element arrays stay in the heap (and, with worker threads, in their arenas), where the
// next stage's arrays cannot always reuse them: the peak RSS of a 1M-hex grid was 438 B/hex with
// one thread and 486 with two, against 418 with this. A no-op on other C libraries.
void return_large_blocks_when_freed();

// For a command whose last step allocates much after the analysis freed much (the explorer
// page): freed memory stays with the process (trim threshold 1 GiB) and blocks up to 32 MiB come
// from the heap, so the last step reuses the analysis's pages instead of faulting in fresh ones
// (genus3.vtk on one core: a quarter of the page's writing time was page faults). Raises the
// peak a little (193 -> 199 MB on genus3.vtk). A no-op on other C libraries.
void keep_freed_memory();

// Whether an analysis of `hexes` hexes keeps freed memory (keep_freed_memory): below 250,000
// hexes it does, since there page faults cost more than the few megabytes it adds to the peak
// (genus3.vtk, 45k hexes: 1.56 -> 1.25 s, 167 -> 177 MB); from there up the 300 bytes per hex
// budget comes first (a 1M-hex grid would peak at 324 instead of 291 B/hex). `explore` keeps
// freed memory at every size: writing its page reuses the analysis's memory, and it has no
// memory budget of its own.
bool keeps_freed_memory(std::size_t hexes);

}  // namespace hexproof::cli
