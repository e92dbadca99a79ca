#include "blobtex/core/error.h"

#include <cstdio>
#include <sstream>

namespace blobtex {

std::string FileLoc::ToString() const {
    std::ostringstream s;
    s << (file.empty() ? "<input>" : file);
    if (line > 0) s << ':' << line << ':' << (column > 0 ? column : 1);
    return s.str();
}

std::string EscapeControlCharacters(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", u);
            out += hex;
        } else {
            out += c;
        }
    }
    return out;
}

Error::Error(const FileLoc& loc, const std::string& what)
    : std::runtime_error(EscapeControlCharacters(loc.ToString() + ": " + what)), where_(loc) {}

Error::Error(const std::string& what) : std::runtime_error(EscapeControlCharacters(what)) {}

namespace detail {
void CheckFailed(const char* file, int line, const char* expr, const std::string& values) {
    std::fprintf(stderr, "blobtex: internal check failed at %s:%d: %s %s\n", file, line, expr,
                 values.c_str());
    std::abort();
}
}  // namespace detail

}  // namespace blobtex
