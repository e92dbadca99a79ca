// `blobtex plot SCENE --plane z=0 [--primitive NAME] -o fig6.svg`: Figure 6 as SVG.
#include <cstdio>

#include "blobtex/io/atomic_file.h"
#include "blobtex/io/examples.h"
#include "blobtex/plot/slice_plot.h"
#include "cli_errors.h"
#include "commands.h"

namespace blobtex::cli {

namespace {

struct PlotOptions {
    std::string scene, plane = "z=0", output = "plot.svg";
    PlotSettings settings;
};

void Run(PlotOptions opt) {
    const std::string& plane = opt.plane;
    if (plane.size() < 3 || plane[1] != '=' ||
        (plane[0] != 'x' && plane[0] != 'y' && plane[0] != 'z'))
        throw Error("--plane: expected x=C, y=C or z=C, got '" + plane + "'");
    opt.settings.axis = plane[0] - 'x';
    try {
        size_t used = 0;
        opt.settings.offset = std::stod(plane.substr(2), &used);
        if (used != plane.size() - 2) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
        throw Error("--plane: expected a number after '=', got '" + plane.substr(2) + "'");
    }
    CheckOutputs({{"-o", opt.output}});
    const Scene scene = LoadSceneArgument(opt.scene);
    PlotStats stats;
    WriteFileAtomically(opt.output, PlotSlice(scene, opt.settings, &stats));
    std::fprintf(stderr, "blobtex: wrote %s: %d trajectories (%d straight, %d fallbacks)\n",
                 opt.output.c_str(), stats.trajectories, stats.straight, stats.fallbacks);
}

}  // namespace

void RegisterPlot(CLI::App& app) {
    auto* cmd =
        app.add_subcommand("plot",
                           "A plane slice as SVG: iso contour, skeletons, L = 0 boundary and "
                           "eq.-7 trajectories (Figure 6)");
    auto opt = std::make_shared<PlotOptions>();
    cmd->add_option("scene", opt->scene, "Scene file or built-in example")
        ->required()
        ->check(NonEmpty("a scene file or example name"));
    cmd->add_option("--plane", opt->plane, "The slice: x=C, y=C or z=C")->capture_default_str();
    cmd->add_option("--primitive", opt->settings.primitive,
                    "The primitive C whose trajectories are drawn");
    cmd->add_option("--trajectories", opt->settings.trajectories, "Evenly spaced surface points")
        ->check(CLI::Range(0, 10000));
    cmd->add_option("--resolution", opt->settings.resolution, "Grid cells for the contours")
        ->check(CLI::Range(16, 4000));
    cmd->add_option("-o,--output", opt->output, "Output SVG")->capture_default_str();
    cmd->callback([opt] { Run(*opt); });
}

}  // namespace blobtex::cli
