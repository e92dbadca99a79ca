#include "blobtex/attrib/auxiliary_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/blobtree/surface_projection.h"
#include "blobtex/io/examples.h"
#include "blobtex/io/scene.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

using test::SurfacePoints;

TEST(AuxiliaryTrajectory, ConcentricSphereIsReachedRadially) {
    // A lone point and a sphere around its centre: n_F and n_G are both radial, so the path is
    // the straight ray out, for both weight policies.
    const Scene s = ParseScene("model:\n  point: {center: [1, 2, 3], radius: 2}\n", "<t>", ".");
    const auto g = AuxiliarySurface::Sphere(Vec3(1, 2, 3), 3);
    for (AuxiliaryWeight w : {AuxiliaryWeight::Linear, AuxiliaryWeight::Smooth})
        for (const Vec3& p : SurfacePoints(s, 20, 4)) {
            const AuxiliaryTrace t = TraceToAuxiliarySurface(*s.model, s.iso, g, p, {}, w);
            ASSERT_EQ(t.status, TrajectoryStatus::Converged);
            const Vec3 expected = Vec3(1, 2, 3) + 3.0 * glm::normalize(p - Vec3(1, 2, 3));
            EXPECT_LT(glm::length(t.end - expected), 1e-8) << p;
        }
}

TEST(AuxiliaryTrajectory, EndsOnTheCylinderAndAgreesWithTinyStepEuler) {
    const Scene s = LoadExample("fig7a");
    ASSERT_TRUE(s.auxiliary.surface);
    const AuxiliarySurface& g = *s.auxiliary.surface;
    TrajectorySettings euler;
    euler.integrator = TrajectoryIntegrator::Euler;
    euler.eulerStep = 1e-4;
    for (const Vec3& p : SurfacePoints(s, 40, 11)) {
        const AuxiliaryTrace rk = TraceToAuxiliarySurface(*s.model, s.iso, g, p);
        const AuxiliaryTrace eu = TraceToAuxiliarySurface(*s.model, s.iso, g, p, euler);
        ASSERT_EQ(rk.status, TrajectoryStatus::Converged) << p;
        ASSERT_EQ(eu.status, TrajectoryStatus::Converged) << p;
        EXPECT_LT(std::abs(g.Event(rk.end)), 1e-9 * g.radius) << p;
        const Uv a = g.Map(rk.end), b = g.Map(eu.end);
        EXPECT_LT(std::min(std::abs(a.u - b.u), 1 - std::abs(a.u - b.u)), 1e-3) << p;
        EXPECT_LT(std::abs(a.v - b.v), 1e-3) << p;
        EXPECT_GT(eu.steps, rk.steps);
    }
}

TEST(AuxiliaryTrajectory, AMirrorSymmetricModelGivesMirroredEnds) {
    // fig7's model is symmetric under z → -z (and the cylinder too): mirrored starts end at
    // mirrored points.
    const Scene s = LoadExample("fig7a");
    const AuxiliarySurface& g = *s.auxiliary.surface;
    for (const Vec3& p : SurfacePoints(s, 30, 2)) {
        const Vec3 m(p.x, p.y, -p.z);
        const Vec3 a = TraceToAuxiliarySurface(*s.model, s.iso, g, p).end;
        const Vec3 b = TraceToAuxiliarySurface(*s.model, s.iso, g, m).end;
        EXPECT_LT(glm::length(a - Vec3(b.x, b.y, -b.z)), 1e-7) << p;
    }
}

TEST(AuxiliaryTrajectory, StartOutsideIsTheClosedFormAndStallsFallBack) {
    const Scene s = ParseScene("model:\n  point: {center: [0, 0, 0], radius: 2}\n", "<t>", ".");
    const auto g = AuxiliarySurface::Sphere(Vec3(0), 0.5);
    const AuxiliaryTrace out = TraceToAuxiliarySurface(*s.model, s.iso, g, Vec3(1, 0, 0));
    EXPECT_EQ(out.status, TrajectoryStatus::Straight);
    EXPECT_EQ(out.end, Vec3(1, 0, 0));
    // At the common centre both directions vanish: a flagged fallback, not a hang or NaN.
    const auto big = AuxiliarySurface::Sphere(Vec3(0), 3);
    const AuxiliaryTrace c = TraceToAuxiliarySurface(*s.model, s.iso, big, Vec3(0));
    EXPECT_EQ(c.status, TrajectoryStatus::Fallback);
    EXPECT_TRUE(IsFinite(c.end));
}

TEST(AuxiliaryWeight, PoliciesRunFromTheNormalToTheAuxiliarySurface) {
    for (AuxiliaryWeight w : {AuxiliaryWeight::Linear, AuxiliaryWeight::Smooth}) {
        EXPECT_DOUBLE_EQ(AuxiliaryWeightAt(w, 0.5, 0.5), 0);  // on the surface: n_F
        EXPECT_DOUBLE_EQ(AuxiliaryWeightAt(w, 0, 0.5), 1);    // outside the field: n_G
        EXPECT_DOUBLE_EQ(AuxiliaryWeightAt(w, 0.25, 0.5), 0.5);
        EXPECT_DOUBLE_EQ(AuxiliaryWeightAt(w, 0.9, 0.5), 0);
    }
    EXPECT_DOUBLE_EQ(AuxiliaryWeightAt(AuxiliaryWeight::Smooth, 0.375, 0.5), 0.15625);
}

}  // namespace
}  // namespace blobtex
