#include "blobtex/plot/panels.h"

#include <gtest/gtest.h>

namespace blobtex {
namespace {

Image Filled(int w, int h, float v) { return {w, h, std::vector<float>(3 * w * h, v)}; }

TEST(Panels, LayoutIsPanelsAndGapsWithCaptionsBelow) {
    const Image out =
        ComposePanels({{Filled(10, 20, 0.5f), "A"}, {Filled(30, 8, 0.25f), "BB"}}, Vec3(1), 4, 1);
    EXPECT_EQ(out.width, 4 + 10 + 4 + 30 + 4);
    EXPECT_EQ(out.height, 4 + 20 + 11 + 4);  // the caption strip is (7 + 4) × scale
    const auto at = [&](int x, int y) { return out.rgb[3 * (y * out.width + x)]; };
    EXPECT_EQ(at(4, 4), 0.5f);       // the first panel's top-left
    EXPECT_EQ(at(18, 4), 0.25f);     // the second's
    EXPECT_EQ(at(18, 4 + 8), 1.0f);  // below the shorter panel: background
    EXPECT_EQ(at(0, 0), 1.0f);
    int ink = 0;  // the captions are drawn in dark ink
    for (size_t i = 0; i < out.rgb.size(); i += 3) ink += out.rgb[i] < 0.1f;
    EXPECT_GT(ink, 10);
}

TEST(Panels, TextWidthAndUnknownCharacters) {
    EXPECT_EQ(TextWidth("", 2), 0);
    EXPECT_EQ(TextWidth("AB", 1), 11);  // 5 + 1 + 5
    Image img = Filled(40, 10, 1);
    EXPECT_EQ(DrawText(img, "a~b", 0, 0, 1, Vec3(0)), TextWidth("a~b", 1));  // '~' is blank
    int ink = 0;
    for (size_t i = 0; i < img.rgb.size(); i += 3) ink += img.rgb[i] == 0;
    EXPECT_GT(ink, 20);
}

}  // namespace
}  // namespace blobtex
