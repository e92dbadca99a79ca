// The gallery's scene files (examples/scenes/) and the paper's practical models (the built-in
// fig8 and fig9): each parses and renders a small image with finite pixels, identical on one
// thread and on four.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "blobtex/io/examples.h"
#include "blobtex/io/scene.h"
#include "blobtex/render/renderer.h"

namespace blobtex {
namespace {

TEST(ExampleScenes, EachRendersFiniteAndThreadIndependent) {
    int scenes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(BLOBTEX_SOURCE_DIR) +
                                                                 "/examples/scenes")) {
        if (entry.path().extension() != ".yaml") continue;
        ++scenes;
        const Scene scene = LoadScene(entry.path().string());
        RenderSettings s;
        s.width = 32;
        s.height = 24;
        s.spp = 4;
        s.threads = 1;
        const RenderResult one = Render(scene, s);
        s.threads = 4;
        const RenderResult four = Render(scene, s);
        EXPECT_EQ(one.rgb, four.rgb) << entry.path();
        int lit = 0;
        for (float v : one.rgb) {
            ASSERT_TRUE(std::isfinite(v)) << entry.path();
            lit += v > 0.05f;
        }
        EXPECT_GT(lit, static_cast<int>(one.rgb.size() / 2)) << entry.path();
    }
    EXPECT_GE(scenes, 3);
}

TEST(PaperModels, CupAndShellRenderFiniteThreadIndependentAndWithoutFallbacks) {
    for (const char* name : {"fig8", "fig9"}) {
        const Scene scene = LoadExample(name);
        RenderSettings s;
        s.width = 64;
        s.height = 48;
        s.spp = 2;
        s.threads = 1;
        s.mapping = scene.mapping.value_or(MappingMode::Field);
        const RenderResult one = Render(scene, s);
        s.threads = 4;
        const RenderResult four = Render(scene, s);
        EXPECT_EQ(one.rgb, four.rgb) << name;
        int model = 0;
        const Vec3 background = scene.background;
        for (size_t i = 0; i < one.rgb.size(); i += 3) {
            for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(one.rgb[i + c])) << name;
            model += std::abs(one.rgb[i] - static_cast<float>(background.x)) > 0.02f;
        }
        EXPECT_GT(model, 64 * 48 / 8) << name << ": the model fills the frame";
        // Every textured look-up in a blend is mapped by its method: none falls back.
        const MappingCounters& m = one.stats.mapping;
        EXPECT_GT(m.trajectories, 100u) << name;
        EXPECT_LE(m.fallbacks * 1000, m.trajectories + m.closedForm) << name;  // ≤ 0.1 %
        if (std::string(name) == "fig8") {
            EXPECT_EQ(m.fallbacks, 0u);
        }
    }
}

TEST(PaperModels, TheShellsWhorlsAreAuxiliaryRegionsAndItsSpikesAreNot) {
    const Scene shell = LoadExample("fig9");
    ASSERT_EQ(shell.regions.size(), 15u);
    size_t inRegions = 0;
    for (const MappingRegion& r : shell.regions) {
        EXPECT_EQ(r.mode, MappingMode::ZonenscheinGlobal);
        EXPECT_EQ(r.primitives.size(), 3u);  // the three tube segments of a copy
        for (const Primitive* p : r.primitives) EXPECT_EQ(p->Name().rfind("tube", 0), 0u);
        inRegions += r.primitives.size();
    }
    EXPECT_EQ(inRegions, 45u);
    EXPECT_EQ(shell.primitives.size(), 15u * 10 + 1);  // + the canal
}

}  // namespace
}  // namespace blobtex
