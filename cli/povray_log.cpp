#include "povray_log.h"

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace blobtex::cli {

double PovrayTraceSeconds(const std::string& logPath) {
    std::ifstream in(logPath);
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    std::smatch m;
    if (!std::regex_search(s, m, std::regex(R"(Trace Time:[^(]*\(([0-9.]+) seconds\))")))
        throw std::runtime_error("no trace time in " + logPath);
    return std::stod(m[1]);
}

}  // namespace blobtex::cli
