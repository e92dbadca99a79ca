#include "blobtex/math/event_location.h"

#include <gtest/gtest.h>

#include <cmath>

namespace blobtex {
namespace {

TEST(EventLocation, FindsTheCrossingToTheToleranceInFewEvaluations) {
    // A smooth event, e(t) = t³ + t - 0.5 (root ≈ 0.4238), and one with a flat end that stalls
    // plain regula falsi (e(t) = e^(8t) - 2, root ln 2 / 8).
    int calls = 0;
    const auto cubic = [&](double t) {
        ++calls;
        return t * t * t + t - 0.5;
    };
    const double t = LocateEvent(cubic(0), cubic(1), 1e-13, cubic);
    EXPECT_GE(cubic(t), 0);
    EXPECT_NEAR(t * t * t + t, 0.5, 1e-13);
    EXPECT_LT(calls, 15);
    calls = 0;
    const auto steep = [&](double x) {
        ++calls;
        return std::exp(8 * x) - 2;
    };
    const double s = LocateEvent(steep(0), steep(1), 1e-12, steep);
    EXPECT_NEAR(s, std::log(2.0) / 8, 1e-12);
    EXPECT_LT(calls, 30);
}

TEST(EventLocation, ReturnsTheUpperEndWhenItIsAlreadyWithinTolerance) {
    EXPECT_EQ(LocateEvent(-1.0, 1e-15, 1e-12, [](double) { return 0.0; }), 1.0);
}

}  // namespace
}  // namespace blobtex
