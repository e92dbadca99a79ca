// `blobtex bench scale`: what a user meets when a scene grows. Point blobs at a fixed density
// (support radius 0.1857, about 20 overlapping supports each) for n = 10³, 10⁴, 10⁵ written as
// YAML and 10⁶ as a bulk .xyz file; each scene is written to a file and rendered by a separate
// `blobtex render FILE` process — the code path a user runs, parsing and set-up included —
// with 1 and 2 threads, the fastest of --rounds runs (3) kept. Reported: the process's wall time
// and peak resident memory (wait4), and from its --stats: parse, set-up (after parsing, before the
// first ray) and render seconds, field evaluations per ray. With --povray, POV-Ray 3.7 renders the
// same blobs in the same run (its own trace time, as the renderer benchmark reports it).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "blobtex/io/atomic_file.h"
#include "blobtex/io/povray_export.h"
#include "blobtex/io/scene.h"
#include "blobtex/math/rng.h"
#include "cli_errors.h"
#include "commands.h"
#include "povray_log.h"
#include "process_run.h"

namespace blobtex::cli {

namespace {

struct ScaleOptions {
    int size = 512;
    bool povray = false;
    size_t maxCount = 1000000;
    int rounds = 3;  // each configuration runs this often; the fastest run is reported
    std::string json;
};

constexpr double SupportRadius = 0.1857;
constexpr double Overlaps = 20;  // expected other supports meeting each one

// The side of the cube holding n points at the fixed density.
double Side(size_t n) {
    const double reach = 4.0 / 3 * Pi * std::pow(2 * SupportRadius, 3);  // centres within 2R
    return std::cbrt(static_cast<double>(n) * reach / Overlaps);
}

// Writes the scene (and, for bulk, its data file) and returns the scene's path.
std::string WriteScaleScene(const std::string& dir, size_t n, bool bulk) {
    const double side = Side(n);
    Pcg32 rng(n);
    const std::string name = "points-" + std::to_string(n);
    std::ostringstream head;
    head.precision(9);
    head << "# blobtex bench scale: " << n << " points, support radius " << SupportRadius
         << ", about " << Overlaps << " overlapping supports each\n"
         << "camera: {eye: [0, 0, " << 2.2 * side << "], target: [0, 0, 0], fov: 40}\n"
         << "lights: [{position: [" << side << ", " << 1.5 * side << ", " << 3 * side << "]}]\n"
         << "image: {width: 512, height: 512, spp: 1}\nmodel:\n";
    std::ostringstream body;
    body.setf(std::ios::fixed);
    body.precision(5);
    if (bulk)
        head << "  points: {file: " << name << ".xyz, radius: " << SupportRadius << "}\n";
    else
        head << "  blend:\n";
    for (size_t i = 0; i < n; ++i) {
        const double x = side * (rng.Uniform() - 0.5), y = side * (rng.Uniform() - 0.5),
                     z = side * (rng.Uniform() - 0.5);
        if (bulk) {
            body << x << ' ' << y << ' ' << z << '\n';
        } else {
            body << "    - point: {center: [" << x << ", " << y << ", " << z
                 << "], radius: " << SupportRadius << "}\n";
        }
    }
    const std::string scene = dir + "/" + name + ".yaml";
    if (bulk) {
        std::ofstream(dir + "/" + name + ".xyz") << body.str();
        std::ofstream(scene) << head.str();
    } else {
        std::ofstream(scene) << head.str() << body.str();
    }
    return scene;
}

struct Row {
    size_t n = 0;
    std::string format;
    int threads = 0;
    ProcessRun process;
    nlohmann::json stats;
    double povrayTrace = 0, povraySeconds = 0, povrayPeakMb = 0;
    double RenderSeconds() const { return stats.value("seconds_total", 0.0); }
};

// POV-Ray's render of a scene file, when asked for: its trace time, process time and peak.
struct PovrayRun {
    double trace = 0, seconds = 0, peakMb = 0;
    std::string command;
};

PovrayRun RunPovray(const std::string& dir, const std::string& scene, size_t n, int size) {
    PovrayRun out;
    const Scene s = LoadScene(scene);
    const std::string pov = dir + "/points-" + std::to_string(n) + ".pov";
    std::ofstream(pov) << ExportPovRay(s, size, size);
    const std::string log = pov + ".log";
    const std::vector<std::string> argv = {"povray",
                                           "+I" + pov,
                                           "+O" + dir + "/povray.png",
                                           "+W" + std::to_string(size),
                                           "+H" + std::to_string(size),
                                           "-D",
                                           "-A",
                                           "+WT2"};
    for (const auto& a : argv) out.command += (out.command.empty() ? "" : " ") + a;
    const ProcessRun p = RunProcess(argv, log);
    if (p.exitCode != 0) throw std::runtime_error("povray failed (see " + log + ")");
    out.trace = PovrayTraceSeconds(log);
    out.seconds = p.seconds;
    out.peakMb = p.peakMb;
    return out;
}

// `blobtex render` on the scene file, the best of opt.rounds runs. The machine is shared: the
// fastest of a few runs is the least disturbed one — the fastest process for the wall time,
// the fastest render for its statistics.
Row MeasureRender(const ScaleOptions& opt, const std::string& dir, const std::string& scene,
                  size_t n, bool bulk, int threads) {
    const std::string stats = dir + "/stats.json", log = dir + "/render.log";
    const std::vector<std::string> argv = {SelfPath(),
                                           "render",
                                           scene,
                                           "-o",
                                           dir + "/render.png",
                                           "--threads",
                                           std::to_string(threads),
                                           "--width",
                                           std::to_string(opt.size),
                                           "--height",
                                           std::to_string(opt.size),
                                           "--spp",
                                           "1",
                                           "--mapping",
                                           "none",
                                           "-q",
                                           "--stats",
                                           stats};
    Row r;
    r.n = n;
    r.format = bulk ? "bulk .xyz" : "YAML";
    r.threads = threads;
    for (int round = 0; round < opt.rounds; ++round) {
        const ProcessRun run = RunProcess(argv, log);
        if (run.exitCode != 0) throw std::runtime_error("blobtex render failed (see " + log + ")");
        if (round == 0 || run.seconds < r.process.seconds) r.process = run;
        std::ifstream in(stats);
        const nlohmann::json s = nlohmann::json::parse(in);
        if (round == 0 || s.value("seconds_total", 0.0) < r.RenderSeconds()) r.stats = s;
    }
    return r;
}

void PrintRow(const Row& r, const std::string& povCommand, nlohmann::ordered_json& json) {
    const double parse = r.stats.value("seconds_parse", 0.0),
                 setup = r.stats.value("seconds_setup", 0.0);
    char pov[96] = "—", ratio[32] = "—";
    if (r.povrayTrace > 0) {
        std::snprintf(pov, sizeof pov, "%.3f (%.0f)", r.povrayTrace, r.povrayPeakMb);
        std::snprintf(ratio, sizeof ratio, "%.2f", r.RenderSeconds() / r.povrayTrace);
    }
    std::printf("| %zu | %s | %d | %.2f | %.0f | %.2f | %.3f | %.3f | %.1f | %s | %s |\n", r.n,
                r.format.c_str(), r.threads, r.process.seconds, r.process.peakMb, parse, setup,
                r.RenderSeconds() - setup, r.stats.value("field_evaluations_per_ray", 0.0), pov,
                ratio);
    std::fflush(stdout);
    json["runs"].push_back(
        {{"points", r.n},
         {"scene_file", r.format},
         {"threads", r.threads},
         {"process_seconds", r.process.seconds},
         {"peak_resident_mb", r.process.peakMb},
         {"seconds_parse", parse},
         {"seconds_setup", setup},
         {"seconds_render", r.RenderSeconds() - setup},
         {"rays", r.stats.value("rays", 0)},
         {"field_evaluations_per_ray", r.stats.value("field_evaluations_per_ray", 0.0)},
         {"povray_trace_seconds", r.povrayTrace},
         {"povray_process_seconds", r.povraySeconds},
         {"povray_peak_mb", r.povrayPeakMb},
         {"povray_command", povCommand}});
}

// The targets, as ratios and figures measured in this run.
std::vector<std::string> TargetNotes(const std::vector<Row>& rows) {
    std::vector<std::string> notes;
    char buf[320];
    const auto find = [&](size_t n, int threads) -> const Row* {
        for (const Row& r : rows)
            if (r.n == n && r.threads == threads) return &r;
        return nullptr;
    };
    const auto perRay = [](const Row& r) {
        const double rays = r.stats.value("rays", 0.0);
        return rays > 0 ? (r.RenderSeconds() - r.stats.value("seconds_setup", 0.0)) / rays : 0;
    };
    if (const Row* r = find(100000, 2)) {
        std::snprintf(buf, sizeof buf,
                      "10^5 points (YAML), 2 threads: process %.2f s (target ≤ 10), peak %.0f MB "
                      "(≤ 2048), set-up %.3f s (≤ 1)",
                      r->process.seconds, r->process.peakMb, r->stats.value("seconds_setup", 0.0));
        notes.push_back(buf);
    }
    if (const Row* r = find(1000000, 2)) {
        std::snprintf(buf, sizeof buf,
                      "10^6 points (bulk), 2 threads: process %.2f s (target ≤ 60), peak %.0f MB "
                      "(≤ 8192)",
                      r->process.seconds, r->process.peakMb);
        notes.push_back(buf);
    }
    const Row *a = find(1000, 1), *b = find(100000, 1);
    if (a && b) {
        std::snprintf(buf, sizeof buf,
                      "10^3 → 10^5 points, 1 thread: time per ray grows %.2fx (target ≤ 1.5), "
                      "field evaluations per ray %.2fx",
                      perRay(*b) / perRay(*a),
                      b->stats.value("field_evaluations_per_ray", 0.0) /
                          a->stats.value("field_evaluations_per_ray", 1.0));
        notes.push_back(buf);
    }
    if (const Row* one = find(100000, 1), *two = find(100000, 2); one && two) {
        std::snprintf(buf, sizeof buf,
                      "10^5 points: 2 threads vs 1: render (set-up + rays) %.2fx faster (target ≥ "
                      "1.9), whole process %.2fx (parsing is one thread)",
                      one->RenderSeconds() / two->RenderSeconds(),
                      one->process.seconds / two->process.seconds);
        notes.push_back(buf);
    }
    for (const Row& r : rows)
        if (r.povrayTrace > 0) {
            std::snprintf(buf, sizeof buf,
                          "%zu points, 2 threads: blobtex render (set-up included) / POV-Ray "
                          "trace = %.2f (target ≤ 0.5); whole processes %.2f s vs %.2f s",
                          r.n, r.RenderSeconds() / r.povrayTrace, r.process.seconds,
                          r.povraySeconds);
            notes.push_back(buf);
        }
    return notes;
}

void Run(const ScaleOptions& opt) {
    CheckOutputs({{"--json", opt.json}});
    const std::string dir = (std::filesystem::temp_directory_path() / "blobtex-scale").string();
    std::filesystem::create_directories(dir);
    std::printf(
        "| points | scene file | threads | process s | peak MB | parse s | set-up s | render s | "
        "evaluations/ray | POV-Ray trace s (peak MB) | blobtex render / POV-Ray trace |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::vector<Row> rows;
    nlohmann::ordered_json json;
    json["size"] = opt.size;
    for (size_t n : {size_t(1000), size_t(10000), size_t(100000), size_t(1000000)}) {
        if (n > opt.maxCount) break;
        const bool bulk = n >= 1000000;
        const std::string scene = WriteScaleScene(dir, n, bulk);
        const PovrayRun pov =
            opt.povray && !bulk ? RunPovray(dir, scene, n, opt.size) : PovrayRun{};
        for (int threads : {1, 2}) {
            Row r = MeasureRender(opt, dir, scene, n, bulk, threads);
            if (threads == 2) {  // POV-Ray ran on two threads
                r.povrayTrace = pov.trace;
                r.povraySeconds = pov.seconds;
                r.povrayPeakMb = pov.peakMb;
            }
            PrintRow(r, threads == 2 ? pov.command : "", json);
            rows.push_back(r);
        }
    }
    const std::vector<std::string> notes = TargetNotes(rows);
    std::printf("\n");
    for (const std::string& n : notes) std::printf("- %s\n", n.c_str());
    std::printf("\nScenes and logs: %s\n", dir.c_str());
    json["notes"] = notes;
    if (!opt.json.empty()) WriteFileAtomically(opt.json, json.dump(2) + "\n");
}

}  // namespace

void RegisterBenchScale(CLI::App& bench) {
    auto* scale = bench.add_subcommand(
        "scale",
        "Scale benchmark: 10^3..10^6 points from scene files through `blobtex render`, "
        "1 and 2 threads, peak memory; optionally POV-Ray");
    auto opt = std::make_shared<ScaleOptions>();
    scale->add_option("--size", opt->size, "Image width and height")
        ->check(CLI::Range(8, 4096))
        ->capture_default_str();
    scale->add_flag("--povray", opt->povray,
                    "Also render the YAML scenes with POV-Ray 3.7 (povray on PATH)");
    scale->add_option("--max-count", opt->maxCount, "Largest point count to run")
        ->capture_default_str();
    scale->add_option("--rounds", opt->rounds, "Runs per configuration (the fastest is kept)")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    scale->add_option("--json", opt->json, "Write the results as JSON to FILE");
    scale->callback([opt] { Run(*opt); });
}

}  // namespace blobtex::cli
