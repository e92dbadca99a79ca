// Reading POV-Ray 3.7's statistics, shared by the benchmarks that run it beside blobtex.
#pragma once

#include <string>

namespace blobtex::cli {

// POV-Ray's own trace time in seconds from its log ("Trace Time: ... (1.234 seconds)").
// Throws std::runtime_error naming the log when it has none.
double PovrayTraceSeconds(const std::string& logPath);

}  // namespace blobtex::cli
