// The gallery's scene files (examples/scenes/): each parses and renders a small
// image with finite pixels, identical on one thread and on four.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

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

}  // namespace
}  // namespace blobtex
