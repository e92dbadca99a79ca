// `blobtex bench queries [SCENE] --points FILE [--surface-points FILE]`: the C++ core's own speed
// at the array queries the Python module exposes, on points given in a file, so that
// python/bench/bench_python.py times the module on exactly the same points and reports the
// ratio. FILE holds float64 x, y, z triples (NumPy's `tofile`). Reported: points per second of
// the field (PointQueries::Values) and, on the surface points, of each primitive's (u, v) under
// the field mapping (what `blobtex probe` computes per point), the best of --rounds.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "blobtex/io/atomic_file.h"
#include "blobtex/io/examples.h"
#include "blobtex/query/point_queries.h"
#include "cli_errors.h"
#include "commands.h"

namespace blobtex::cli {

namespace {

struct QueryBenchOptions {
    std::string scene;
    std::string points, surfacePoints, json;
    int threads = 1;
    int rounds = 3;
};

std::vector<double> ReadPoints(const std::string& option, const std::string& path) {
    CheckInputFile(option, path);
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const auto bytes = static_cast<size_t>(in.tellg());
    if (bytes % (3 * sizeof(double)) != 0)
        throw Error(FileLoc{path}, "expected float64 x, y, z triples (a multiple of 24 bytes)");
    std::vector<double> xyz(bytes / sizeof(double));
    in.seekg(0);
    in.read(reinterpret_cast<char*>(xyz.data()), static_cast<std::streamsize>(bytes));
    for (double v : xyz)
        if (!std::isfinite(v)) throw Error(FileLoc{path}, "holds a coordinate that is not finite");
    return xyz;
}

// The best points-per-second of `rounds` runs of query over n points.
template <class Query>
double BestRate(int rounds, size_t n, const Query& query) {
    double best = 0;
    for (int r = 0; r < rounds; ++r) {
        const auto start = std::chrono::steady_clock::now();
        query();
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        best = std::max(best, static_cast<double>(n) / s);
    }
    return best;
}

void Run(const QueryBenchOptions& opt) {
    CheckOutputs({{"--json", opt.json}});
    const std::vector<double> xyz = ReadPoints("--points", opt.points);
    const Scene scene = LoadSceneArgument(opt.scene);
    const PointQueries queries(scene);
    nlohmann::ordered_json j;
    j["scene"] = scene.source;
    j["threads"] = opt.threads;
    const PointArray p{xyz.data(), xyz.size() / 3};
    j["field_points"] = p.count;
    // A new result array each time, as a caller of the core's query gets one.
    j["field_points_per_second"] = BestRate(opt.rounds, p.count, [&] {
        const std::unique_ptr<double[]> values(new double[p.count]);
        (void)queries.Values(p, values.get(), opt.threads);
    });
    if (!opt.surfacePoints.empty()) {
        const std::vector<double> sxyz = ReadPoints("--surface-points", opt.surfacePoints);
        const PointArray s{sxyz.data(), sxyz.size() / 3};
        std::vector<double> uv(2 * s.count), end(3 * s.count);
        std::vector<int8_t> method(s.count);
        std::vector<int32_t> steps(s.count);
        const UvArrays out{uv.data(), method.data(), steps.data(), end.data()};
        j["uv_points"] = s.count;
        nlohmann::ordered_json rates;
        for (size_t c = 0; c < scene.primitives.size(); ++c)
            rates[scene.primitives[c]->Name()] = BestRate(opt.rounds, s.count, [&] {
                (void)queries.Uvs(s, c, MappingMode::Field, out, opt.threads);
            });
        j["uv_points_per_second"] = rates;
    }
    const std::string text = j.dump(2) + "\n";
    if (opt.json.empty())
        std::cout << text;
    else
        WriteFileAtomically(opt.json, text);
}

}  // namespace

void RegisterBenchQueries(CLI::App& bench) {
    auto* cmd = bench.add_subcommand(
        "queries",
        "The array queries' speed (field, uv) on points from a float64 file, for the "
        "Python module's benchmark");
    auto opt = std::make_shared<QueryBenchOptions>();
    cmd->add_option("scene", opt->scene, "Scene file or built-in example; default: the default")
        ->check(NonEmpty("a scene file or example name"));
    cmd->add_option("--points", opt->points, "float64 x, y, z triples: the field's points")
        ->required();
    cmd->add_option("--surface-points", opt->surfacePoints,
                    "float64 x, y, z triples on the surface: the uv points");
    cmd->add_option("--threads", opt->threads, "Worker threads (0: all cores)")
        ->capture_default_str()
        ->check(CLI::Range(0, 1024));
    cmd->add_option("--rounds", opt->rounds, "Runs of each query; the best is reported")
        ->capture_default_str()
        ->check(CLI::Range(1, 100));
    cmd->add_option("--json", opt->json, "Write the results to FILE instead of stdout");
    cmd->callback([opt] { Run(*opt); });
}

}  // namespace blobtex::cli
