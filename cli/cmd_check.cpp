// `blobtex check [SCENE]`: validate a scene and print a short summary.
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "blobtex/io/examples.h"
#include "blobtex/render/framing.h"
#include "cli_errors.h"
#include "commands.h"

namespace blobtex::cli {

namespace {

std::string Counts(const std::map<std::string, int>& counts) {
    std::string s;
    for (const auto& [kind, n] : counts)
        s += (s.empty() ? "" : ", ") + kind + " " + std::to_string(n);
    return s;
}

std::string Describe(const AuxiliarySurface& g) {
    char buf[256];
    if (g.kind == AuxiliarySurface::Kind::Cylinder)
        std::snprintf(buf, sizeof buf, "cylinder [%g, %g, %g] .. [%g, %g, %g], radius %g", g.from.x,
                      g.from.y, g.from.z, g.to.x, g.to.y, g.to.z, g.radius);
    else
        std::snprintf(buf, sizeof buf, "sphere [%g, %g, %g], radius %g", g.center.x, g.center.y,
                      g.center.z, g.radius);
    return buf;
}

void PrintSummary(const Scene& scene) {
    std::map<std::string, int> prims, nodes;
    int depth = 0, nodeCount = 0;
    std::function<void(const Node&, int)> walk = [&](const Node& n, int d) {
        ++nodeCount;
        ++nodes[n.Kind()];
        depth = std::max(depth, d);
        n.ForEachChild([&](const Node& c) { walk(c, d + 1); });
    };
    walk(*scene.model, 1);
    for (const Primitive* p : scene.primitives) ++prims[p->Kind()];
    // Textured: by their own texture or by their region's.
    std::set<const Primitive*> textured;
    for (const Primitive* p : scene.primitives)
        if (!p->GetAttributes().texture.empty()) textured.insert(p);
    for (const MappingRegion& r : scene.regions)
        if (!r.texture.empty() && r.mode != MappingMode::None)
            textured.insert(r.primitives.begin(), r.primitives.end());

    std::ostringstream box;
    box << scene.model->SupportBox();
    std::printf("scene: %s\n", scene.source.c_str());
    std::printf("primitives: %zu (%s), %zu textured\n", scene.primitives.size(),
                Counts(prims).c_str(), textured.size());
    std::printf("nodes: %d (%s), depth %d\n", nodeCount, Counts(nodes).c_str(), depth);
    std::printf("support bounds: %s\n", box.str().c_str());
    const SurfaceBounds surface = FindSurfaceBounds(CompiledField(*scene.model, scene.iso));
    std::ostringstream surfaceBox;
    surfaceBox << surface.box;
    if (surface.box.IsEmpty())
        std::printf(
            "surface bounds: none (no sample reaches iso %g: the surface is empty or "
            "thinner than the grid)\n",
            scene.iso);
    else
        std::printf("surface bounds: %s (from a grid of step %g, grown by one step)\n",
                    surfaceBox.str().c_str(), surface.spacing);
    if (scene.camera.autoFrame) std::printf("camera: auto (frames the surface bounds)\n");
    std::printf("iso: %g\n", scene.iso);
    std::printf("image: %dx%d, %d spp; %zu light(s)\n", scene.image.width, scene.image.height,
                scene.image.spp, scene.lights.size());
    if (const auto& sky = scene.sky) {
        if (sky->image)
            std::printf("sky: %s (%dx%d), strength %g\n", sky->file.c_str(), sky->image->width,
                        sky->image->height, sky->strength);
        else
            std::printf("sky: gradient, strength %g\n", sky->strength);
    }
    if (const auto& ground = scene.ground)
        std::printf("ground: y = %g%s%s\n", ground->height,
                    ground->texture.empty() ? "" : ", texture ", ground->texture.c_str());
    std::string tex;
    for (const auto& [name, t] : scene.textures) {
        tex += (tex.empty() ? "" : ", ") + name + " (";
        switch (t.kind) {
            case TextureKind::File:
                tex += "file " + std::to_string(t.image->width) + "x" +
                       std::to_string(t.image->height);
                break;
            case TextureKind::Checker:
                tex += "checker " + std::to_string(t.cellsU) + "x" + std::to_string(t.cellsV);
                break;
            case TextureKind::Uv:
                tex += "uv";
                break;
            case TextureKind::Stripes: {
                std::ostringstream d;
                d << "stripes " << t.count << " along " << (t.axis == 0 ? "u" : "v");
                tex += d.str();
                break;
            }
            case TextureKind::Noise: {
                std::ostringstream d;
                d << "noise scale " << t.scale << (t.objectSpace ? " in object space" : "");
                tex += d.str();
                break;
            }
        }
        tex += ")";
    }
    std::printf("textures: %zu%s%s\n", scene.textures.size(), tex.empty() ? "" : ": ", tex.c_str());
    std::printf("mapping: %s%s\n", MappingModeName(scene.mapping.value_or(MappingMode::Field)),
                scene.mapping ? "" : " (default)");
    if (const auto& g = scene.auxiliary.surface)
        std::printf("auxiliary: %s%s%s\n", Describe(*g).c_str(),
                    scene.auxiliary.texture.empty() ? "" : ", texture ",
                    scene.auxiliary.texture.c_str());
    if (!scene.regions.empty()) {
        std::printf("regions: %zu\n", scene.regions.size());
        for (const MappingRegion& r : scene.regions) {
            std::printf("  %s (%s): %s, %zu primitive(s)", r.name.c_str(), r.node->Kind().c_str(),
                        r.mode ? MappingModeName(*r.mode) : "the scene's mapping",
                        r.primitives.size());
            if (r.surface) std::printf(", auxiliary %s", Describe(*r.surface).c_str());
            if (r.mode == MappingMode::ZonenscheinGlobal && !r.surface)
                std::printf(", auxiliary fitted to the subtree");
            if (!r.texture.empty()) std::printf(", texture %s", r.texture.c_str());
            std::printf("\n");
        }
    }
    std::printf("ok\n");
}

}  // namespace

void RegisterCheck(CLI::App& app) {
    auto* cmd = app.add_subcommand("check", "Validate a scene and print a summary");
    auto scene = std::make_shared<std::string>();
    cmd->add_option(
           "scene", *scene,
           "Scene file (YAML or JSON), or a built-in example name; default: the default example")
        ->check(NonEmpty("a scene file or example name"));
    cmd->callback([scene] { PrintSummary(LoadSceneArgument(*scene)); });
}

}  // namespace blobtex::cli
