// A blend's `width` narrows or widens the blend while every lone primitive's surface stays
// where it was: checked on the field itself against the closed form of the soft kernel.
#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/blobtree/compiled_field.h"
#include "blobtex/io/scene.h"

namespace blobtex {
namespace {

double FieldAt(const Scene& s, const Vec3& p) { return CompiledField(*s.model, s.iso).Value(p); }

std::string Blend(const std::string& width, const std::string& children) {
    return "model: {blend: {" + width + "children: [" + children + "]}}\n";
}

TEST(BlendWidth, LoneSurfacesStayWhereTheyWere) {
    // A point of support 2 has its surface at r = 1; a cone's at half its radii; both stay.
    for (const char* w : {"width: 0.25, ", "width: 0.5, ", "width: 2, ", "width: 6, "}) {
        const Scene s = ParseScene(
            Blend(w,
                  "{point: {center: [0, 0, 0], radius: 2}}, {cone: {from: [20, 0, 0], to: "
                  "[20, 4, 0], radius_from: 2, radius_to: 1}}"),
            "<t>", ".");
        EXPECT_NEAR(FieldAt(s, Vec3(1, 0, 0)), 0.5, 1e-12) << w;
        EXPECT_NEAR(FieldAt(s, Vec3(0, -0.6, 0.8)), 0.5, 1e-12) << w;
        EXPECT_NEAR(FieldAt(s, Vec3(21, 0, 0)), 0.5, 1e-12) << w;    // cone, at `from`
        EXPECT_NEAR(FieldAt(s, Vec3(20.5, 4, 0)), 0.5, 1e-12) << w;  // cone, at `to`
        EXPECT_GT(FieldAt(s, Vec3(0.99, 0, 0)), 0.5) << w;
        EXPECT_LT(FieldAt(s, Vec3(1.01, 0, 0)), 0.5) << w;
    }
}

TEST(BlendWidth, ReachScalesByWidthAboutTheSurface) {
    // The support's edge moves from R = 2 to r_s + W (R − r_s) = 1 + W.
    for (double w : {0.25, 0.5, 2.0}) {
        const Scene s = ParseScene(
            Blend("width: " + std::to_string(w) + ", ", "{point: {center: [0, 0, 0], radius: 2}}"),
            "<t>", ".");
        EXPECT_GT(FieldAt(s, Vec3(1 + w - 1e-3, 0, 0)), 0) << w;
        EXPECT_EQ(FieldAt(s, Vec3(1 + w + 1e-9, 0, 0)), 0) << w;
    }
}

TEST(BlendWidth, TwoBallsThatFuseAtWidthOneStaySeparateWhenNarrowed) {
    // Equal points of support R = 2 at distance 2.4 = 1.2 R: the plain blend bridges them
    // (bridge distance 1.33 R), a width of 0.25 does not (1.07 R).
    const std::string balls =
        "{point: {center: [-1.2, 0, 0], radius: 2}}, {point: {center: [1.2, 0, 0], radius: 2}}";
    const Scene plain = ParseScene(Blend("", balls), "<t>", ".");
    const Scene one = ParseScene(Blend("width: 1, ", balls), "<t>", ".");
    const Scene narrow = ParseScene(Blend("width: 0.25, ", balls), "<t>", ".");
    EXPECT_GT(FieldAt(plain, Vec3(0)), 0.5);
    EXPECT_EQ(FieldAt(one, Vec3(0)), FieldAt(plain, Vec3(0)));
    EXPECT_LT(FieldAt(narrow, Vec3(0)), 0.5);
    // The bridge distances of the docs, by the closed form: at d_bridge the midpoint is at T.
    const auto midpoint = [&](double width, double d) {
        const Scene s = ParseScene(Blend("width: " + std::to_string(width) + ", ",
                                         "{point: {center: [" + std::to_string(-d / 2) +
                                             ", 0, 0], radius: 1}}, {point: {center: [" +
                                             std::to_string(d / 2) + ", 0, 0], radius: 1}}"),
                                   "<t>", ".");
        return FieldAt(s, Vec3(0));
    };
    EXPECT_NEAR(midpoint(1, 1.32995), 0.5, 1e-4);
    EXPECT_NEAR(midpoint(0.25, 1.07338), 0.5, 1e-4);
    EXPECT_NEAR(midpoint(2, 1.73800), 0.5, 1e-4);
}

}  // namespace
}  // namespace blobtex
