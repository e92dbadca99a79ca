// `blobtex bench render`: the renderer's benchmark (issue: renderer). Renders (a) the default
// scene, (b) 1 000 and (c) 100 000 random blending points at a fixed density, at 512×512 and
// 1 spp, with segment and sphere tracing and 1 and 2 threads; with --povray, POV-Ray 3.7 renders
// the same blobs in the same run and its own reported trace time is the peer figure.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "blobtex/bench/bench_scenes.h"
#include "blobtex/io/atomic_file.h"
#include "blobtex/io/examples.h"
#include "blobtex/io/povray_export.h"
#include "blobtex/render/renderer.h"
#include "cli_errors.h"
#include "commands.h"
#include "povray_log.h"

namespace blobtex::cli {

namespace {

struct BenchOptions {
    int size = 512;
    bool povray = false;
    std::string json;
};

struct Row {
    std::string scene, config;
    int width = 0, height = 0;
    double seconds = 0;
    RenderStats stats;
};

Row RunOurs(const std::string& name, const Scene& scene, int size, Intersector mode, int threads) {
    RenderSettings s;
    s.width = s.height = size;
    s.spp = 1;
    s.threads = threads;
    s.intersector = mode;
    const RenderResult r = Render(scene, s);
    const char* modeName = mode == Intersector::Segment  ? "segment"
                           : mode == Intersector::Sphere ? "sphere"
                                                         : "polynomial";
    Row row{name,
            std::string(modeName) + ", " + std::to_string(threads) + " thread" +
                (threads > 1 ? "s" : ""),
            size,
            size,
            r.stats.secondsTotal,
            r.stats};
    return row;
}

// POV-Ray's own trace time, from its statistics ("Trace Time: ... (1.234 seconds)").
double RunPovray(const Scene& scene, int size, int threads, const std::string& dir,
                 const std::string& name, std::string* command) {
    const std::string pov = dir + "/" + name + ".pov", png = dir + "/" + name + "-povray.png",
                      log = dir + "/" + name + "-povray-" + std::to_string(threads) + ".log";
    std::ofstream(pov) << ExportPovRay(scene, size, size);
    *command = "povray +I" + pov + " +O" + png + " +W" + std::to_string(size) + " +H" +
               std::to_string(size) + " -D -A +WT" + std::to_string(threads);
    const int rc = std::system((*command + " >" + log + " 2>&1").c_str());
    if (rc != 0) throw std::runtime_error("povray failed (see " + log + ")");
    return PovrayTraceSeconds(log);
}

struct BenchCase {
    std::string name;
    Scene scene;
    int sphereSize;  // sphere tracing with a global bound is slow on many primitives
};

// The results so far: the table rows as they are printed, the JSON and the notes.
struct BenchReport {
    std::vector<Row> rows;
    nlohmann::ordered_json json;
    std::vector<std::string> notes;

    void Print(const Row& r) {
        const double raysPerSecond = r.seconds > 0 ? r.stats.Rays() / r.seconds : 0;
        if (r.stats.Rays() == 0) {  // a peer: only its time is known
            std::printf("| %s | %s | %dx%d | %.3f | — | — |\n", r.scene.c_str(), r.config.c_str(),
                        r.width, r.height, r.seconds);
        } else {
            std::printf("| %s | %s | %dx%d | %.3f | %.0f | %.1f |\n", r.scene.c_str(),
                        r.config.c_str(), r.width, r.height, r.seconds, raysPerSecond,
                        r.stats.FieldEvaluationsPerRay());
        }
        std::fflush(stdout);
        json["runs"].push_back({{"scene", r.scene},
                                {"renderer", r.config},
                                {"width", r.width},
                                {"height", r.height},
                                {"seconds", r.seconds},
                                {"rays", r.stats.Rays()},
                                {"rays_per_second", raysPerSecond},
                                {"field_evaluations_per_ray", r.stats.FieldEvaluationsPerRay()}});
        rows.push_back(r);
    }
};

// One scene: segment and polynomial on 1 and 2 threads, sphere on 1, POV-Ray when asked.
void RunCase(const BenchOptions& opt, const BenchCase& c, const std::string& dir,
             BenchReport& report) {
    const Row seg1 = RunOurs(c.name, c.scene, opt.size, Intersector::Segment, 1);
    report.Print(seg1);
    const Row seg2 = RunOurs(c.name, c.scene, opt.size, Intersector::Segment, 2);
    report.Print(seg2);
    const Row sph = RunOurs(c.name, c.scene, c.sphereSize, Intersector::Sphere, 1);
    report.Print(sph);
    const Row poly1 = RunOurs(c.name, c.scene, opt.size, Intersector::Polynomial, 1);
    report.Print(poly1);
    const Row poly2 = RunOurs(c.name, c.scene, opt.size, Intersector::Polynomial, 2);
    report.Print(poly2);
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s: segment tracing needs %.1fx fewer field evaluations per ray than sphere "
                  "tracing; 2 threads are %.2fx faster than 1",
                  c.name.c_str(),
                  sph.stats.FieldEvaluationsPerRay() / seg1.stats.FieldEvaluationsPerRay(),
                  seg1.seconds / seg2.seconds);
    report.notes.push_back(buf);
    if (!opt.povray) return;
    for (int threads : {1, 2}) {
        std::string command;
        const double trace = RunPovray(c.scene, opt.size, threads, dir, c.name, &command);
        report.Print({c.name,
                      "POV-Ray 3.7 trace time, " + std::to_string(threads) + " thread" +
                          (threads > 1 ? "s" : ""),
                      opt.size,
                      opt.size,
                      trace,
                      {}});
        const double seg = threads == 1 ? seg1.seconds : seg2.seconds;
        const double poly = threads == 1 ? poly1.seconds : poly2.seconds;
        std::snprintf(buf, sizeof buf,
                      "%s: blobtex/POV-Ray time with %d thread(s): segment %.2f, polynomial %.2f "
                      "(`%s`)",
                      c.name.c_str(), threads, seg / trace, poly / trace, command.c_str());
        report.notes.push_back(buf);
    }
}

void Run(const BenchOptions& opt) {
    CheckOutputs({{"--json", opt.json}});
    std::vector<BenchCase> cases;  // scenes move, they do not copy
    cases.push_back({"a-default", LoadExample(DefaultExampleName), opt.size});
    cases.push_back({"b-points-1000", RandomPointsScene(1000, 0.4, 1), 32});
    cases.push_back({"c-points-100000", RandomPointsScene(100000, 0.4, 1), 8});
    const std::string dir = (std::filesystem::temp_directory_path() / "blobtex-bench").string();
    std::filesystem::create_directories(dir);
    BenchReport report;
    std::printf(
        "| scene | renderer | image | seconds | rays/s | field evaluations per ray "
        "|\n|---|---|---|---|---|---|\n");
    for (const BenchCase& c : cases) RunCase(opt, c, dir, report);
    // Cost per ray from 1 000 to 100 000 primitives at a fixed density.
    const size_t perCase = opt.povray ? 7 : 5;
    const Row& b = report.rows[perCase];
    const Row& c = report.rows[2 * perCase];
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "1 000 → 100 000 points: time per ray grows %.2fx, field evaluations per ray "
                  "%.2fx (segment, 1 thread)",
                  (c.seconds / c.stats.Rays()) / (b.seconds / b.stats.Rays()),
                  c.stats.FieldEvaluationsPerRay() / b.stats.FieldEvaluationsPerRay());
    report.notes.push_back(buf);
    std::printf("\n");
    for (const std::string& n : report.notes) std::printf("- %s\n", n.c_str());
    report.json["notes"] = report.notes;
    if (!opt.json.empty()) WriteFileAtomically(opt.json, report.json.dump(2) + "\n");
}

}  // namespace

void RegisterBench(CLI::App& app) {
    auto* bench = app.add_subcommand("bench", "Benchmarks");
    bench->require_subcommand(1);
    auto* render =
        bench->add_subcommand("render",
                              "Renderer benchmark: default, 1 000 and 100 000 points; segment vs "
                              "sphere tracing; 1 vs 2 threads; optionally POV-Ray");
    auto opt = std::make_shared<BenchOptions>();
    render->add_option("--size", opt->size, "Image width and height")
        ->check(CLI::Range(8, 4096))
        ->capture_default_str();
    render->add_flag("--povray", opt->povray,
                     "Also render each scene with POV-Ray 3.7 (povray on PATH)");
    render->add_option("--json", opt->json, "Write the results as JSON to FILE");
    render->callback([opt] { Run(*opt); });
    RegisterTable1(*bench);
    RegisterBenchScale(*bench);
    RegisterBenchNodes(*bench);
    RegisterBenchMesh(*bench);
    RegisterBenchQueries(*bench);
    // One summary line when the benchmark is done; -q may follow the benchmark's name.
    auto quiet = std::make_shared<bool>(false);
    bench->add_flag("-q,--quiet", *quiet, "No summary line");
    for (CLI::App* sub : bench->get_subcommands({})) sub->fallthrough();
    const auto start = std::chrono::steady_clock::now();
    bench->callback([bench, quiet, start] {
        if (*quiet) return;
        std::fflush(stdout);  // the tables first, then the summary
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "blobtex: bench %s done: %.2f s\n",
                     bench->get_subcommands().at(0)->get_name().c_str(), seconds);
    });
}

}  // namespace blobtex::cli
