// `blobtex bench table1`: the paper's Table 1, measured. Figure 7's model is rendered untextured
// (none) and with direct, field, zonenschein-per-primitive and zonenschein-global mapping in one
// process, at the same settings, on one thread by default, so that the time in mappings
// (t_texturing, a monotonic clock around every textured point's mappings and look-ups) and the
// render's time (t_rendering) are on one clock; with more threads both are summed thread-times.
// Each method is rendered twice a round: without the texturing clock for t_textures/t_notextures
// (the clock's reads are a few per cent of a textured render, which a user's render does not
// pay) and with it for t_texturing and t_texturing/t_rendering. t_textures/t_notextures compares
// the renders' CPU time in their tiles (core/thread_clock.h), which other processes on a shared
// machine inflate far less than wall time. The methods are interleaved over --rounds rounds and
// each keeps its fastest render of each kind (by that CPU time): the least disturbed, and
// interleaving spreads a slow spell over all methods.
#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "blobtex/bench/mapping_accuracy.h"
#include "blobtex/io/atomic_file.h"
#include "blobtex/io/examples.h"
#include "blobtex/render/renderer.h"
#include "cli_errors.h"
#include "commands.h"
#include "mapping_options.h"

namespace blobtex::cli {

namespace {

struct Table1Options {
    std::string json;
    int width = 0, height = 0, spp = 0, threads = 1, rounds = 3;
    MappingFlags mapping;
};

struct Method {
    MappingMode mode;
    const char* paperFigure;               // nullptr: not in the paper's table
    double paperTexturing, paperTextures;  // the paper's two ratios
};

constexpr Method Methods[] = {
    {MappingMode::None, nullptr, 0, 0},
    {MappingMode::Direct, nullptr, 0, 0},
    {MappingMode::Field, "7(c)", 0.27, 1.52},
    {MappingMode::ZonenscheinPerPrimitive, "7(b)", 0.82, 6.21},
    {MappingMode::ZonenscheinGlobal, "7(a)", 0.95, 25.78},
};

const char* MetOrMissed(bool met) { return met ? "met" : "missed"; }

constexpr size_t MethodCount = std::size(Methods);

// One row per method with the paper's figures beside it, in the table and the JSON: `best` the
// untimed renders, `timed` those with the texturing clock.
void PrintMethods(const RenderStats (&best)[MethodCount], const RenderStats (&timed)[MethodCount],
                  nlohmann::ordered_json& json) {
    std::printf(
        "| method | seconds | t_texturing | t_texturing/t_rendering | t_textures/t_notextures | "
        "trajectories | mean steps | direction evaluations per trajectory | look-ups by path "
        "(interpolated) | direction evaluations per look-up by path | paper (figure: "
        "t_tex/t_rend, t_tex/t_notex) |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n");
    const double none = best[0].secondsThreadsCpu;
    json["methods"] = nlohmann::ordered_json::array();
    for (size_t i = 0; i < MethodCount; ++i) {
        const RenderStats& st = best[i];
        const MappingCounters& m = st.mapping;
        const Method& method = Methods[i];
        char paper[96] = "";
        if (method.paperFigure)
            std::snprintf(paper, sizeof paper, "%s: %.2f, %.2f", method.paperFigure,
                          method.paperTexturing, method.paperTextures);
        const auto perTrajectory = [&](uint64_t n) {
            return m.trajectories ? static_cast<double>(n) / static_cast<double>(m.trajectories)
                                  : 0.0;
        };
        char evaluations[32] = "", perLookUp[32] = "";  // none for the untextured and direct rows
        if (m.trajectoryEvaluations) {
            std::snprintf(evaluations, sizeof evaluations, "%.2f",
                          perTrajectory(m.trajectoryEvaluations));
            std::snprintf(perLookUp, sizeof perLookUp, "%.2f",
                          static_cast<double>(m.trajectoryEvaluations) /
                              static_cast<double>(std::max<uint64_t>(m.pathMappings, 1)));
        }
        const RenderStats& t = timed[i];
        std::printf(
            "| %s | %.3f | %.3f | %.2f | %.2f | %llu | %.2f | %s | %llu (%llu) | %s | %s |\n",
            MappingModeName(method.mode), st.secondsTotal, t.secondsTexturing,
            t.secondsThreads > 0 ? t.secondsTexturing / t.secondsThreads : 0.0,
            st.secondsThreadsCpu / none, static_cast<unsigned long long>(m.trajectories),
            perTrajectory(m.trajectorySteps), evaluations,
            static_cast<unsigned long long>(m.pathMappings),
            static_cast<unsigned long long>(m.interpolated), perLookUp, paper);
        json["methods"].push_back({{"name", MappingModeName(method.mode)},
                                   {"seconds_total", st.secondsTotal},
                                   {"seconds_threads", st.secondsThreads},
                                   {"seconds_threads_cpu", st.secondsThreadsCpu},
                                   {"seconds_texturing", t.secondsTexturing},
                                   {"seconds_threads_timed", t.secondsThreads},
                                   {"trajectories", m.trajectories},
                                   {"trajectory_steps", m.trajectorySteps},
                                   {"trajectory_evaluations", m.trajectoryEvaluations},
                                   {"path_mappings", m.pathMappings},
                                   {"interpolated", m.interpolated},
                                   {"closed_form", m.closedForm},
                                   {"fallbacks", m.fallbacks}});
    }
}

// The paper's claims as targets, measured in this run.
void PrintTargets(const RenderStats (&best)[MethodCount], const RenderStats (&timed)[MethodCount],
                  bool euler) {
    const double none = best[0].secondsThreadsCpu;
    const double field = timed[2].secondsTexturing, perPrimitive = timed[3].secondsTexturing,
                 global = timed[4].secondsTexturing;
    const bool ordered = global > perPrimitive && perPrimitive > field;
    const double fieldRatio = best[2].secondsThreadsCpu / none;
    std::printf(
        "\n- ordering of t_texturing, global > per-primitive > field: %.3f, %.3f, %.3f s: %s\n",
        global, perPrimitive, field, MetOrMissed(ordered));
    std::printf("- zonenschein-global / field texturing time: %.1fx (target >= 5): %s\n",
                global / field, MetOrMissed(global >= 5 * field));
    std::printf("- field t_textures/t_notextures: %.2f (target <= 1.15%s; direct: %.2f): %s\n",
                fieldRatio, euler ? ", set for the default integrator" : "",
                best[1].secondsThreadsCpu / none, MetOrMissed(fieldRatio <= 1.15));
    std::printf(
        "- t_rendering is the render's time in its tiles (summed over threads), t_texturing the "
        "part of it in mappings and look-ups (from renders with the texturing clock); "
        "t_textures/t_notextures compares the CPU time in the tiles of renders without it. "
        "seconds: the whole render's wall time, set-up included\n");
}

void Run(const Table1Options& opt) {
    CheckOutputs({{"--json", opt.json}});
    // fig7a carries the model, the texture and the global cylinder; the mapping is set per row.
    const Scene scene = LoadExample("fig7a");
    RenderSettings base;
    base.width = opt.width > 0 ? opt.width : scene.image.width;
    base.height = opt.height > 0 ? opt.height : scene.image.height;
    base.spp = opt.spp > 0 ? opt.spp : scene.image.spp;
    base.threads = opt.threads;
    base.trajectory = opt.mapping.trajectory;
    base.auxiliaryWeight = opt.mapping.auxiliaryWeight;
    RenderStats best[MethodCount], timed[MethodCount];
    for (int round = 0; round < opt.rounds; ++round) {
        for (size_t i = 0; i < MethodCount; ++i) {
            RenderSettings s = base;
            s.mapping = Methods[i].mode;
            for (bool clock : {false, true}) {
                s.timeTexturing = clock;
                const RenderResult r = Render(scene, s);
                RenderStats& keep = clock ? timed[i] : best[i];
                if (round == 0 || r.stats.secondsThreadsCpu < keep.secondsThreadsCpu)
                    keep = r.stats;
            }
        }
    }
    const bool euler = base.trajectory.integrator == TrajectoryIntegrator::Euler;
    char integrator[96];
    if (euler)
        std::snprintf(integrator, sizeof integrator, "Euler, δ = %g", base.trajectory.eulerStep);
    else if (base.trajectory.integrator)
        std::snprintf(integrator, sizeof integrator, "%s",
                      *base.trajectory.integrator == TrajectoryIntegrator::DormandPrince
                          ? "Dormand-Prince 5(4)"
                          : "Bogacki-Shampine 3(2)");
    else
        std::snprintf(
            integrator, sizeof integrator,
            "Bogacki-Shampine 3(2) for eq. 7, Dormand-Prince 5(4) for Zonenschein's flows");
    std::printf("Table 1, Figure 7's model: %dx%d, %d spp, %d thread(s), %s, fastest of %d\n\n",
                base.width, base.height, base.spp, base.threads, integrator, opt.rounds);
    nlohmann::ordered_json json;
    json["scene"] = "fig7a (mapping per method)";
    json["width"] = base.width;
    json["height"] = base.height;
    json["spp"] = base.spp;
    json["threads"] = base.threads;
    json["integrator"] = euler                         ? "euler"
                         : !base.trajectory.integrator ? "default"
                         : *base.trajectory.integrator == TrajectoryIntegrator::DormandPrince
                             ? "rk45"
                             : "rk23";
    if (base.trajectory.toleranceScale) json["tolerance"] = *base.trajectory.toleranceScale;
    if (euler) json["euler_step"] = base.trajectory.eulerStep;
    json["rounds"] = opt.rounds;
    PrintMethods(best, timed, json);
    PrintTargets(best, timed, euler);
    // The field row's accuracy, across the blend of the default scene (Figure 7(c)'s).
    const MappingAccuracy a = MeasureMappingAccuracy(LoadExample("fig7c"), base.trajectory);
    std::printf(
        "- field mapping against a 1e-9 R reference integration, %d textured look-ups across the "
        "default scene's blend (%d of them interpolated by the end-point cache, worst %.2e "
        "R): end point worst %.2e R, mean %.2e R (target worst <= 1e-4 R): %s; uv worst %.2e, "
        "mean %.2e (target mean <= 1e-4): %s\n",
        a.samples, a.interpolated, a.worstInterpolatedEndError, a.worstEndError, a.meanEndError,
        MetOrMissed(a.worstEndError <= 1e-4), a.worstUvError, a.meanUvError,
        MetOrMissed(a.meanUvError <= 1e-4));
    json["field_accuracy"] = {{"samples", a.samples},
                              {"interpolated", a.interpolated},
                              {"worst_interpolated_end_error_r", a.worstInterpolatedEndError},
                              {"worst_end_error_r", a.worstEndError},
                              {"mean_end_error_r", a.meanEndError},
                              {"worst_uv_error", a.worstUvError},
                              {"mean_uv_error", a.meanUvError}};
    if (!opt.json.empty()) WriteFileAtomically(opt.json, json.dump(2) + "\n");
}

}  // namespace

void RegisterTable1(CLI::App& bench) {
    auto* cmd = bench.add_subcommand(
        "table1",
        "The paper's Table 1 on Figure 7's model: none, direct, field, zonenschein-per-primitive "
        "and zonenschein-global in one run, beside the paper's numbers");
    auto opt = std::make_shared<Table1Options>();
    cmd->add_option("--json", opt->json, "Also write the results as JSON to FILE");
    cmd->add_option("--width", opt->width, "Image width (default: the scene's, 480)")
        ->check(CLI::Range(8, 4096));
    cmd->add_option("--height", opt->height, "Image height (default: the scene's, 640)")
        ->check(CLI::Range(8, 4096));
    cmd->add_option("--spp", opt->spp, "Samples per pixel (default: the scene's, 4)")
        ->check(CLI::Range(1, 256));
    cmd->add_option("--threads", opt->threads, "Worker threads (times are then summed)")
        ->check(CLI::Range(1, 1024))
        ->capture_default_str();
    cmd->add_option("--rounds", opt->rounds, "Rounds; each method keeps its fastest")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    AddMappingOptions(cmd, opt->mapping, /*withMapping=*/false);
    cmd->callback([opt] { Run(*opt); });
}

}  // namespace blobtex::cli
