// `blobtex figure fig7|fig8|fig9 [-o FILE]`: a figure of the paper remade. Figure 7: its model
// under zonenschein-global (a), zonenschein-per-primitive (b), the paper's field mapping (c) and
// direct projection, side by side, and (when `povray` is on PATH) POV-Ray 3.7's blob of the
// same model with one image map per component, which POV-Ray blends by field weight. Figures 8
// and 9 (the coffee cup, the seashell): their built-in example rendered.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "blobtex/io/embedded_files.h"
#include "blobtex/io/examples.h"
#include "blobtex/io/image.h"
#include "blobtex/io/image_output.h"
#include "blobtex/io/povray_export.h"
#include "blobtex/plot/panels.h"
#include "blobtex/render/renderer.h"
#include "cli_errors.h"
#include "commands.h"

namespace blobtex::cli {

namespace {

struct FigureOptions {
    std::string name = "fig7", output;  // output: NAME.png
    int width = 0, height = 0, spp = 0, threads = 0;
    bool noPovray = false, quiet = false;
};

// POV-Ray's render of the scene with the scene's textures as per-component image maps, or
// nothing (with a note on stderr) when it cannot run.
std::optional<Image> PovRayPanel(const Scene& scene, int width, int height) {
    if (std::system("command -v povray >/dev/null 2>&1") != 0) {
        std::fprintf(stderr, "blobtex: povray not on PATH: the POV-Ray panel is left out\n");
        return std::nullopt;
    }
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("blobtex-figure-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    std::map<std::string, std::string> images;
    for (const auto& [name, texture] : scene.textures) {
        if (texture.kind != TextureKind::File) continue;
        std::string path = texture.file;
        if (path.rfind("builtin:", 0) == 0) {  // write the built-in file out for POV-Ray
            const auto bytes = EmbeddedFile(path.substr(8));
            if (!bytes) continue;
            path = (dir / path.substr(8)).string();
            std::ofstream(path, std::ios::binary)
                .write(bytes->data(), static_cast<std::streamsize>(bytes->size()));
        }
        images[name] = path;
    }
    const std::string pov = (dir / "scene.pov").string(), png = (dir / "povray.png").string(),
                      log = (dir / "povray.log").string();
    std::ofstream(pov) << ExportPovRay(scene, width, height, &images);
    const std::string command = "povray +I" + pov + " +O" + png + " +W" + std::to_string(width) +
                                " +H" + std::to_string(height) + " -D +A0.1 +R3 >" + log + " 2>&1";
    std::optional<Image> out;
    if (std::system(command.c_str()) == 0) out = DecodeImageFile(png);
    if (!out)
        std::fprintf(stderr, "blobtex: povray failed (see %s)\n", log.c_str());
    else
        std::filesystem::remove_all(dir);
    return out;
}

RenderSettings SettingsFor(const Scene& scene, const FigureOptions& opt) {
    RenderSettings base;
    base.width = opt.width > 0 ? opt.width : scene.image.width;
    base.height = opt.height > 0 ? opt.height : scene.image.height;
    base.spp = opt.spp > 0 ? opt.spp : scene.image.spp;
    base.threads = opt.threads;
    base.mapping = scene.mapping.value_or(MappingMode::Field);
    return base;
}

// Figures 8 and 9: one render of the example.
void RunModel(const FigureOptions& opt, const std::string& output) {
    const auto start = std::chrono::steady_clock::now();
    const Scene scene = LoadExample(opt.name);
    const RenderSettings settings = SettingsFor(scene, opt);
    const RenderResult r = Render(scene, settings);
    WriteImage(output, r.width, r.height, r.rgb);
    if (!opt.quiet)
        std::fprintf(
            stderr, "blobtex: wrote %s: %d×%d, %d spp, %.2f s\n", output.c_str(), r.width, r.height,
            settings.spp,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

void Run(const FigureOptions& opt) {
    const std::string output = opt.output.empty() ? opt.name + ".png" : opt.output;
    CheckOutputs({{"-o", output}});
    if (opt.name == "fig8" || opt.name == "fig9") return RunModel(opt, output);
    const auto start = std::chrono::steady_clock::now();
    if (opt.name != "fig7")
        throw Error("unknown figure '" + opt.name + "'; expected fig7, fig8 or fig9");
    const Scene scene = LoadExample("fig7a");  // the model, its texture and the cylinder
    const RenderSettings base = SettingsFor(scene, opt);
    const std::pair<MappingMode, const char*> panels[] = {
        {MappingMode::ZonenscheinGlobal, "(a) zonenschein-global"},
        {MappingMode::ZonenscheinPerPrimitive, "(b) zonenschein-per-primitive"},
        {MappingMode::Field, "(c) field (this paper)"},
        {MappingMode::Direct, "direct"},
    };
    std::vector<Panel> figure;
    for (const auto& [mode, caption] : panels) {
        RenderSettings s = base;
        s.mapping = mode;
        RenderResult r = Render(scene, s);
        figure.push_back({Image{r.width, r.height, std::move(r.rgb)}, caption});
    }
    if (!opt.noPovray)
        if (std::optional<Image> pov = PovRayPanel(scene, base.width, base.height))
            figure.push_back({std::move(*pov), "POV-Ray blob, image maps"});
    const Image out = ComposePanels(figure, Vec3(1), 12, std::max(2, base.width / 160));
    WriteImage(output, out.width, out.height, out.rgb);
    if (!opt.quiet)
        std::fprintf(
            stderr, "blobtex: wrote %s: %d×%d, %zu panels, %d spp, %.2f s\n", output.c_str(),
            out.width, out.height, figure.size(), base.spp,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace

void RegisterFigure(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "figure",
        "Remake a figure of the paper: fig7 (Figure 7: the mappings side by side), fig8 (the "
        "coffee cup) or fig9 (the seashell)");
    auto opt = std::make_shared<FigureOptions>();
    cmd->add_option("name", opt->name, "The figure: fig7, fig8 or fig9")->capture_default_str();
    cmd->add_option("-o,--output", opt->output, "Output image (.png or .exr); default: NAME.png");
    cmd->add_option("--width", opt->width, "Panel width (default: the scene's)")
        ->check(CLI::Range(8, 4096));
    cmd->add_option("--height", opt->height, "Panel height (default: the scene's)")
        ->check(CLI::Range(8, 4096));
    cmd->add_option("--spp", opt->spp, "Samples per pixel (default: the scene's)")
        ->check(CLI::Range(1, 256));
    cmd->add_option("--threads", opt->threads, "Worker threads (0: all cores)")
        ->check(CLI::Range(0, 1024));
    cmd->add_flag("--no-povray", opt->noPovray, "Leave out the POV-Ray panel");
    cmd->add_flag("-q,--quiet", opt->quiet, "No summary line");
    cmd->callback([opt] { Run(*opt); });
}

}  // namespace blobtex::cli
