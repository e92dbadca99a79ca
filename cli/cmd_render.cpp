// `blobtex render [SCENE] [-o OUT.png|.exr] ...`: ray-trace a scene to an image.
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <variant>

#include "blobtex/io/atomic_file.h"
#include "blobtex/io/examples.h"
#include "blobtex/io/image_output.h"
#include "blobtex/io/legend.h"
#include "blobtex/render/renderer.h"
#include "choice_option.h"
#include "cli_errors.h"
#include "commands.h"
#include "mapping_options.h"
#include "progress_bar.h"

namespace blobtex::cli {

namespace {

struct RenderOptions {
    std::string scene, output = "blobtex.png", stats;
    int width = 0, height = 0, spp = 0, threads = 0;
    uint64_t seed = 0;
    Intersector intersector = Intersector::Polynomial;
    FieldEvaluator evaluator = FieldEvaluator::Compiled;
    Filter filter = Filter::Box;
    Aov aov = Aov::None;
    MappingFlags mapping;
    bool quiet = false;
    bool frame = false;
    bool noLegend = false;
};

nlohmann::ordered_json StatsJson(const RenderStats& stats) {
    nlohmann::ordered_json j;
    for (const StatField& f : FieldsOf(stats))
        std::visit([&](const auto& v) { j[f.name] = v; }, f.value);
    return j;
}

// What an AOV image's colours mean, for its legend (render/renderer.h's conventions).
std::string AovCaption(Aov aov, const Scene& scene, const RenderResult& r,
                       std::vector<LegendEntry>& entries) {
    char range[160];
    switch (aov) {
        case Aov::None:
            return "";
        case Aov::Normal:
            return "normal: (x, y, z) -> (red, green, blue) = (1 + n)/2";
        case Aov::Depth:
            std::snprintf(range, sizeof range,
                          "depth: white at t = %.4g (nearest) to grey at t = %.4g", r.aovLow,
                          r.aovHigh);
            return range;
        case Aov::Steps:
        case Aov::TrajectorySteps:
            std::snprintf(range, sizeof range,
                          "%s per sample: black 0, blue, red, yellow, white %.4g (99th percentile)",
                          aov == Aov::Steps ? "tracing steps" : "trajectory steps", r.aovHigh);
            return range;
        case Aov::Uv:
            return "uv of the highest-weight primitive: red = u, green = v";
        case Aov::Weights:
        case Aov::Primitive:
            for (size_t i = 0; i < scene.primitives.size(); ++i)
                entries.push_back({scene.primitives[i]->Name(), FalseColor(i)});
            return aov == Aov::Weights
                       ? "weights: each primitive's colour mixed by its eq.-3 weight"
                       : "primitive: the colour of the highest-weight primitive";
    }
    return "";
}

void Run(const RenderOptions& opt) {
    CheckOutputs({{"-o", opt.output}, {"--stats", opt.stats}});
    const auto parseStart = std::chrono::steady_clock::now();
    Scene scene = LoadSceneArgument(opt.scene);
    if (opt.frame) scene.camera.autoFrame = true;
    const double secondsParse =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - parseStart).count();
    RenderSettings settings;
    settings.width = opt.width > 0 ? opt.width : scene.image.width;
    settings.height = opt.height > 0 ? opt.height : scene.image.height;
    settings.spp = opt.spp > 0 ? opt.spp : scene.image.spp;
    settings.threads = opt.threads;
    settings.seed = opt.seed;
    settings.intersector = opt.intersector;
    settings.evaluator = opt.evaluator;
    settings.filter = opt.filter;
    settings.aov = opt.aov;
    settings.mapping = opt.mapping.ModeFor(scene);
    settings.trajectory = opt.mapping.trajectory;
    settings.auxiliaryWeight = opt.mapping.auxiliaryWeight;
    settings.timeTexturing = !opt.stats.empty();  // reported in the statistics only
    if (static_cast<long long>(settings.width) * settings.height > (1LL << 26))
        throw Error("--width × --height: at most 2^26 pixels");
    std::unique_ptr<ProgressBar> bar;
    if (!opt.quiet && isatty(STDERR_FILENO)) {
        bar = std::make_unique<ProgressBar>();
        settings.progress = [&bar](double f) { bar->Update(f); };
    }
    RenderResult result = Render(scene, settings);
    bar.reset();
    int height = result.height;
    std::vector<LegendEntry> entries;
    const std::string caption = AovCaption(opt.aov, scene, result, entries);
    if (!opt.noLegend) AppendLegend(result.width, height, result.rgb, caption, entries);
    WriteImage(opt.output, result.width, height, result.rgb);
    if (!opt.stats.empty()) {
        nlohmann::ordered_json j = StatsJson(result.stats);
        j["seconds_parse"] = secondsParse;  // reading the scene, before Render
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        j["peak_resident_mb"] = static_cast<double>(usage.ru_maxrss) / 1024;  // so far
        WriteFileAtomically(opt.stats, j.dump(2) + "\n");
    }
    if (!opt.quiet)
        std::fprintf(stderr,
                     "blobtex: wrote %s: %d×%d, %d spp, %.2f s, %.1f field evaluations/ray\n",
                     opt.output.c_str(), result.width, result.height, settings.spp,
                     result.stats.secondsTotal, result.stats.FieldEvaluationsPerRay());
}

}  // namespace

void RegisterRender(CLI::App& app) {
    auto* cmd = app.add_subcommand("render", "Ray-trace a scene to a PNG or OpenEXR image");
    auto opt = std::make_shared<RenderOptions>();
    cmd->add_option("scene", opt->scene,
                    "Scene file or built-in example; default: the default example")
        ->check(NonEmpty("a scene file or example name"));
    cmd->add_option("-o,--output", opt->output, "Output image, .png (sRGB) or .exr (linear)")
        ->capture_default_str();
    cmd->add_option("--width", opt->width, "Override the scene's image width")
        ->check(CLI::Range(1, 16384));
    cmd->add_option("--height", opt->height, "Override the scene's image height")
        ->check(CLI::Range(1, 16384));
    cmd->add_option("--spp", opt->spp, "Override the scene's samples per pixel")
        ->check(CLI::Range(1, 4096));
    cmd->add_option("--threads", opt->threads, "Worker threads (0: all cores)")
        ->check(CLI::Range(0, 1024));
    cmd->add_option("--seed", opt->seed, "Sampling seed");
    AddChoice<Intersector>(cmd, "--intersector", opt->intersector, IntersectorNames(),
                           "polynomial (default: exact roots where every active term is a point or "
                           "line blob, segment tracing elsewhere), segment (local Lipschitz "
                           "bounds) or sphere (global bound)");
    AddChoice<FieldEvaluator>(
        cmd, "--evaluator", opt->evaluator,
        {{"compiled", FieldEvaluator::Compiled}, {"tree", FieldEvaluator::Tree}},
        "compiled (default: the flat compiled field) or tree (every item "
        "through the tree: the reference, for comparisons)");
    AddChoice<Filter>(cmd, "--filter", opt->filter, FilterNames(), "Pixel filter (default box)");
    AddChoice<Aov>(cmd, "--aov", opt->aov, AovNames(),
                   "Write a debugging image instead of the shaded one, with a legend strip "
                   "below it");
    cmd->add_flag("--no-legend", opt->noLegend, "No legend strip below an --aov image");
    AddMappingOptions(cmd, opt->mapping);
    cmd->add_option("--stats", opt->stats, "Write render statistics as JSON to FILE");
    cmd->add_flag("-q,--quiet", opt->quiet, "No progress bar and no summary line");
    cmd->add_flag("--frame", opt->frame,
                  "Frame the model's surface from a three-quarter view (as camera: {auto: true}), "
                  "keeping the scene's fov and up");
    cmd->callback([opt] { Run(*opt); });
}

}  // namespace blobtex::cli
