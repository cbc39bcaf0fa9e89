// The tool's memory on transparent huge pages, where the kernel offers them on request.
#pragma once

namespace sharplines::app {

// Restarts the process once (execv of /proc/self/exe: same pid, arguments, open files)
// with glibc.malloc.hugetlb=1 added to GLIBC_TUNABLES, when the kernel's transparent huge
// pages are in "madvise" mode. Why: the per-point arrays are written once each, page by page;
// a 1M-point detect takes ~50,000 page faults on 4 KiB pages and ~7,000 on 2 MiB ones,
// measured 2.95 s -> 2.70 s (4M: 12.2 s -> 10.9 s) at the same peak memory. glibc reads the
// tunable only at start, hence the restart. Does nothing (and returns) when
// SHARPLINES_HUGE_PAGES=0, when GLIBC_TUNABLES already names malloc.hugetlb, when LD_PRELOAD
// is set (valgrind, heaptrack and other interposers would lose the process), or when the
// restart fails.
void restart_with_huge_pages(char** argv);

// Fixes glibc's mmap threshold at 1 MiB, unless GLIBC_TUNABLES sets it: every array of a
// MiB or more is then mapped on its own and given back when freed. Why: glibc raises the
// threshold to the largest mapped block freed so far (up to 32 MiB), so after the cloud's 24
// MB are freed the later arrays of a 1M-point run went to the heap, where their freed pages
// stayed resident as other arrays were made: peak RSS 118-123 B/pt at a heap peak of 97 MB;
// with the fixed threshold 106 B/pt, same time (1.54-1.76 s either way). At 10M every array
// is above 32 MiB already.
void give_large_blocks_back();

}  // namespace sharplines::app
