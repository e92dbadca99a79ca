// A guard before large buffers: their estimated size is compared with the memory this process
// may still take, so a request the machine cannot hold is refused at once with a message
// instead of ending in std::bad_alloc (or the kernel's out-of-memory killer) minutes later.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace blobtex {

// What this process may still allocate: the least of the machine's available memory
// (MemAvailable) and what is left under its address-space limit (RLIMIT_AS), or nothing
// where neither is known.
std::optional<uint64_t> AvailableMemoryBytes();

// "needs about N MB, more than the M MB available to this process" when `bytes` exceeds
// AvailableMemoryBytes(); nothing when it fits (or nothing is known).
std::optional<std::string> MemoryShortfall(uint64_t bytes);

// Throws Error "WHAT needs about ..." (MemoryShortfall) when `bytes` do not fit.
void CheckMemoryFor(uint64_t bytes, const std::string& what);

// Hands the heap's free pages back to the kernel. glibc's malloc keeps what a program frees
// for its next allocations; between the phases of a large job (a mesh of 50 million
// triangles: its lattice, then its arrays, then its file) that kept memory adds up to the
// peak (measured: 1.3 GB of 4.1 GB). Does nothing where the C library has no such call.
void ReleaseFreedMemory();

// "3.8 GB", "640 MB": sizes as people read them.
std::string ReadableBytes(uint64_t bytes);

}  // namespace blobtex
