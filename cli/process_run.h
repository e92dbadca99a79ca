// Running `blobtex` (or a peer) as a child process, as a user would: the benchmarks time the
// whole process and read its peak resident memory.
#pragma once

#include <string>
#include <vector>

namespace blobtex::cli {

struct ProcessRun {
    int exitCode = -1;
    double seconds = 0;
    double peakMb = 0;
};

// Runs argv (stdout and stderr to the file `log`), timing it and reading its peak resident
// memory from wait4.
ProcessRun RunProcess(const std::vector<std::string>& argv, const std::string& log);

// This executable's path, so that a benchmark runs the same build it was started from.
std::string SelfPath();

}  // namespace blobtex::cli
