// A run's statistics as named values, in the order they are reported: what `--stats FILE`
// writes as JSON and the Python module returns as a dict, listed once by each module that
// gathers them (render's RenderStats, mesh's MeshStats).
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace blobtex {

struct StatField {
    std::string name;
    std::variant<uint64_t, int64_t, double, std::string> value;
};

using StatFields = std::vector<StatField>;

}  // namespace blobtex
