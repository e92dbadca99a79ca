// `blobtex probe SCENE [--points FILE] [--onto-surface]`: evaluate the model at points read
// as `x y z` lines and write one JSON object per line (README.md).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/blobtree/surface_projection.h"
#include "blobtex/io/examples.h"
#include "blobtex/query/point_report.h"
#include "cli_errors.h"
#include "commands.h"
#include "mapping_options.h"

namespace blobtex::cli {

namespace {

struct ProbeOptions {
    std::string scene;
    std::string points;  // empty: stdin
    bool ontoSurface = false;
    MappingFlags mapping;
};

nlohmann::ordered_json Json(const Vec3& v) {
    return nlohmann::ordered_json::array({v.x, v.y, v.z});
}

void Run(const ProbeOptions& opt) {
    if (!opt.points.empty()) CheckInputFile("--points", opt.points);
    const Scene scene = LoadSceneArgument(opt.scene);
    const CompiledField field(*scene.model, scene.iso);
    const TextureMapper mapper(*scene.model, scene.primitives, scene.textures, scene.iso,
                               opt.mapping.ModeFor(scene), opt.mapping.trajectory,
                               AuxiliaryMappingOf(scene, opt.mapping.auxiliaryWeight), &field);
    std::ifstream file;
    std::istream* in = &std::cin;
    const std::string inName = opt.points.empty() ? "<stdin>" : opt.points;
    if (!opt.points.empty()) {
        file.open(opt.points);
        if (!file) throw Error(FileLoc{opt.points}, "cannot open points file");
        in = &file;
    }
    double minRadius = std::numeric_limits<double>::infinity();
    for (const Primitive* p : scene.primitives)
        minRadius = std::min(minRadius, p->GetSkeleton().MinSupportRadius());

    std::string line;
    for (int lineNo = 1; std::getline(*in, line); ++lineNo) {
        const size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        std::istringstream ls(line);
        double x, y, z;
        std::string extra;
        if (!(ls >> x >> y >> z) || (ls >> extra) || !std::isfinite(x) || !std::isfinite(y) ||
            !std::isfinite(z))
            throw Error(FileLoc{inName, lineNo, static_cast<int>(first) + 1},
                        "expected three finite numbers 'x y z'");
        const Vec3 p(x, y, z);
        nlohmann::ordered_json out;
        if (opt.ontoSurface) {
            const SurfaceProjection proj =
                ProjectOntoSurface(*scene.model, scene.iso, p, 0.25 * minRadius);
            out = DescribePoint(field, mapper, proj.point.value_or(p));
            out["input"] = Json(p);
            if (!proj.point) out["error"] = proj.error;
        } else {
            out = DescribePoint(field, mapper, p);
        }
        std::printf("%s\n", out.dump().c_str());
        std::fflush(stdout);
    }
}

}  // namespace

void RegisterProbe(CLI::App& app) {
    auto* cmd = app.add_subcommand("probe",
                                   "Evaluate field, gradient and eq.-3 weights at points read as "
                                   "'x y z' lines; one JSON object per line");
    auto opt = std::make_shared<ProbeOptions>();
    cmd->add_option("scene", opt->scene, "Scene file or built-in example name")
        ->required()
        ->check(NonEmpty("a scene file or example name"));
    cmd->add_option("--points", opt->points, "Read points from FILE instead of stdin");
    AddMappingOptions(cmd, opt->mapping);
    cmd->add_flag("--onto-surface", opt->ontoSurface,
                  "First move each point along the gradient onto F = iso");
    cmd->callback([opt] { Run(*opt); });
}

}  // namespace blobtex::cli
