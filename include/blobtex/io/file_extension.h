// A path's extension as the writers choose a format by it: lower case, with its dot.
#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace blobtex {

inline std::string LowercaseExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

}  // namespace blobtex
