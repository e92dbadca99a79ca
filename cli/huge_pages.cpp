// Transparent huge pages for the heap. A scene of a million blobs touches a gigabyte of fresh
// memory; on the virtual machines we measure on, its 4 KiB page faults were 40% of set-up.
// glibc's malloc asks the kernel for huge pages (madvise) only when told so at start-up, by
// the tunable glibc.malloc.hugetlb=1, so the process re-executes itself once with it set.
// Measured: 10^6 points from a bulk file, whole process 4.5 s -> 2.4 s, the same peak memory.
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "commands.h"

namespace blobtex::cli {

void ReexecWithHugePages(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
    // Under Valgrind, /proc/self/exe is Valgrind's tool, which refuses to be run directly.
    const char* preload = std::getenv("LD_PRELOAD");
    if (preload && std::string(preload).find("vgpreload") != std::string::npos) return;
    const char* current = std::getenv("GLIBC_TUNABLES");
    std::string tunables = current ? current : "";
    if (tunables.find("glibc.malloc.hugetlb") != std::string::npos) return;  // set, or re-run
    tunables += (tunables.empty() ? "" : ":") + std::string("glibc.malloc.hugetlb=1");
    if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
    execv("/proc/self/exe", argv);  // returns only on failure: carry on without huge pages
#else
    (void)argv;
#endif
}

}  // namespace blobtex::cli
