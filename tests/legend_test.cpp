// AOV images carry a legend strip: its size, each primitive's swatch in its false colour, and
// the depth range it states (the nearest depth of a lone sphere, by its closed form).
#include "blobtex/io/legend.h"

#include <gtest/gtest.h>
#include <stb_image.h>

#include "blobtex/io/image.h"
#include "blobtex/io/scene.h"
#include "blobtex/render/renderer.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

TEST(Legend, PrimitiveAovsNameEachPrimitiveBesideItsColour) {
    const std::string dir = test::TempDir();
    const std::string scene =
        test::WriteFile(dir, "two.yaml",
                        "model: {blend: [{point: {name: left, center: [-1, 0, 0], radius: 2}}, "
                        "{point: {name: right, center: [1, 0, 0], radius: 2}}]}\n");
    const std::string out = dir + "/p.png";
    const test::CommandResult r = test::RunBlobtex("render '" + scene + "' --aov primitive -o '" +
                                                   out + "' --width 200 --height 100 -q");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<LegendEntry> entries = {{"left", FalseColor(0)}, {"right", FalseColor(1)}};
    const int strip =
        LegendHeight(200, "primitive: the colour of the highest-weight primitive", entries);
    ASSERT_GT(strip, 0);
    int w, h, n;
    unsigned char* px = stbi_load(out.c_str(), &w, &h, &n, 3);
    ASSERT_NE(px, nullptr);
    EXPECT_EQ(w, 200);
    EXPECT_EQ(h, 100 + strip);
    // Each false colour appears as a swatch inside the strip.
    for (const LegendEntry& e : entries) {
        int found = 0;
        for (int y = 100; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const unsigned char* p = &px[3 * (y * w + x)];
                bool same = true;
                for (int k = 0; k < 3; ++k)
                    same &= std::abs(p[k] -
                                     static_cast<int>(std::lround(
                                         255 * LinearToSrgb(static_cast<float>(e.color[k]))))) <= 1;
                found += same;
            }
        EXPECT_GE(found, 64) << e.label;  // an 8 × 8 swatch at least
    }
    stbi_image_free(px);
    // Without the legend the image keeps its size.
    const test::CommandResult bare =
        test::RunBlobtex("render '" + scene + "' --aov primitive -o '" + out +
                         "' --width 200 --height 100 -q --no-legend");
    ASSERT_EQ(bare.exitCode, 0) << bare.err;
    px = stbi_load(out.c_str(), &w, &h, &n, 3);
    ASSERT_NE(px, nullptr);
    EXPECT_EQ(h, 100);
    stbi_image_free(px);
}

TEST(Legend, ManyPrimitivesAreCutShortAndLongCaptionsWrap) {
    std::vector<LegendEntry> many(500, {"point#123", Vec3(1, 0, 0)});
    const int cut = LegendHeight(640, "weights", many);
    many.resize(900);
    EXPECT_EQ(LegendHeight(640, "weights", many), cut);  // the same strip: 24 and "... N more"
    EXPECT_LT(cut, 400);
    const std::string longCaption(60, 'x');
    EXPECT_GT(LegendHeight(100, longCaption + " " + longCaption, {}), LegendHeight(100, "x", {}));
    EXPECT_EQ(LegendHeight(100, "", {}), 0);
}

TEST(Legend, TheDepthRangeStartsAtTheSpheresNearestPoint) {
    // A sphere of radius 1 seen from distance 6: the nearest depth is 5 (the centre pixel's ray),
    // not that of a silhouette pixel half covered.
    const Scene scene = ParseScene(
        "camera: {eye: [0, 0, 6], target: [0, 0, 0]}\nmodel: {point: {center: [0, 0, "
        "0], radius: 2}}\n",
        "<t>", ".");
    RenderSettings s;
    s.width = s.height = 64;
    s.spp = 4;
    s.aov = Aov::Depth;
    const RenderResult r = Render(scene, s);
    EXPECT_NEAR(r.aovLow, 5, 2e-3);
    EXPECT_GT(r.aovHigh, 5.5);
    EXPECT_LT(r.aovHigh, 6);
}

}  // namespace
}  // namespace blobtex
