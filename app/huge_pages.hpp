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

}  // namespace sharplines::app
