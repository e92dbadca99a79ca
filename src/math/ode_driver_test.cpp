#include "blobtex/math/ode_driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "blobtex/math/event_location.h"

namespace blobtex {
namespace {

// Unit-speed rotation about the z axis: the path from (1, 0, 0) is the unit circle, at arc
// length s the point (cos s, sin s, 0). The event is the half-plane y = x beyond the first
// quadrant's start, crossed at s = π/4; a kink (if asked) sits at the angle `kinkAngle`.
struct CircleProblem {
    double kinkAngle = -1;  // none
    double aimAngle = -1;   // a boundary to aim at, or none
    std::vector<double> stepLengths;
    Vec3 end{0};

    Vec3 Direction(const Vec3& p) const {
        const double r = std::hypot(p.x, p.y);
        return r > 0 ? Vec3(-p.y / r, p.x / r, 0) : Vec3(0);
    }
    static double Angle(const Vec3& p) { return std::atan2(p.y, p.x); }
    double DistanceAhead(const Vec3& p, const Vec3&) const {
        const double a = Angle(p);
        return aimAngle > a ? aimAngle - a : std::numeric_limits<double>::infinity();
    }
    template <class Curve>
    double FirstKink(const Vec3& a, const Vec3& b, const Curve&) const {
        const double a0 = Angle(a), a1 = Angle(b);
        return kinkAngle > a0 && kinkAngle < a1 ? (kinkAngle - a0) / (a1 - a0) : 1;
    }
    template <class Curve, class Exact>
    bool Accept(const OdeStep<Curve, Exact>& step) {
        stepLengths.push_back(step.length);
        const auto event = [](const Vec3& p) { return p.y - p.x; };
        const double e1 = event(step.end);
        if (e1 < 0) return false;
        const double t = LocateEvent(event(step.curve(0)), e1, 1e-13,
                                     [&](double s) { return event(step.curve(s)); });
        end = step.exact(t);
        return true;
    }
};

OdeSettings Settings(OdeMethod method) {
    OdeSettings s;
    s.method = method;
    s.tolerance = 1e-9;
    s.maxStep = 0.2;
    s.eulerStep = 1e-4;
    s.maxSteps = 100000;
    s.maxLength = 10;
    return s;
}

class EmbeddedPair : public ::testing::TestWithParam<OdeMethod> {};

TEST_P(EmbeddedPair, FollowsTheCircleToItsEventWithinTolerance) {
    CircleProblem c;
    const Vec3 start(1, 0, 0);
    const OdeResult r = IntegratePath(c, start, c.Direction(start), Settings(GetParam()));
    ASSERT_EQ(r.end, OdeEnd::Done);
    const double h = std::sqrt(0.5);
    EXPECT_NEAR(c.end.x, h, 1e-7);
    EXPECT_NEAR(c.end.y, h, 1e-7);
    // Error control: steps are a fraction of the path, not the cap everywhere nor tiny.
    EXPECT_GT(r.steps, 3);
    EXPECT_LT(r.steps, 1000);
}

INSTANTIATE_TEST_SUITE_P(Methods, EmbeddedPair,
                         ::testing::Values(OdeMethod::DormandPrince, OdeMethod::BogackiShampine),
                         [](const auto& p) {
                             return p.param == OdeMethod::DormandPrince ? "DormandPrince"
                                                                        : "BogackiShampine";
                         });

TEST(OdeDriver, EulerConvergesAtFirstOrder) {
    const Vec3 start(1, 0, 0);
    const double h = std::sqrt(0.5);
    double previous = 0;
    for (double delta : {1e-2, 1e-3}) {
        CircleProblem c;
        OdeSettings s = Settings(OdeMethod::Euler);
        s.eulerStep = delta;
        const OdeResult r = IntegratePath(c, start, c.Direction(start), s);
        ASSERT_EQ(r.end, OdeEnd::Done);
        // Euler drifts outward: radius 1 + O(δ) after the quarter turn.
        const double error = std::abs(std::hypot(c.end.x, c.end.y) - 1);
        EXPECT_LT(error, 2 * delta);
        if (previous > 0) {
            EXPECT_NEAR(previous / error, 10, 2);  // first order: δ/10 → error/10
        }
        previous = error;
        EXPECT_NEAR(std::atan2(c.end.y, c.end.x), std::atan2(h, h), 2 * delta);
        EXPECT_EQ(r.steps, static_cast<int>(c.stepLengths.size()));
    }
}

TEST(OdeDriver, SplitsAStepAtAKinkAndAimsAtABoundary) {
    const Vec3 start(1, 0, 0);
    CircleProblem kinked;
    kinked.kinkAngle = 0.3;
    OdeSettings s = Settings(OdeMethod::DormandPrince);
    s.kinkSlack = 1e-6;
    IntegratePath(kinked, start, kinked.Direction(start), s);
    // Some accepted step ends on the kink: the arc lengths so far add up to its angle.
    double walked = 0;
    bool endsOnKink = false;
    for (double len : kinked.stepLengths) {
        walked += len;
        endsOnKink |= std::abs(walked - 0.3) < 1e-6;
    }
    EXPECT_TRUE(endsOnKink);

    CircleProblem aimed;
    aimed.aimAngle = 0.25;
    IntegratePath(aimed, start, aimed.Direction(start), Settings(OdeMethod::DormandPrince));
    walked = 0;
    bool justPast = false;
    for (double len : aimed.stepLengths) {
        walked += len;
        justPast |= walked > 0.25 && walked < 0.25 + 1e-3;  // overshoots by 1e-3 of the distance
    }
    EXPECT_TRUE(justPast);
}

struct StalledProblem : CircleProblem {
    Vec3 Direction(const Vec3&) const { return Vec3(0); }
};

TEST(OdeDriver, GivesUpWhenTheFieldVanishesOrThePathIsTooLong) {
    StalledProblem stalled;
    EXPECT_EQ(
        IntegratePath(stalled, Vec3(1, 0, 0), Vec3(0), Settings(OdeMethod::DormandPrince)).end,
        OdeEnd::Stalled);
    CircleProblem c;
    OdeSettings s = Settings(OdeMethod::DormandPrince);
    s.maxLength = 0.2;  // the event is at π/4
    EXPECT_EQ(IntegratePath(c, Vec3(1, 0, 0), Vec3(0, 1, 0), s).end, OdeEnd::TooLong);
    s = Settings(OdeMethod::Euler);
    s.maxSteps = 10;
    s.maxLength = 0;
    const OdeResult r = IntegratePath(c, Vec3(1, 0, 0), Vec3(0, 1, 0), s);
    EXPECT_EQ(r.end, OdeEnd::TooManySteps);
    EXPECT_EQ(r.steps, 10);
}

}  // namespace
}  // namespace blobtex
