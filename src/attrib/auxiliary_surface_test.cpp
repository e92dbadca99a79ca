#include "blobtex/attrib/auxiliary_surface.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/blobtree/compiled_field.h"
#include "blobtex/io/examples.h"
#include "blobtex/io/scene.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

TEST(AuxiliarySurface, CylinderSideAndCapsInClosedForm) {
    // Axis along +y from (0, -1, 0) to (0, 3, 0), radius 2; seam +x.
    const auto g = AuxiliarySurface::Cylinder(Vec3(0, -1, 0), Vec3(0, 3, 0), 2);
    EXPECT_DOUBLE_EQ(g.Event(Vec3(0.5, 1, 0)), -1.5);  // the side is nearest
    EXPECT_DOUBLE_EQ(g.Event(Vec3(0, 2.5, 0)), -0.5);  // the top cap is nearest
    EXPECT_DOUBLE_EQ(g.Event(Vec3(3, 1, 0)), 1);
    EXPECT_EQ(g.Outward(Vec3(0.5, 1, 0)), Vec3(1, 0, 0));
    EXPECT_EQ(g.Outward(Vec3(0, 2.5, 0.1)), Vec3(0, 1, 0));
    EXPECT_EQ(g.Outward(Vec3(0, -0.8, 0.1)), Vec3(0, -1, 0));
    EXPECT_EQ(g.Outward(Vec3(0, 1, 0)), Vec3(0));  // on the axis, away from the caps
    // u = atan2(z, x)/2π, v = height / length; the map ignores the radial distance.
    const Uv a = g.Map(Vec3(0, 0, 2)), b = g.Map(Vec3(0, 0, 0.3));
    EXPECT_DOUBLE_EQ(a.u, 0.25);
    EXPECT_DOUBLE_EQ(a.v, 0.25);
    EXPECT_DOUBLE_EQ(b.u, a.u);
    EXPECT_DOUBLE_EQ(b.v, a.v);
    EXPECT_DOUBLE_EQ(g.Map(Vec3(-1, 5, 0)).v, 1);  // beyond the top: clamped
    EXPECT_DOUBLE_EQ(g.Map(Vec3(-1, 5, 0)).u, 0.5);
}

TEST(AuxiliarySurface, SphereMapsLikeAPointPrimitive) {
    const auto g = AuxiliarySurface::Sphere(Vec3(1, 0, 0), 2);
    EXPECT_DOUBLE_EQ(g.Event(Vec3(1, 1, 0)), -1);
    EXPECT_EQ(g.Outward(Vec3(1, 0, 0.5)), Vec3(0, 0, 1));
    EXPECT_DOUBLE_EQ(g.Map(Vec3(1, -2, 0)).v, 0);  // the -y pole
    EXPECT_DOUBLE_EQ(g.Map(Vec3(1, 0, 1)).v, 0.5);
    EXPECT_DOUBLE_EQ(g.Map(Vec3(1, 0, 1)).u, 0.25);
}

TEST(AuxiliarySurface, TightSurfacesEncloseEachPrimitiveSupport) {
    const Scene s = ParseScene(
        "model:\n  blend:\n    - line: {from: [0, 0, 0], to: [0, 2, 0], radius: 1}\n"
        "    - point: {center: [3, 0, 0], radius: 1.5}\n"
        "    - cone: {from: [0, 0, 4], to: [2, 0, 4], radius_from: 1, radius_to: 0.5}\n",
        "<test>", ".");
    const AuxiliarySurface line = TightAuxiliarySurface(*s.primitives[0]);
    EXPECT_EQ(line.kind, AuxiliarySurface::Kind::Cylinder);
    EXPECT_EQ(line.from, Vec3(0, -1, 0));  // docs/maths.md, baselines: radius R, height l + 2R
    EXPECT_EQ(line.to, Vec3(0, 3, 0));
    EXPECT_DOUBLE_EQ(line.radius, 1);
    const AuxiliarySurface point = TightAuxiliarySurface(*s.primitives[1]);
    EXPECT_EQ(point.kind, AuxiliarySurface::Kind::Sphere);
    EXPECT_DOUBLE_EQ(point.radius, 1.5);
    // Every point of each support is inside (or on) its surface.
    test::Rng rng(5);
    for (const Primitive* p : s.primitives) {
        const AuxiliarySurface g = TightAuxiliarySurface(*p);
        for (int i = 0; i < 2000; ++i) {
            const Vec3 x = rng.InBox(p->SupportBox());
            if (p->Value(x) > 0) {
                ASSERT_LE(g.Event(x), 1e-12) << p->Name() << " " << x;
            }
        }
    }
}

TEST(AuxiliarySurface, FittedCylinderFollowsTheBlendAxisAndHoldsTheSupport) {
    const Scene s = LoadExample("fig7c");
    const AuxiliarySurface g = FitAuxiliaryCylinder(*s.model, CompiledField(*s.model, s.iso));
    ASSERT_EQ(g.kind, AuxiliarySurface::Kind::Cylinder);
    const Vec3 axis = glm::normalize(g.to - g.from);
    EXPECT_GT(std::abs(axis.y), 0.999) << axis;  // line and point lie on the y axis
    EXPECT_LT(std::abs(g.from.x) + std::abs(g.from.z), 0.1);
    // The support is the ball of radius 2 and the capsule of radius 1.4: radius ≈ 2 (plus the
    // sampling pad), spanning y from -3.8 to 3.2.
    EXPECT_GT(g.radius, 1.9);
    EXPECT_LT(g.radius, 2.4);
    test::Rng rng(8);
    for (int i = 0; i < 4000; ++i) {
        const Vec3 x = rng.InBox(s.model->SupportBox());
        if (s.model->Value(x) > 0) {
            ASSERT_LE(g.Event(x), 1e-12) << x;
        }
    }
}

}  // namespace
}  // namespace blobtex
