// `blobtex bench nodes`: what each node type costs. One small scene per node type beside the
// same primitives in a plain blend, and three scenes like an artist's (snowman, ring, cup)
// beside the default scene; each is written to a file and rendered by a separate
// `blobtex render FILE` process (parsing and set-up included) at the scenes' 640×480, 4 spp,
// each scene and its counterpart rendered in turn for --rounds rounds, the fastest of each kept.
// Reported: process time, the render's field evaluations per ray, and their ratios against the
// counterpart, measured in the same run.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "blobtex/bench/node_scenes.h"
#include "blobtex/io/atomic_file.h"
#include "cli_errors.h"
#include "commands.h"
#include "process_run.h"

namespace blobtex::cli {

namespace {

struct NodesOptions {
    int threads = 2;
    int rounds = 5;
    int width = 0, height = 0, spp = 0;  // 0: the scenes' own
    std::string json, dir;
};

struct Measured {
    double seconds = 0, evaluationsPerRay = 0;
};

// One `blobtex render` of a scene file (or of the default scene for an empty path).
Measured RenderOnce(const NodesOptions& opt, const std::string& scene, const std::string& tag) {
    const std::string stats = opt.dir + "/" + tag + ".stats.json",
                      log = opt.dir + "/" + tag + ".log";
    std::vector<std::string> argv = {SelfPath(), "render"};
    if (!scene.empty()) argv.push_back(scene);
    for (const std::string& a :
         {std::string("-o"), opt.dir + "/" + tag + ".png", std::string("-q"),
          std::string("--stats"), stats, std::string("--threads"), std::to_string(opt.threads)})
        argv.push_back(a);
    if (opt.width) argv.insert(argv.end(), {"--width", std::to_string(opt.width)});
    if (opt.height) argv.insert(argv.end(), {"--height", std::to_string(opt.height)});
    if (opt.spp) argv.insert(argv.end(), {"--spp", std::to_string(opt.spp)});
    const ProcessRun run = RunProcess(argv, log);
    if (run.exitCode != 0) throw std::runtime_error("blobtex render failed (see " + log + ")");
    std::ifstream in(stats);
    const nlohmann::json s = nlohmann::json::parse(in);
    return {run.seconds, s.value("field_evaluations_per_ray", 0.0)};
}

struct Scene {
    std::string path, tag;
};

// A scene and its counterpart, rendered in turn for --rounds rounds, each keeping its fastest:
// the machine is shared, and a burst of load that slows one round slows both of its renders,
// not all the rounds of one of them.
std::pair<Measured, Measured> MeasurePair(const NodesOptions& opt, const Scene& a, const Scene& b) {
    Measured bestA, bestB;
    for (int round = 0; round < opt.rounds; ++round) {
        const Measured ma = RenderOnce(opt, a.path, a.tag), mb = RenderOnce(opt, b.path, b.tag);
        if (round == 0 || ma.seconds < bestA.seconds) bestA = ma;
        if (round == 0 || mb.seconds < bestB.seconds) bestB = mb;
    }
    return {bestA, bestB};
}

std::string WriteScene(const NodesOptions& opt, const std::string& tag, const std::string& text) {
    const std::string path = opt.dir + "/" + tag + ".yaml";
    std::ofstream(path) << text;
    return path;
}

// A file name for a case ("transform (scale …)" → "transform").
std::string Tag(const std::string& name) { return name.substr(0, name.find(' ')); }

void Run(NodesOptions opt) {
    CheckOutputs({{"--json", opt.json}});
    if (opt.dir.empty())
        opt.dir = (std::filesystem::temp_directory_path() / "blobtex-bench-nodes").string();
    std::filesystem::create_directories(opt.dir);
    nlohmann::ordered_json json;
    json["threads"] = opt.threads;
    json["rounds"] = opt.rounds;
    int over = 0;
    std::printf(
        "| node | node s | plain blend s | time ratio | evaluations/ray | plain | evaluations "
        "ratio | within 3× |\n|---|---|---|---|---|---|---|---|\n");
    for (const NodeBenchCase& c : NodeBenchCases()) {
        const std::string tag = Tag(c.name);
        const auto [node, plain] =
            MeasurePair(opt, {WriteScene(opt, tag, c.node), tag},
                        {WriteScene(opt, tag + "-blend", c.plain), tag + "-blend"});
        const double timeRatio = node.seconds / plain.seconds;
        const double evalRatio = node.evaluationsPerRay / std::max(plain.evaluationsPerRay, 1e-9);
        const bool ok = timeRatio <= 3 && evalRatio <= 3;
        over += !ok;
        std::printf("| %s | %.2f | %.2f | %.2f | %.1f | %.1f | %.2f | %s |\n", c.name.c_str(),
                    node.seconds, plain.seconds, timeRatio, node.evaluationsPerRay,
                    plain.evaluationsPerRay, evalRatio, ok ? "yes" : "**no**");
        json["nodes"].push_back({{"node", c.name},
                                 {"seconds", node.seconds},
                                 {"plain_seconds", plain.seconds},
                                 {"evaluations_per_ray", node.evaluationsPerRay},
                                 {"plain_evaluations_per_ray", plain.evaluationsPerRay}});
    }
    std::printf(
        "\n| scene | what | s | default scene s | × default scene | evaluations/ray | target | "
        "met |\n|---|---|---|---|---|---|---|---|\n");
    for (const ArtistBenchScene& a : ArtistBenchScenes()) {
        const auto [m, base] =
            MeasurePair(opt, {WriteScene(opt, a.name, a.scene), a.name}, {"", "default"});
        const double ratio = m.seconds / base.seconds;
        const bool ok = ratio <= a.targetRatio && m.evaluationsPerRay <= 40;
        over += !ok;
        std::printf("| %s | %s | %.2f | %.2f | %.2f | %.1f | ≤ %.0f×, ≤ 40 | %s |\n",
                    a.name.c_str(), a.description.c_str(), m.seconds, base.seconds, ratio,
                    m.evaluationsPerRay, a.targetRatio, ok ? "yes" : "**no**");
        json["artist"].push_back({{"scene", a.name},
                                  {"seconds", m.seconds},
                                  {"default_seconds", base.seconds},
                                  {"evaluations_per_ray", m.evaluationsPerRay}});
    }
    json["targets_missed"] = over;
    std::printf("\n%d target%s missed. Scenes, images and logs: %s\n", over, over == 1 ? "" : "s",
                opt.dir.c_str());
    if (!opt.json.empty()) WriteFileAtomically(opt.json, json.dump(2) + "\n");
}

}  // namespace

void RegisterBenchNodes(CLI::App& bench) {
    auto* cmd = bench.add_subcommand(
        "nodes",
        "Node-type benchmark: one scene per node type against the same primitives in a plain "
        "blend, and an artist's scenes against the default scene, each through `blobtex render`");
    auto opt = std::make_shared<NodesOptions>();
    cmd->add_option("--threads", opt->threads, "Render threads")
        ->check(CLI::Range(1, 1024))
        ->capture_default_str();
    cmd->add_option(
           "--rounds", opt->rounds,
           "Rounds of each scene and its counterpart, in turn (the fastest of each is kept)")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    cmd->add_option("--width", opt->width, "Image width (default: the scenes' 640)")
        ->check(CLI::Range(1, 16384));
    cmd->add_option("--height", opt->height, "Image height (default: the scenes' 480)")
        ->check(CLI::Range(1, 16384));
    cmd->add_option("--spp", opt->spp, "Samples per pixel (default: the scenes' 4)")
        ->check(CLI::Range(1, 4096));
    cmd->add_option("--dir", opt->dir, "Where the scenes, images and logs go");
    cmd->add_option("--json", opt->json, "Also write the results as JSON to FILE");
    cmd->callback([opt] { Run(*opt); });
}

}  // namespace blobtex::cli
