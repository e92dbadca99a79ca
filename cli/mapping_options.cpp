#include "mapping_options.h"

namespace blobtex::cli {

void AddMappingOptions(CLI::App* cmd, MappingOptions& options, bool withMapping) {
    if (withMapping) {
        std::map<std::string, MappingMode> modes;
        for (MappingMode m : {MappingMode::None, MappingMode::Direct, MappingMode::Field,
                              MappingMode::ZonenscheinGlobal, MappingMode::ZonenscheinPerPrimitive})
            modes[MappingModeName(m)] = m;
        cmd->add_option("--mapping", options.mapping,
                        "Texture mapping: field (the paper's, eq. 7), direct (closed form per "
                        "primitive), none, zonenschein-global or zonenschein-per-primitive "
                        "(Zonenschein et al.'s auxiliary surfaces); default: the scene's "
                        "`mapping`, else field")
            ->transform(CLI::CheckedTransformer(modes));
    }
    cmd->add_option("--integrator", options.trajectory.integrator,
                    "Trajectory integrator: rk45 (Dormand-Prince 5(4), default) or euler")
        ->transform(CLI::CheckedTransformer(std::map<std::string, TrajectoryIntegrator>{
            {"rk45", TrajectoryIntegrator::DormandPrince},
            {"euler", TrajectoryIntegrator::Euler}}));
    cmd->add_option("--step", options.trajectory.eulerStep,
                    "Euler's fixed arc-length step δ (scene units)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_flag("--ignore-hidden-partners", options.trajectory.ignoreHiddenPartners,
                  "Beyond the paper: blobs that never reach the surface do not bend trajectories");
    cmd->add_option("--aux-weight", options.auxiliaryWeight,
                    "Zonenschein modes: the weight of the auxiliary surface's normal, linear "
                    "(w = 1 - F/T, default) or smooth (its smoothstep)")
        ->transform(CLI::CheckedTransformer(std::map<std::string, AuxiliaryWeight>{
            {"linear", AuxiliaryWeight::Linear}, {"smooth", AuxiliaryWeight::Smooth}}));
}

}  // namespace blobtex::cli
