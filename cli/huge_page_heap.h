// glibc's own huge pages for the heap (the tunable glibc.malloc.hugetlb=1): the analysis makes
// millions of small blocks (dual surfaces, chord lists, JSON chunks) that the operator new of
// cli/huge_page_new.cpp does not see as large, and each fresh 4 KiB page of the heap they land
// on is a page fault. genus3.vtk (45k hexes) on the 2-core VM: 31k page faults -> 7.4k, the
// whole analyze 0.83 -> 0.61-0.67 s, the same peak. glibc reads its tunables only when a process
// starts, so the binary starts itself again once with the tunable added.
#pragma once

#include <string>

namespace hexproof::cli {

// Re-executes the running binary (/proc/self/exe, the same arguments, descriptors and process
// id) with glibc.malloc.hugetlb=1 (and a top pad, huge_page_tunables) added to GLIBC_TUNABLES, unless GLIBC_TUNABLES already names
// that tunable, HEXPROOF_HEAP_HUGE_PAGES=0 is set, the process runs setuid (glibc then drops
// tunables), was started through the dynamic loader (`ld.so hexproof`), runs under valgrind
// (whose tools would not follow the exec), in a sanitizer build, or not on glibc/Linux. The
// restarted process knows itself by a variable of its own and puts GLIBC_TUNABLES back as it
// was, so the programs it starts get the user's environment. Returns only when it does not restart (also when
// the exec fails: the run goes on as it is). Call first thing in main, before any thread.
void restart_with_huge_page_heap(char** argv);

// The GLIBC_TUNABLES value to restart with, given the current one (null when unset): the current
// pairs, then glibc.malloc.hugetlb=1 and, unless the current value names it, a heap top pad of
// 64 MiB (glibc.malloc.top_pad, see huge_page_heap.cpp). Empty when the current value already
// names glibc.malloc.hugetlb (whatever its setting: the user's choice, or this restart's own).
// Tunables are colon-separated name=value pairs.
// Without `with_top_pad` (the process's memory is capped) only the huge-page tunable is added.
std::string huge_page_tunables(const char* current, bool with_top_pad = true);

}  // namespace hexproof::cli
