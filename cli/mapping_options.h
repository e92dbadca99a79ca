// The texture-mapping options shared by render, probe and bench: --mapping, --integrator,
// --step, --ignore-hidden-partners and --aux-weight.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>

#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/io/scene.h"

namespace blobtex::cli {

struct MappingFlags {
    std::optional<MappingMode> mapping;  // unset: the scene's `mapping`, else field
    TrajectorySettings trajectory;
    AuxiliaryWeight auxiliaryWeight = AuxiliaryWeight::Linear;

    MappingMode ModeFor(const Scene& scene) const {
        return mapping.value_or(scene.mapping.value_or(MappingMode::Field));
    }
};

// Adds the options to `cmd`; `withMapping` false leaves --mapping out (bench table1 runs all).
void AddMappingOptions(CLI::App* cmd, MappingFlags& options, bool withMapping = true);

}  // namespace blobtex::cli
