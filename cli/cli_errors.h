// The command line's share of the error contract: every usage error is one line on stderr,
// `blobtex: ` first, naming the option, with exit code 2; and the paths a command is given are
// checked before any work starts.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

namespace blobtex::cli {

// Prints e as the contract wants it (help and version requests as CLI11 prints them) and
// returns the exit code: 0 for those, 2 for errors.
int ReportParseError(const CLI::App& app, const CLI::ParseError& e);

// A finite number > 0 (NaN and infinities are not numbers here), reported readably.
CLI::Validator FinitePositive();
// Not the empty string (an empty scene argument is a mistake, not a request for the default).
CLI::Validator NonEmpty(const std::string& what);

// Throws blobtex::Error naming the option unless `path` is a readable regular file (not a
// directory, a device or a pipe that never ends).
void CheckInputFile(const std::string& option, const std::string& path);
// Throws unless each output's folder exists and no two outputs (option, path) name the same
// file; empty paths are skipped.
void CheckOutputs(const std::vector<std::pair<std::string, std::string>>& outputs);

}  // namespace blobtex::cli
