#include "mapping_options.h"

#include "choice_option.h"
#include "cli_errors.h"

namespace blobtex::cli {

void AddMappingOptions(CLI::App* cmd, MappingFlags& options, bool withMapping) {
    if (withMapping) {
        AddChoice<MappingMode>(
            cmd, "--mapping", options.mapping, MappingModeNames(),
            "Texture mapping: field (the paper's, eq. 7), direct (closed form per "
            "primitive), none, or Zonenschein et al.'s auxiliary surfaces; default: the "
            "scene's `mapping`, else field");
    }
    AddChoice<TrajectoryIntegrator>(
        cmd, "--integrator", options.trajectory.integrator,
        {{"rk45", TrajectoryIntegrator::DormandPrince},
         {"rk23", TrajectoryIntegrator::BogackiShampine},
         {"euler", TrajectoryIntegrator::Euler}},
        "Trajectory integrator: rk23 (Bogacki-Shampine 3(2)), rk45 (Dormand-Prince 5(4)) or "
        "euler; default: rk23 for eq. 7's paths through plain sums, rk45 elsewhere and for "
        "Zonenschein's flows");
    cmd->add_option("--step", options.trajectory.eulerStep,
                    "Euler's fixed arc-length step δ (scene units)")
        ->check(FinitePositive())
        ->capture_default_str();
    cmd->add_option("--tolerance", options.trajectory.toleranceScale,
                    "rk23's or rk45's local error tolerance per step, in units of the "
                    "primitive's support radius R (default: 1e-3 for rk23, 1e-4 for rk45)")
        ->check(FinitePositive());
    cmd->add_flag("!--no-trajectory-cache", options.trajectory.cache,
                  "Trace every sample's eq.-7 path instead of interpolating end points where a "
                  "lattice block's paths show them smooth (the cache is never used with euler)");
    cmd->add_flag("--ignore-hidden-partners", options.trajectory.ignoreHiddenPartners,
                  "Beyond the paper: blobs that never reach the surface do not bend trajectories");
    AddChoice<AuxiliaryWeight>(
        cmd, "--aux-weight", options.auxiliaryWeight,
        {{"linear", AuxiliaryWeight::Linear}, {"smooth", AuxiliaryWeight::Smooth}},
        "Zonenschein modes: the weight of the auxiliary surface's normal, linear (w = 1 - F/T, "
        "default) or smooth (its smoothstep)");
}

}  // namespace blobtex::cli
