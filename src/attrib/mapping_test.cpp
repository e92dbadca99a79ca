#include "blobtex/attrib/mapping.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/attrib/texture.h"
#include "blobtex/io/scene.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

Scene One(const std::string& primitive) {
    return ParseScene("model: {" + primitive + "}", "<test>", ".");
}

double WrappedDifference(double a, double b) {
    const double d = std::abs(a - b);
    return std::min(d, 1 - d);
}

TEST(PointMapping, ClosedForms) {
    const Scene s = One("point: {center: [1, 2, 3], radius: 2}");
    const auto m = MakeParametrization(*s.primitives[0], s.iso);
    const Vec3 c(1, 2, 3);
    EXPECT_NEAR(m->Map(c + Vec3(0, -1, 0)).v, 0, 1e-12);  // the -y pole
    EXPECT_NEAR(m->Map(c + Vec3(0, 1, 0)).v, 1, 1e-12);
    EXPECT_NEAR(m->Map(c + Vec3(1, 0, 0)).u, 0, 1e-12);
    EXPECT_NEAR(m->Map(c + Vec3(1, 0, 0)).v, 0.5, 1e-12);
    EXPECT_NEAR(m->Map(c + Vec3(0, 0, 1)).u, 0.25, 1e-12);
    EXPECT_NEAR(m->Map(c + Vec3(-1, 0, -1e-9)).u, 0.5, 1e-9);
    // Radial projection invariance.
    EXPECT_NEAR(m->Map(c + Vec3(0.3, 0.4, 0.5)).u, m->Map(c + 3.0 * Vec3(0.3, 0.4, 0.5)).u, 1e-15);
}

TEST(LineMapping, Equations4And5WithTheCorrectedD) {
    // l = 4, R = 2: surface radius r = 1, d = (π/2)/(4 + π).
    const Scene s = One("line: {from: [0, 0, 0], to: [0, 4, 0], radius: 2}");
    const auto m = MakeParametrization(*s.primitives[0], s.iso);
    const double d = (Pi / 2) / (4 + Pi);
    EXPECT_NEAR(m->Map({0, -1, 0}).v, 0, 1e-12);     // bottom pole
    EXPECT_NEAR(m->Map({1, 0, 0}).v, d, 1e-12);      // bottom rim
    EXPECT_NEAR(m->Map({1, 2, 0}).v, 0.5, 1e-12);    // middle
    EXPECT_NEAR(m->Map({1, 4, 0}).v, 1 - d, 1e-12);  // top rim
    EXPECT_NEAR(m->Map({0, 5, 0}).v, 1, 1e-12);      // top pole
    EXPECT_NEAR(m->Map({1, 2, 0}).u, 0, 1e-12);      // the seam (+x)
    EXPECT_NEAR(m->Map({0, 2, 1}).u, 0.25, 1e-12);   // z = x × y
}

TEST(LineMapping, VIsContinuousWithUniformRateAcrossTheCapSeams) {
    // Along the surface meridian (arc length s from the bottom pole), v = s / (l + πr).
    const Scene s = One("line: {from: [0, 0, 0], to: [0, 3, 0], radius: 1.6}");
    const auto m = MakeParametrization(*s.primitives[0], s.iso);
    const double l = 3, r = 0.8, total = l + Pi * r;
    for (int i = 0; i <= 400; ++i) {
        const double arc = total * i / 400;
        Vec3 p;
        if (arc < Pi / 2 * r) {
            const double phi = arc / r;
            p = {r * std::sin(phi), -r * std::cos(phi), 0};
        } else if (arc < Pi / 2 * r + l) {
            p = {r, arc - Pi / 2 * r, 0};
        } else {
            const double phi = (arc - Pi / 2 * r - l) / r;
            p = {r * std::cos(phi), l + r * std::sin(phi), 0};
        }
        EXPECT_NEAR(m->Map(p).v, arc / total, 1e-12) << arc;
    }
}

TEST(ConeMapping, Equation6AndTheArcLengthVariant) {
    // R from 2 to 1: surface radii 1 and 0.5; l = 2.
    const std::string cone = "cone: {from: [0, 0, 0], to: [0, 2, 0], radius_from: 2, radius_to: 1";
    const Scene paper = One(cone + "}"), arc = One(cone + ", arc_length: true}");
    const auto mp = MakeParametrization(*paper.primitives[0], 0.5);
    const auto ma = MakeParametrization(*arc.primitives[0], 0.5);
    const double d1 = (Pi / 2 * 1) / (2 + Pi * 1), d2 = (Pi / 2 * 0.5) / (2 + Pi * 0.5);
    EXPECT_NEAR(mp->Map({1, 0, 0}).v, d1, 1e-12);
    EXPECT_NEAR(mp->Map({0.5, 2, 0}).v, 1 - d2, 1e-12);
    EXPECT_NEAR(mp->Map({0, -1, 0}).v, 0, 1e-12);
    EXPECT_NEAR(mp->Map({0, 2.5, 0}).v, 1, 1e-12);
    const double meridian = 2 + Pi * 0.75;
    EXPECT_NEAR(ma->Map({1, 0, 0}).v, (Pi / 2) / meridian, 1e-12);
    EXPECT_NEAR(ma->Map({0.5, 2, 0}).v, 1 - (Pi / 4) / meridian, 1e-12);
    // Continuity at the seams: just inside and just outside the slab.
    for (const auto* m : {&mp, &ma}) {
        EXPECT_NEAR((*m)->Map({1, -1e-9, 0}).v, (*m)->Map({1, 1e-9, 0}).v, 1e-8);
        EXPECT_NEAR((*m)->Map({0.5, 2 - 1e-9, 0}).v, (*m)->Map({0.5, 2 + 1e-9, 0}).v, 1e-8);
    }
}

TEST(CircleMapping, TorusAngles) {
    const Scene s =
        One("circle: {center: [0, 0, 0], normal: [0, 1, 0], circle_radius: 2, radius: 1}");
    const auto m = MakeParametrization(*s.primitives[0], s.iso);
    EXPECT_NEAR(m->Map({2.5, 0, 0}).v, 0, 1e-12);      // outer equator
    EXPECT_NEAR(m->Map({2, 0.5, 0}).v, 0.25, 1e-12);   // top
    EXPECT_NEAR(m->Map({1.5, 0, 0}).v, 0.5, 1e-12);    // inner equator
    EXPECT_NEAR(m->Map({2, -0.5, 0}).v, 0.75, 1e-12);  // bottom
    EXPECT_NEAR(m->Map({2.5, 0, 0}).u, 0, 1e-12);      // the seam
    EXPECT_NEAR(m->Map({0, 0, 2.5}).u, 0.25, 1e-12);
}

TEST(PolylineMapping, UIsContinuousAcrossJoints) {
    const Scene s =
        One("polyline: {points: [[0, 0, 0], [1, 0, 0], [1.5, 1, 0.5], [1, 2, 1.5]], radius: 1}");
    const auto m = MakeParametrization(*s.primitives[0], s.iso);
    const uint64_t seed = 5;
    test::Rng rng(seed);
    const std::vector<Vec3> joints = {{1, 0, 0}, {1.5, 1, 0.5}};
    for (const Vec3& j : joints) {
        for (int trial = 0; trial < 3000; ++trial) {
            // Pairs 0.01 apart around the joint, at the surface distance 0.5: many straddle the
            // faces where the closest segment changes.
            // Where a pair differs, bisect towards the larger change: at a jump the difference
            // stays; where u is only steep it vanishes with the separation.
            Vec3 a = j + 0.5 * rng.UnitVector();
            Vec3 b = a + 0.01 * rng.UnitVector();
            // (v follows the closest point's arc length, which jumps on the inner side of a
            // bend: only u is promised continuous there.)
            auto gap = [&](const Vec3& x, const Vec3& y) {
                return WrappedDifference(m->Map(x).u, m->Map(y).u);
            };
            for (int k = 0; k < 24; ++k) {
                const Vec3 mid = 0.5 * (a + b);
                (gap(a, mid) > gap(mid, b) ? b : a) = mid;
            }
            ASSERT_LT(gap(a, b), 1e-4) << "seed " << seed << " trial " << trial << " near " << a;
        }
    }
}

TEST(LineMapping, RotationAboutTheAxisShiftsUOnly) {
    const Scene s = One("line: {from: [0, 0, 0], to: [0, 2, 0], radius: 1}");
    const auto m = MakeParametrization(*s.primitives[0], s.iso);
    for (double y : {-0.3, 0.7, 2.2}) {
        const Uv base = m->Map({0.5, y, 0});
        for (double a : {0.3, 1.7, 4.0}) {
            const Uv turned = m->Map({0.5 * std::cos(a), y, 0.5 * std::sin(a)});
            EXPECT_NEAR(WrappedDifference(turned.u, std::fmod(base.u + a / (2 * Pi), 1.0)), 0,
                        1e-12);
            EXPECT_NEAR(turned.v, base.v, 1e-12);
        }
        // Mirror symmetry z → -z: u → 1 - u.
        const Uv mirrored = m->Map({0.5 * std::cos(1.0), y, -0.5 * std::sin(1.0)});
        EXPECT_NEAR(WrappedDifference(mirrored.u,
                                      1 - m->Map({0.5 * std::cos(1.0), y, 0.5 * std::sin(1.0)}).u),
                    0, 1e-12);
    }
}

TEST(Texture, CheckerUvAndBilinearImage) {
    TextureSpec checker;
    checker.kind = TextureKind::Checker;
    checker.cellsU = 4;
    checker.cellsV = 2;
    EXPECT_EQ(SampleTexture(checker, {0.1, 0.1}), checker.colors[0]);
    EXPECT_EQ(SampleTexture(checker, {0.3, 0.1}), checker.colors[1]);
    EXPECT_EQ(SampleTexture(checker, {0.3, 0.6}), checker.colors[0]);
    TextureSpec uv;
    EXPECT_EQ(SampleTexture(uv, {0.25, 0.75}), Vec3(0.25, 0.75, 0));
    auto img = std::make_shared<Image>();
    img->width = 2;
    img->height = 1;
    img->rgb = {1, 0, 0, 0, 0, 1};
    TextureSpec file;
    file.kind = TextureKind::File;
    file.image = img;
    EXPECT_NEAR(glm::length(SampleTexture(file, {0.25, 0.5}) - Vec3(1, 0, 0)), 0,
                1e-12);  // texel centre
    EXPECT_NEAR(glm::length(SampleTexture(file, {0.5, 0.5}) - Vec3(0.5, 0, 0.5)), 0, 1e-12);
    EXPECT_NEAR(glm::length(SampleTexture(file, {0.0, 0.5}) - Vec3(0.5, 0, 0.5)), 0,
                1e-12);  // wraps in u
    EXPECT_NEAR(glm::length(SampleTexture(file, {1.25, 0.5}) - Vec3(1, 0, 0)), 0, 1e-12);
}

}  // namespace
}  // namespace blobtex
