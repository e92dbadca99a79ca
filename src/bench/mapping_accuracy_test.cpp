#include "blobtex/bench/mapping_accuracy.h"

#include <gtest/gtest.h>

#include "blobtex/io/examples.h"

namespace blobtex {
namespace {

// The measure compares against a 1e-9 R integration: the reference itself scores zero, the
// default settings score within the accuracy they promise, and a coarse Euler run (steps of
// R/30) scores far worse, as first-order steps must.
TEST(MappingAccuracy, ScoresTheReferenceAsExactAndCoarseStepsAsInexact) {
    const Scene scene = LoadExample("fig7c");
    TrajectorySettings reference;
    reference.integrator = TrajectoryIntegrator::DormandPrince;
    reference.toleranceScale = 1e-9;
    reference.maxSteps = 100000;
    reference.cache = false;
    const MappingAccuracy exact = MeasureMappingAccuracy(scene, reference, 60);
    ASSERT_GT(exact.samples, 40);
    EXPECT_GT(exact.trajectories, 10);
    EXPECT_EQ(exact.worstEndError, 0);

    const MappingAccuracy plain = MeasureMappingAccuracy(scene, TrajectorySettings{}, 60);
    EXPECT_EQ(plain.samples, exact.samples);
    EXPECT_LT(plain.worstEndError, 1e-4);
    EXPECT_LT(plain.meanUvError, 1e-5);
    EXPECT_GE(plain.meanEvaluations, 4);  // the start and one Bogacki–Shampine step at least

    TrajectorySettings euler;
    euler.integrator = TrajectoryIntegrator::Euler;
    euler.eulerStep = 0.05;
    const MappingAccuracy coarse = MeasureMappingAccuracy(scene, euler, 60);
    EXPECT_GT(coarse.worstEndError, 1e-3);
    EXPECT_GT(coarse.meanEndError, 10 * plain.meanEndError);
}

// The accuracy target holds across the default scene's blend, densely sampled, whether the
// paths are traced or the end-point cache interpolates them: it missed (1.12e-4 R, traced and
// cached alike) while steps could reach a quarter of R.
TEST(MappingAccuracy, DefaultMappingIsWithinTheTargetAcrossTheBlend) {
    const Scene scene = LoadExample("fig7c");
    for (const bool cache : {false, true}) {
        SCOPED_TRACE(cache ? "cached" : "traced");
        TrajectorySettings settings;
        settings.cache = cache;
        const MappingAccuracy a = MeasureMappingAccuracy(scene, settings, 1500);
        ASSERT_GT(a.samples, 2000);
        EXPECT_LE(a.worstEndError, 1e-4);
        EXPECT_LT(a.meanEndError, 2e-5);
        EXPECT_LT(a.meanUvError, 1e-5);
        if (cache) {
            EXPECT_GT(a.interpolated, a.samples / 4);
        }
    }
}

}  // namespace
}  // namespace blobtex
