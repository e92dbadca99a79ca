// SinCos and Atan2 against std::sin, std::cos and std::atan2: a few units in the last place
// everywhere they compute themselves — near the multiples of π/2 where SinCos's reduction
// matters most, at Atan2's table points, octant edges and signed zeros — and the library's
// answers where they defer to it.
#include "blobtex/math/trig.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "testutil/testutil.h"

namespace blobtex {
namespace {

// |a - b| in units of the last place of 1 (absolute: sin and cos are at most 1 in size).
double UlpsOfOne(double a, double b) {
    return std::abs(a - b) / std::numeric_limits<double>::epsilon();
}

void ExpectClose(double x) {
    const SinCosPair sc = SinCos(x);
    EXPECT_LE(UlpsOfOne(sc.sin, std::sin(x)), 2.0) << "x = " << x;
    EXPECT_LE(UlpsOfOne(sc.cos, std::cos(x)), 2.0) << "x = " << x;
}

TEST(SinCos, AgreesWithTheLibraryToAFewUlps) {
    test::Rng rng(5);
    for (int i = 0; i < 200000; ++i) ExpectClose(rng.Uniform(-4, 4));
    for (int i = 0; i < 200000; ++i) ExpectClose(rng.Uniform(-1e5, 1e5));
    // Beside multiples of π/2, where r is small and its absolute error counts.
    for (int k = -2000; k <= 2000; ++k)
        for (double d : {-1e-9, -1e-13, 0.0, 1e-13, 1e-9}) ExpectClose(k * (M_PI / 2) + d);
    for (double x : {0.0, -0.0, 1e-300, M_PI / 4, -M_PI / 4, 999999.0}) ExpectClose(x);
}

TEST(SinCos, IsTheLibrarysBeyondItsRange) {
    for (double x : {1e6, -3e7, 1e300}) {
        EXPECT_EQ(SinCos(x).sin, std::sin(x));
        EXPECT_EQ(SinCos(x).cos, std::cos(x));
    }
    EXPECT_TRUE(std::isnan(SinCos(std::numeric_limits<double>::quiet_NaN()).sin));
    EXPECT_TRUE(std::isnan(SinCos(std::numeric_limits<double>::infinity()).cos));
}

void ExpectCloseAtan2(double y, double x) {
    const double expected = std::atan2(y, x), got = Atan2(y, x);
    // Units in the last place of π at most: the octant folds subtract from π/2 and π.
    EXPECT_LE(std::abs(got - expected) / std::numeric_limits<double>::epsilon(), 4.0)
        << "atan2(" << y << ", " << x << ") = " << expected << ", got " << got;
    EXPECT_EQ(std::signbit(got), std::signbit(expected)) << "atan2(" << y << ", " << x << ")";
}

TEST(Atan2, AgreesWithTheLibraryToAFewUlps) {
    test::Rng rng(9);
    for (int i = 0; i < 200000; ++i) ExpectCloseAtan2(rng.Uniform(-3, 3), rng.Uniform(-3, 3));
    for (int i = 0; i < 20000; ++i)  // far apart in size
        ExpectCloseAtan2(rng.Uniform(-1, 1) * 1e-9, rng.Uniform(-1, 1) * 1e6);
    // The table's points and halfway between them, in every octant, and the axes.
    for (int k = 0; k <= 16; ++k)
        for (double sy : {-1.0, 1.0})
            for (double sx : {-1.0, 1.0}) {
                ExpectCloseAtan2(sy * k / 16.0, sx * 1.0);
                ExpectCloseAtan2(sy * 1.0, sx * k / 16.0);
            }
    for (double y : {0.0, -0.0})
        for (double x : {1.0, -1.0, 0.0, -0.0}) ExpectCloseAtan2(y, x);
}

TEST(Atan2, IsTheLibrarysAtInfinitiesAndNaNs) {
    const double inf = std::numeric_limits<double>::infinity();
    for (double y : {inf, -inf, 1.0})
        for (double x : {inf, -inf, 2.0})
            if (std::isinf(x) || std::isinf(y)) {
                EXPECT_EQ(Atan2(y, x), std::atan2(y, x));
            }
    EXPECT_TRUE(std::isnan(Atan2(std::numeric_limits<double>::quiet_NaN(), 1.0)));
    EXPECT_TRUE(std::isnan(Atan2(1.0, std::numeric_limits<double>::quiet_NaN())));
}

}  // namespace
}  // namespace blobtex
