#include "blobtex/field/kernel.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/field/blinn_kernel.h"
#include "blobtex/field/cubic_kernel.h"
#include "blobtex/field/soft_object_kernel.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

TEST(SoftObjectKernel, HalfValueAtHalfRadius) {
    const SoftObjectKernel k;
    for (double R : {0.1, 1.0, 2.5, 40.0}) EXPECT_NEAR(k.Value(R / 2, R), 0.5, 1e-15) << R;
    EXPECT_NEAR(k.IsoDistance(0.5, 3.0), 1.5, 1e-12);
}

TEST(SoftObjectKernel, ExpansionMatchesEquation2) {
    // eq. 2: (1 - 4s/9)(1 - s)² against the expanded polynomial used in code.
    const SoftObjectKernel k;
    for (int i = 0; i <= 1000; ++i) {
        const double s = i / 1000.0;
        EXPECT_NEAR(k.Profile(s), (1 - 4 * s / 9) * (1 - s) * (1 - s), 1e-15) << s;
    }
    EXPECT_EQ(k.Value(0, 1), 1.0);
    EXPECT_EQ(k.Value(1, 1), 0.0);
    EXPECT_EQ(k.Value(1.5, 1), 0.0);
}

TEST(SoftObjectKernel, LipschitzConstantFromDesign) {
    const SoftObjectKernel k;
    EXPECT_NEAR(k.Lipschitz(1), 1.583430, 1e-6);
    EXPECT_NEAR(k.PeakSlopeDistance(1), 0.503470, 1e-6);
    EXPECT_NEAR(k.Lipschitz(2), 1.583430 / 2, 1e-6);
}

TEST(CubicKernel, ConstantsFromDesign) {
    const CubicKernel k;
    EXPECT_NEAR(k.Lipschitz(1), 1.717300, 1e-6);
    EXPECT_NEAR(k.IsoDistance(0.5, 1), 0.454202, 1e-6);
    EXPECT_NEAR(k.PeakSlopeDistance(1), 1 / std::sqrt(5.0), 1e-7);
}

TEST(BlinnKernel, TruncatedAndNormalised) {
    const BlinnKernel k(4);
    EXPECT_NEAR(k.Value(0, 2), 1, 1e-15);
    EXPECT_NEAR(k.Value(2, 2), 0, 1e-15);
    // |f'| of exp(-B r²/R²) peaks at r = R / sqrt(2B).
    EXPECT_NEAR(k.PeakSlopeDistance(1), 1 / std::sqrt(8.0), 1e-7);
}

class AnyKernel : public ::testing::TestWithParam<std::string> {
  protected:
    std::shared_ptr<const Kernel> kernel = MakeKernel(GetParam(), 3.0);
};

TEST_P(AnyKernel, LipschitzMatchesDenseNumericMaximum) {
    for (double R : {0.5, 1.0, 3.0}) {
        double best = 0;
        const int n = 200000;
        for (int i = 0; i <= n; ++i)
            best = std::max(best, std::abs(kernel->Derivative(R * i / n, R)));
        EXPECT_GE(kernel->Lipschitz(R), best);
        EXPECT_NEAR(kernel->Lipschitz(R), best, 1e-8 / R) << R;
    }
}

TEST_P(AnyKernel, DerivativeMatchesCentralDifference) {
    const double R = 1.7, h = 1e-6;
    for (int i = 1; i < 200; ++i) {
        const double r = R * i / 200.0;
        const double fd = (kernel->Value(r + h, R) - kernel->Value(r - h, R)) / (2 * h);
        EXPECT_NEAR(kernel->Derivative(r, R), fd, 1e-7 * kernel->Lipschitz(R)) << r;
    }
}

TEST_P(AnyKernel, MonotoneFromOneToZero) {
    const double R = 2;
    double previous = 1;
    EXPECT_EQ(kernel->Value(0, R), 1);
    for (int i = 1; i <= 1000; ++i) {
        const double v = kernel->Value(R * i / 1000.0, R);
        EXPECT_LE(v, previous);
        EXPECT_GE(v, 0);
        previous = v;
    }
    EXPECT_NEAR(previous, 0, 1e-15);
}

TEST_P(AnyKernel, IntervalBoundsNeverExceeded) {
    const uint64_t seed = 12345;
    test::Rng rng(seed);
    const double R = 1.3;
    for (int trial = 0; trial < 2000; ++trial) {
        double a = rng.Uniform(0, 1.5 * R), b = rng.Uniform(0, 1.5 * R);
        if (a > b) std::swap(a, b);
        const Interval value = kernel->ValueBound({a, b}, R);
        const double slope = kernel->SlopeBound({a, b}, R);
        for (int i = 0; i <= 20; ++i) {
            const double r = std::min(b, a + (b - a) * i / 20.0);
            const double v = kernel->Value(r, R);
            ASSERT_TRUE(value.lo <= v && v <= value.hi) << "seed " << seed << " trial " << trial;
            ASSERT_LE(std::abs(kernel->Derivative(r, R)), slope * (1 + 1e-12) + 1e-300)
                << "seed " << seed << " trial " << trial << " r " << r;
        }
    }
}

TEST_P(AnyKernel, IsoDistanceInvertsValue) {
    for (double level : {0.05, 0.25, 0.5, 0.75, 0.95}) {
        const double r = kernel->IsoDistance(level, 2.0);
        EXPECT_NEAR(kernel->Value(r, 2.0), level, 1e-12) << level;
    }
    EXPECT_EQ(kernel->IsoDistance(1.5, 2.0), 0);
    EXPECT_EQ(kernel->IsoDistance(-1, 2.0), 2.0);
}

TEST_P(AnyKernel, RadiusSensitivityBoundsDerivativeInR) {
    // |∂f/∂R| ≤ sensitivity / R, checked by central differences in R.
    for (int i = 1; i < 100; ++i) {
        const double r = 0.02 * i, R = 2.0, h = 1e-6;
        const double dfdR = (kernel->Value(r, R + h) - kernel->Value(r, R - h)) / (2 * h);
        EXPECT_LE(std::abs(dfdR), kernel->UnitRadiusSensitivity() / R + 1e-8) << r;
    }
}

INSTANTIATE_TEST_SUITE_P(Kernels, AnyKernel, ::testing::Values("soft", "cubic", "blinn"));

TEST(MakeKernel, UnknownNameIsNull) { EXPECT_EQ(MakeKernel("gaussian"), nullptr); }

}  // namespace
}  // namespace blobtex
