// SinCos against std::sin and std::cos: a few units in the last place everywhere it reduces
// itself, near the multiples of π/2 where the reduction matters most, and exactly theirs beyond.
#include "blobtex/math/sincos.h"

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

}  // namespace
}  // namespace blobtex
