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

// "3.8 GB", "640 MB": sizes as people read them.
std::string ReadableBytes(uint64_t bytes);

}  // namespace blobtex
