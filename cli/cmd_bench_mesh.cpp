// `blobtex bench mesh`: what meshing costs a user. Each model is written to a file and meshed by
// a separate `blobtex mesh FILE` process (parsing, set-up and writing the .glb included) at three
// lattices, each half the cell of the one before: the default scene with its automatic atlas,
// and 1 000 and 100 000 blended points (support radius 0.1857, uniform in [-1, 1]³ for 1 000
// and in a cube of the same density for 100 000) with vertex colours only. Reported: process
// seconds and peak memory (wait4), voxels, vertices, triangles, and each halving's time ratio. With
// --blender SCRIPT (scripts/blender_peer.py), Blender's metaball polygonizer meshes the 1 000
// points at the same cells in the same run, and Blender's glTF importer reads two of the
// files written (what came through is reported).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "blobtex/io/atomic_file.h"
#include "blobtex/math/rng.h"
#include "cli_errors.h"
#include "commands.h"
#include "process_run.h"

namespace blobtex::cli {

namespace {

struct MeshBenchOptions {
    int threads = 2;
    int rounds = 1;
    size_t maxPoints = 100000;
    std::string blender;  // the peer's script; empty: no peer
    std::string json, dir;
};

constexpr double SupportRadius = 0.1857;

struct Lattice {
    std::string flag, value;  // --cell 0.01 or --resolution 256
};

struct MeshCase {
    std::string model, scene, points;  // points: the .xyz file, for the peer
    std::vector<Lattice> lattices;     // coarse to fine, halving the cell
    int textureSize = 0;               // -1: the automatic atlas (no --texture-size)
};

// Points uniform in the cube of side `side` centred at 0, written as `x y z` lines.
std::string WritePoints(const std::string& dir, size_t n, double side) {
    Pcg32 rng(n);
    std::ostringstream body;
    body.setf(std::ios::fixed);
    body.precision(6);
    for (size_t i = 0; i < n; ++i)
        body << side * (rng.Uniform() - 0.5) << ' ' << side * (rng.Uniform() - 0.5) << ' '
             << side * (rng.Uniform() - 0.5) << '\n';
    const std::string path = dir + "/points-" + std::to_string(n) + ".xyz";
    std::ofstream(path) << body.str();
    return path;
}

std::string WritePointsScene(const std::string& points) {
    const std::string path = points.substr(0, points.size() - 4) + ".yaml";
    std::ofstream(path) << "# blobtex bench mesh\nmodel:\n  points: {file: "
                        << std::filesystem::path(points).filename().string()
                        << ", radius: " << SupportRadius << "}\n";
    return path;
}

struct Measured {
    ProcessRun process;
    nlohmann::json stats;
};

Measured MeasureMesh(const MeshBenchOptions& opt, const MeshCase& c, const Lattice& lattice,
                     int threads, const std::string& output) {
    const std::string tag = std::filesystem::path(output).stem().string();
    const std::string stats = opt.dir + "/" + tag + ".stats.json",
                      log = opt.dir + "/" + tag + ".log";
    std::vector<std::string> argv = {SelfPath(), "mesh"};
    if (!c.scene.empty()) argv.push_back(c.scene);
    for (const std::string& a :
         {std::string("-o"), output, std::string("-q"), std::string("--stats"), stats,
          std::string("--threads"), std::to_string(threads), lattice.flag, lattice.value})
        argv.push_back(a);
    if (c.textureSize >= 0)
        argv.insert(argv.end(), {"--texture-size", std::to_string(c.textureSize)});
    Measured best;
    for (int round = 0; round < opt.rounds; ++round) {
        const ProcessRun run = RunProcess(argv, log);
        if (run.exitCode != 0) throw std::runtime_error("blobtex mesh failed (see " + log + ")");
        if (round == 0 || run.seconds < best.process.seconds)
            best = {run, nlohmann::json::parse(std::ifstream(stats))};
    }
    return best;
}

// Blender in the background with the peer script; its JSON result.
nlohmann::json RunBlender(const MeshBenchOptions& opt, const std::vector<std::string>& args,
                          const std::string& tag, ProcessRun* process) {
    const std::string out = opt.dir + "/" + tag + ".json", log = opt.dir + "/" + tag + ".log";
    std::vector<std::string> argv = {"blender",  "-b",        "--factory-startup",
                                     "--python", opt.blender, "--"};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.push_back(out);
    std::filesystem::remove(out);
    *process = RunProcess(argv, log);
    if (process->exitCode != 0 || !std::filesystem::exists(out))
        throw std::runtime_error("blender failed (see " + log + ")");
    return nlohmann::json::parse(std::ifstream(out));
}

std::string Format(const char* format, double x) {
    char text[64];
    std::snprintf(text, sizeof text, format, x);
    return text;
}

void Run(MeshBenchOptions opt) {
    CheckOutputs({{"--json", opt.json}});
    if (!opt.blender.empty()) CheckInputFile("--blender", opt.blender);
    if (opt.dir.empty())
        opt.dir = (std::filesystem::temp_directory_path() / "blobtex-bench-mesh").string();
    std::filesystem::create_directories(opt.dir);
    std::vector<MeshCase> cases;
    cases.push_back({"default scene (automatic atlas)",
                     "",
                     "",
                     {{"--resolution", "64"}, {"--resolution", "128"}, {"--resolution", "256"}},
                     -1});
    const std::string points1k = WritePoints(opt.dir, 1000, 2.0);
    cases.push_back({"1 000 points",
                     WritePointsScene(points1k),
                     points1k,
                     {{"--cell", "0.04"}, {"--cell", "0.02"}, {"--cell", "0.01"}}});
    if (opt.maxPoints >= 100000) {
        const std::string points = WritePoints(opt.dir, 100000, 2.0 * std::cbrt(100.0));
        cases.push_back(
            {"100 000 points",
             WritePointsScene(points),
             points,
             {{"--resolution", "128"}, {"--resolution", "256"}, {"--resolution", "512"}}});
    }
    nlohmann::ordered_json json;
    json["threads"] = opt.threads;
    json["rounds"] = opt.rounds;
    std::vector<std::string> notes;
    std::printf(
        "| model | lattice | process s | peak MB | voxels | vertices | triangles | "
        "time ÷ previous | Blender polygonize s (process s) | Blender triangles | "
        "Blender ÷ blobtex |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (size_t ci = 0; ci < cases.size(); ++ci) {
        const MeshCase& c = cases[ci];
        double previous = 0;
        for (size_t li = 0; li < c.lattices.size(); ++li) {
            const Lattice& lattice = c.lattices[li];
            const std::string tag = "case" + std::to_string(ci) + "-" + std::to_string(li);
            const Measured m =
                MeasureMesh(opt, c, lattice, opt.threads, opt.dir + "/" + tag + ".glb");
            const double seconds = m.process.seconds;
            std::string blenderCell = "", blenderTriangles = "", blenderRatio = "";
            nlohmann::ordered_json row = {{"model", c.model},
                                          {"lattice", lattice.flag + " " + lattice.value},
                                          {"threads", opt.threads},
                                          {"process_seconds", seconds},
                                          {"peak_resident_mb", m.process.peakMb},
                                          {"voxels_active", m.stats["voxels_active"]},
                                          {"vertices", m.stats["vertices"]},
                                          {"triangles", m.stats["triangles"]},
                                          {"seconds_total", m.stats["seconds_total"]}};
            if (previous > 0) row["time_ratio_to_previous"] = seconds / previous;
            if (!opt.blender.empty() && !c.points.empty() && lattice.flag == "--cell") {
                ProcessRun process;
                const nlohmann::json b = RunBlender(
                    opt, {"metaballs", c.points, Format("%.6g", SupportRadius), lattice.value},
                    "blender-" + tag, &process);
                const double polygonize = b["seconds_polygonize"].get<double>();
                blenderCell =
                    Format("%.2f", polygonize) + " (" + Format("%.2f", process.seconds) + ")";
                blenderTriangles = std::to_string(b["triangles"].get<long long>());
                blenderRatio = Format("%.1f", polygonize / seconds);
                row["blender_polygonize_seconds"] = polygonize;
                row["blender_process_seconds"] = process.seconds;
                row["blender_triangles"] = b["triangles"];
                row["blender_vertices"] = b["vertices"];
                row["blender_over_blobtex"] = polygonize / seconds;
                if (lattice.value == "0.01") {
                    notes.push_back(
                        "1 000 points at cell 0.01, " + std::to_string(opt.threads) +
                        " threads: Blender's polygonizer alone " + Format("%.2f s", polygonize) +
                        ", blobtex's whole process " + Format("%.2f s", seconds) + ": " +
                        Format("%.1f×", polygonize / seconds) + " (target ≥ 10×); triangles " +
                        Format("%.2f",
                               m.stats["triangles"].get<double>() / b["triangles"].get<double>()) +
                        " of Blender's (target within 2×)");
                    const Measured one =
                        MeasureMesh(opt, c, lattice, 1, opt.dir + "/one-thread.glb");
                    row["one_thread_process_seconds"] = one.process.seconds;
                    notes.push_back(
                        "the same on 1 thread: " + Format("%.2f s", one.process.seconds) + ", " +
                        Format("%.1f×", polygonize / one.process.seconds));
                }
            }
            std::printf("| %s | %s %s | %.2f | %.0f | %lld | %lld | %lld | %s | %s | %s | %s |\n",
                        c.model.c_str(), lattice.flag.c_str(), lattice.value.c_str(), seconds,
                        m.process.peakMb, m.stats["voxels_active"].get<long long>(),
                        m.stats["vertices"].get<long long>(), m.stats["triangles"].get<long long>(),
                        previous > 0 ? Format("%.2f", seconds / previous).c_str() : "",
                        blenderCell.c_str(), blenderTriangles.c_str(), blenderRatio.c_str());
            std::fflush(stdout);
            json["rows"].push_back(row);
            if (li + 1 == c.lattices.size() && previous > 0)
                notes.push_back(c.model + ": the last halving of the cell cost " +
                                Format("%.2f×", seconds / previous) + " the time (target ≤ 4.5×)");
            if (c.model == "100 000 points" && lattice.value == "512")
                notes.push_back("100 000 points at --resolution 512: peak " +
                                Format("%.0f MB", m.process.peakMb) + " (target ≤ 4096 MB)");
            previous = seconds;
        }
    }
    if (!opt.blender.empty()) {
        // What Blender's glTF importer makes of the files: the atlas and the vertex colours.
        ProcessRun process;
        const Measured textured = MeasureMesh(opt, cases[0], {"--resolution", "64"}, opt.threads,
                                              opt.dir + "/import-atlas.glb");
        const nlohmann::json a = RunBlender(opt, {"import", opt.dir + "/import-atlas.glb"},
                                            "blender-import-atlas", &process);
        MeshCase flat = cases[0];
        flat.textureSize = 0;
        const Measured coloured = MeasureMesh(opt, flat, {"--resolution", "64"}, opt.threads,
                                              opt.dir + "/import-colours.glb");
        const nlohmann::json v = RunBlender(opt, {"import", opt.dir + "/import-colours.glb"},
                                            "blender-import-colours", &process);
        json["blender_import_atlas"] = a;
        json["blender_import_colours"] = v;
        notes.push_back(
            "Blender's glTF importer, default scene at --resolution 64: with the atlas " +
            std::to_string(a["vertices"].get<long long>()) + " vertices (" +
            std::to_string(textured.stats["vertices"].get<long long>()) +
            " in blobtex, one per face corner's tile in the file), image " +
            (a["images"].empty() ? std::string("missing")
                                 : a["images"][0][0].get<std::string>() + " " +
                                       std::to_string(a["images"][0][1].get<int>()) + "²") +
            (a["image_in_material"].get<bool>() ? " in the material" : " unused") +
            "; without it " + std::to_string(v["vertices"].get<long long>()) + " vertices (" +
            std::to_string(coloured.stats["vertices"].get<long long>()) +
            " in blobtex), colour attributes " + v["color_attributes"].dump());
    }
    std::printf("\n");
    for (const std::string& n : notes) std::printf("- %s\n", n.c_str());
    std::printf("\nScenes, meshes and logs: %s\n", opt.dir.c_str());
    json["notes"] = notes;
    if (!opt.json.empty()) WriteFileAtomically(opt.json, json.dump(2) + "\n");
}

}  // namespace

void RegisterBenchMesh(CLI::App& bench) {
    auto* cmd = bench.add_subcommand(
        "mesh",
        "Mesh benchmark: the default scene, 10^3 and 10^5 points through `blobtex mesh` at three "
        "lattices; optionally Blender's metaball polygonizer as the peer");
    auto opt = std::make_shared<MeshBenchOptions>();
    cmd->add_option("--threads", opt->threads, "Threads of each blobtex process")
        ->check(CLI::Range(1, 1024))
        ->capture_default_str();
    cmd->add_option("--rounds", opt->rounds, "Runs per configuration (the fastest is kept)")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    cmd->add_option("--max-points", opt->maxPoints, "Leave out the 100 000 points above this")
        ->capture_default_str();
    cmd->add_option("--blender", opt->blender,
                    "Run Blender (on PATH) with this peer script: scripts/blender_peer.py");
    cmd->add_option("--dir", opt->dir, "Folder for the scenes, meshes and logs");
    cmd->add_option("--json", opt->json, "Write the results as JSON to FILE");
    cmd->callback([opt] { Run(*opt); });
}

}  // namespace blobtex::cli
