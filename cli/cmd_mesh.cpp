// `blobtex mesh [SCENE] -o OUT.glb|.gltf|.ply|.obj ...`: the scene's surface as a textured
// triangle mesh (mesh/mesher.h).
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <variant>

#include "blobtex/io/atomic_file.h"
#include "blobtex/io/examples.h"
#include "blobtex/io/mesh_output.h"
#include "blobtex/mesh/mesher.h"
#include "blobtex/mesh/narrow_band.h"
#include "cli_errors.h"
#include "commands.h"
#include "mapping_options.h"
#include "progress_bar.h"

namespace blobtex::cli {

namespace {

struct MeshOptions {
    std::string scene, output = "blobtex.glb", stats;
    double cell = 0;
    int resolution = 256;
    int textureSize = AutoTextureSize;
    int threads = 0;
    MappingFlags mapping;
    bool quiet = false;
    bool sharp = false;
};

nlohmann::ordered_json StatsJson(const MeshStats& stats) {
    nlohmann::ordered_json j;
    for (const StatField& f : FieldsOf(stats))
        std::visit([&](const auto& v) { j[f.name] = v; }, f.value);
    return j;
}

void Run(const MeshOptions& opt) {
    CheckOutputs({{"-o", opt.output}, {"--stats", opt.stats}});
    CheckMeshPath(opt.output);
    const Scene scene = LoadSceneArgument(opt.scene);
    MeshSettings settings;
    settings.cell = opt.cell;
    settings.resolution = opt.resolution;
    settings.textureSize = opt.textureSize;
    settings.threads = opt.threads;
    settings.sharp = opt.sharp;
    settings.mapping = opt.mapping.ModeFor(scene);
    settings.trajectory = opt.mapping.trajectory;
    settings.auxiliaryWeight = opt.mapping.auxiliaryWeight;
    std::unique_ptr<ProgressBar> bar;
    if (!opt.quiet && isatty(STDERR_FILENO)) {
        bar = std::make_unique<ProgressBar>();
        settings.progress = [&bar](double f) { bar->Update(f); };
    }
    MeshResult result = BuildMesh(scene, settings);
    bar.reset();
    if (!opt.quiet && !result.stats.atlasNote.empty())
        std::fprintf(stderr, "blobtex: no atlas: %s\n", result.stats.atlasNote.c_str());
    WriteMesh(opt.output, std::move(result.mesh));
    if (!opt.stats.empty()) {
        nlohmann::ordered_json j = StatsJson(result.stats);
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        j["peak_resident_mb"] = static_cast<double>(usage.ru_maxrss) / 1024;
        WriteFileAtomically(opt.stats, j.dump(2) + "\n");
    }
    if (!opt.quiet)
        std::fprintf(stderr,
                     "blobtex: wrote %s: %llu vertices, %llu triangles, cell %.4g, atlas %d², "
                     "%.2f s\n",
                     opt.output.c_str(), static_cast<unsigned long long>(result.stats.vertices),
                     static_cast<unsigned long long>(result.stats.triangles), result.stats.cell,
                     result.stats.atlasSize, result.stats.secondsTotal);
}

}  // namespace

void RegisterMesh(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "mesh", "Polygonize a scene's surface to a mesh with its blended colours and texture");
    auto opt = std::make_shared<MeshOptions>();
    cmd->add_option("scene", opt->scene,
                    "Scene file or built-in example; default: the default example")
        ->check(NonEmpty("a scene file or example name"));
    cmd->add_option("-o,--output", opt->output,
                    std::string("Output mesh: ") + MeshExtensions + " (by extension)")
        ->capture_default_str();
    auto* cell = cmd->add_option("--cell", opt->cell,
                                 "Lattice cell in scene units (overrides "
                                 "--resolution)")
                     ->check(CLI::PositiveNumber);
    cmd->add_option("--resolution", opt->resolution, "Cells across the surface's largest extent")
        ->check(CLI::Range(1, MaxCellsAcross))
        ->capture_default_str()
        ->excludes(cell);
    cmd->add_option("--texture-size", opt->textureSize,
                    "Side of the baked colour atlas in texels; 0: none (vertex colours only); "
                    "default: 1024, or up to 4096 when the faces need tiles of 4×4 texels")
        ->check(CLI::Range(0, 16384));
    cmd->add_option("--threads", opt->threads, "Worker threads (0: all cores)")
        ->check(CLI::Range(0, 1024));
    cmd->add_flag("--sharp", opt->sharp,
                  "Place the vertices of cells that hold a crease (CSG edges) on it, by the "
                  "QEF of their cell's exact crossings and normals, as dual contouring does");
    AddMappingOptions(cmd, opt->mapping);
    cmd->add_option("--stats", opt->stats, "Write mesh statistics as JSON to FILE");
    cmd->add_flag("-q,--quiet", opt->quiet, "No progress bar and no summary line");
    cmd->callback([opt] { Run(*opt); });
}

}  // namespace blobtex::cli
