#include "blobtex/math/bogacki_shampine.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/math/vec.h"

namespace blobtex {
namespace {

// y' = y from y(0) = 1: y(t) = e^t.
BogackiShampineStep<double> ExponentialStep(double h) {
    return TakeBogackiShampineStep([](double y) { return y; }, 1.0, 1.0, h);
}

TEST(BogackiShampine, ThirdOrderAtTheEndAndInside) {
    // Local errors scale as h^4 at the end and, for the cubic Hermite interpolant, inside:
    // halving h divides them by ~16.
    const auto endError = [](double h) { return std::abs(ExponentialStep(h).end - std::exp(h)); };
    const auto midError = [](double h) {
        return std::abs(ExponentialStep(h).At(0.37) - std::exp(0.37 * h));
    };
    const double endRatio = endError(0.1) / endError(0.05);
    const double midRatio = midError(0.1) / midError(0.05);
    EXPECT_GT(endRatio, 14);
    EXPECT_LT(endRatio, 18);
    EXPECT_GT(midRatio, 14);
    EXPECT_LT(midRatio, 18);
}

TEST(BogackiShampine, InterpolantMatchesTheStepEndsAndSlopes) {
    const BogackiShampineStep<double> s = ExponentialStep(0.3);
    EXPECT_DOUBLE_EQ(s.At(0), 1.0);
    EXPECT_DOUBLE_EQ(s.At(1), s.end);
    EXPECT_DOUBLE_EQ(s.endSlope, s.end);  // f(y) = y: the next step's first stage
    // The interpolant's slope at the ends is the field's (a Hermite cubic).
    const double d = 1e-6;
    EXPECT_NEAR((s.At(d) - s.At(0)) / (d * s.h), 1.0, 1e-5);
    EXPECT_NEAR((s.At(1) - s.At(1 - d)) / (d * s.h), s.endSlope, 1e-5);
}

TEST(BogackiShampine, ErrorEstimateTracksTheSecondOrderError) {
    // The estimate is the difference of the 3rd- and 2nd-order solutions: close to the
    // 2nd-order one's true error for small steps (the 3rd-order error is h times smaller),
    // and it scales as h^3.
    for (double h : {0.0125, 0.025, 0.05}) {
        const BogackiShampineStep<double> s = ExponentialStep(h);
        const double secondOrderError = std::abs((s.end - s.error) - std::exp(h));
        EXPECT_NEAR(std::abs(s.error) / secondOrderError, 1.0, 0.15) << h;
    }
    EXPECT_NEAR(std::abs(ExponentialStep(0.2).error) / std::abs(ExponentialStep(0.1).error), 8, 1);
}

TEST(BogackiShampine, UnitSpeedCircleStaysOnTheCircle) {
    // y' = (-y_y, y_x, 0): a unit circle at unit speed, the shape of an arc-length trajectory.
    const auto f = [](const Vec3& y) { return Vec3(-y.y, y.x, 0); };
    const double h = 0.05;  // local error ≈ h^4 / 24 ≈ 3e-7
    const BogackiShampineStep<Vec3> s = TakeBogackiShampineStep(f, Vec3(1, 0, 0), Vec3(0, 1, 0), h);
    for (double theta : {0.0, 0.2, 0.5, 0.9, 1.0}) {
        const Vec3 y = s.At(theta);
        EXPECT_NEAR(y.x, std::cos(h * theta), 1e-6) << theta;
        EXPECT_NEAR(y.y, std::sin(h * theta), 1e-6) << theta;
    }
}

}  // namespace
}  // namespace blobtex
