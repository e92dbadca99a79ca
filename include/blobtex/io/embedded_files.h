// Files built into the binary (examples/textures/*.png, embedded by cmake/EmbedFiles.cmake):
// scene files name them as `file: builtin:NAME`, so built-in scenes need no data directory.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace blobtex {

// The bytes of the embedded file NAME (e.g. "fig7.png"), or nothing.
std::optional<std::string_view> EmbeddedFile(const std::string& name);
// Their names, comma-separated (for messages).
std::string EmbeddedFileNames();

}  // namespace blobtex
