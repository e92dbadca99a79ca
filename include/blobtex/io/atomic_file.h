// Writing a text file so that it appears whole or not at all (temporary name, then rename).
#pragma once

#include <string>

namespace blobtex {

// Throws std::runtime_error when the file cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace blobtex
