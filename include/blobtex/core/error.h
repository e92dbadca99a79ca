// Errors at the boundaries (scene files, command line) and invariant checks.
//
// Bad input throws blobtex::Error carrying a FileLoc; the CLI catches it once and prints
// `blobtex: FILE:LINE:COL: what was expected`, exiting with 2 (README.md). The hot path
// (fields, bounds, roots) never throws.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace blobtex {

// A position in an input file; line and column are 1-based (0 = unknown).
struct FileLoc {
    std::string file;
    int line = 0;
    int column = 0;

    std::string ToString() const;
};

// The text with control characters (newlines, escapes, NUL) written as \xNN: a message that
// echoes the user's input stays one printable line.
std::string EscapeControlCharacters(const std::string& text);

// Bad input: the message is complete, `FILE:LINE:COL: what`, without the "blobtex: " prefix,
// control characters escaped.
class Error : public std::runtime_error {
  public:
    Error(const FileLoc& loc, const std::string& what);
    explicit Error(const std::string& what);
    // Where the bad input is (empty file and zero line when the message names no place).
    const FileLoc& Where() const { return where_; }

  private:
    FileLoc where_;
};

namespace detail {
[[noreturn]] void CheckFailed(const char* file, int line, const char* expr,
                              const std::string& values);
}  // namespace detail

}  // namespace blobtex

// Invariant checks: print the expression (and operands) and abort. Never used for bad input.
#define BLOBTEX_CHECK(x) \
    ((x) ? (void)0 : ::blobtex::detail::CheckFailed(__FILE__, __LINE__, #x, ""))
#define BLOBTEX_CHECK_OP(a, op, b)                                                      \
    (((a)op(b)) ? (void)0                                                               \
                : ::blobtex::detail::CheckFailed(__FILE__, __LINE__, #a " " #op " " #b, \
                                                 std::to_string(a) + " vs " + std::to_string(b)))
#define BLOBTEX_CHECK_LT(a, b) BLOBTEX_CHECK_OP(a, <, b)
#define BLOBTEX_CHECK_LE(a, b) BLOBTEX_CHECK_OP(a, <=, b)
#define BLOBTEX_CHECK_GT(a, b) BLOBTEX_CHECK_OP(a, >, b)
#ifdef NDEBUG
#define BLOBTEX_DCHECK(x) ((void)0)
#else
#define BLOBTEX_DCHECK(x) BLOBTEX_CHECK(x)
#endif
