// Writing files so that they appear whole or not at all: written under a temporary name beside
// the target (unique per process, keeping the extension for libraries that look at it), then
// renamed; on failure the temporary is removed.
#pragma once

#include <functional>
#include <string>

namespace blobtex {

// Calls write(temporaryPath), then renames the temporary to `path`. Whatever `write` throws
// passes through, with nothing left behind.
void WriteAtomically(const std::string& path,
                     const std::function<void(const std::string& temporaryPath)>& write);

// A text file. Throws std::runtime_error when it cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace blobtex
