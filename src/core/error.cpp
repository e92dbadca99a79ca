#include "blobtex/core/error.h"

#include <sstream>

namespace blobtex {

std::string FileLoc::ToString() const {
    std::ostringstream s;
    s << (file.empty() ? "<input>" : file);
    if (line > 0) s << ':' << line << ':' << (column > 0 ? column : 1);
    return s.str();
}

Error::Error(const FileLoc& loc, const std::string& what)
    : std::runtime_error(loc.ToString() + ": " + what) {}

namespace detail {
void CheckFailed(const char* file, int line, const char* expr, const std::string& values) {
    std::fprintf(stderr, "blobtex: internal check failed at %s:%d: %s %s\n", file, line, expr,
                 values.c_str());
    std::abort();
}
}  // namespace detail

}  // namespace blobtex
