// HEXPROOF_SANITIZED_BUILD: defined in an AddressSanitizer, ThreadSanitizer, MemorySanitizer or
// HWASan build, where the sanitizer's own allocator must stay in charge (its new/delete pairing
// checks, its shadow memory) and the binary's allocation tuning is left out.
#pragma once

// GCC names its sanitizers with macros; clang (before 22) only through __has_feature.
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer) || \
    __has_feature(hwaddress_sanitizer)
#define HEXPROOF_SANITIZED_BUILD 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || defined(__SANITIZE_HWADDRESS__)
#define HEXPROOF_SANITIZED_BUILD 1
#endif
