#include "blobtex/math/dormand_prince.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/math/vec.h"

namespace blobtex {
namespace {

// y' = y from y(0) = 1: y(t) = e^t.
DormandPrinceStep<double> ExponentialStep(double h) {
    return TakeDormandPrinceStep([](double y) { return y; }, 1.0, 1.0, h);
}

TEST(DormandPrince, FifthOrderAtTheEndAndFourthInside) {
    // Local errors scale as h^6 at the end and h^5 inside (the continuous extension is one
    // order lower): halving h divides them by ~64 and ~32.
    const auto endError = [](double h) { return std::abs(ExponentialStep(h).end - std::exp(h)); };
    const auto midError = [](double h) {
        return std::abs(ExponentialStep(h).At(0.37) - std::exp(0.37 * h));
    };
    const double endRatio = endError(0.2) / endError(0.1);
    const double midRatio = midError(0.2) / midError(0.1);
    EXPECT_GT(endRatio, 50);
    EXPECT_LT(endRatio, 80);
    EXPECT_GT(midRatio, 25);
    EXPECT_LT(midRatio, 40);
}

TEST(DormandPrince, InterpolantMatchesTheStepEnds) {
    const DormandPrinceStep<double> s = ExponentialStep(0.3);
    EXPECT_DOUBLE_EQ(s.At(0), 1.0);
    EXPECT_DOUBLE_EQ(s.At(1), s.end);
    EXPECT_DOUBLE_EQ(s.endSlope, s.end);  // f(y) = y
}

TEST(DormandPrince, ErrorEstimateTracksTheFourthOrderError) {
    // The estimate is the difference of the two solutions, so it is close to the 4th-order
    // solution's true error (the 5th-order one is much smaller) and scales as h^5.
    for (double h : {0.1, 0.2, 0.4}) {
        const DormandPrinceStep<double> s = ExponentialStep(h);
        const double fourthOrderError = std::abs((s.end - s.error) - std::exp(h));
        EXPECT_NEAR(std::abs(s.error) / fourthOrderError, 1.0, 0.2) << h;
    }
    EXPECT_NEAR(std::abs(ExponentialStep(0.4).error) / std::abs(ExponentialStep(0.2).error), 32, 4);
}

TEST(DormandPrince, UnitSpeedCircleStaysOnTheCircleInsideTheStep) {
    // y' = (-y_y, y_x, 0): a unit circle at unit speed, the shape of an arc-length trajectory.
    const auto f = [](const Vec3& y) { return Vec3(-y.y, y.x, 0); };
    const double h = 0.1;  // dense-output error ≈ 3e-7 (h / 0.25)^5
    const DormandPrinceStep<Vec3> s = TakeDormandPrinceStep(f, Vec3(1, 0, 0), Vec3(0, 1, 0), h);
    for (double theta : {0.0, 0.2, 0.5, 0.9, 1.0}) {
        const Vec3 y = s.At(theta);
        EXPECT_NEAR(y.x, std::cos(h * theta), 1e-8) << theta;
        EXPECT_NEAR(y.y, std::sin(h * theta), 1e-8) << theta;
    }
}

}  // namespace
}  // namespace blobtex
