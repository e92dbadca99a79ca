#include "blobtex/core/memory_guard.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

#include "blobtex/core/error.h"

namespace blobtex {

namespace {

// MemAvailable from /proc/meminfo (the kernel's estimate of memory that can be taken without
// swapping), in bytes.
std::optional<uint64_t> MachineAvailable() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    uint64_t kib = 0;
    std::string unit;
    while (in >> key >> kib) {
        std::getline(in, unit);
        if (key == "MemAvailable:") return kib * 1024;
    }
    return std::nullopt;
}

// What is left under RLIMIT_AS: the limit less the address space already mapped.
std::optional<uint64_t> AddressSpaceLeft() {
    rlimit limit{};
    if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return std::nullopt;
    std::ifstream statm("/proc/self/statm");
    uint64_t pages = 0;
    if (!(statm >> pages)) return std::nullopt;
    const uint64_t used = pages * static_cast<uint64_t>(sysconf(_SC_PAGESIZE));
    return limit.rlim_cur > used ? limit.rlim_cur - used : 0;
}

}  // namespace

std::optional<uint64_t> AvailableMemoryBytes() {
    const std::optional<uint64_t> machine = MachineAvailable(), left = AddressSpaceLeft();
    if (machine && left) return std::min(*machine, *left);
    return machine ? machine : left;
}

std::string ReadableBytes(uint64_t bytes) {
    char text[32];
    const double mb = static_cast<double>(bytes) / 1e6;
    if (mb >= 1000)
        std::snprintf(text, sizeof text, "%.1f GB", mb / 1000);
    else
        std::snprintf(text, sizeof text, "%.0f MB", std::max(mb, 1.0));
    return text;
}

std::optional<std::string> MemoryShortfall(uint64_t bytes) {
    const std::optional<uint64_t> available = AvailableMemoryBytes();
    if (!available || bytes <= *available) return std::nullopt;
    return "needs about " + ReadableBytes(bytes) + ", more than the " + ReadableBytes(*available) +
           " available to this process";
}

void CheckMemoryFor(uint64_t bytes, const std::string& what) {
    if (const std::optional<std::string> shortfall = MemoryShortfall(bytes))
        throw Error(what + " " + *shortfall);
}

void ReleaseFreedMemory() {
#if defined(__GLIBC__)
    malloc_trim(0);
#endif
}

}  // namespace blobtex
