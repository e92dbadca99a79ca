// The one driver of the path integrations: eq. 7's trajectories to a primitive's L = 0 surface
// and the flows of Zonenschein's baseline to an auxiliary surface are each a direction field
// with its boundaries and events (a *problem*); this walks the path dp/ds = f(p) in arc length.
//
// - An embedded Runge–Kutta pair with error control — Dormand–Prince 5(4) or Bogacki–Shampine
//   3(2) (accept when |error| ≤ tolerance; grow or shrink the step by 0.9 (tol/err)^(1/(q+1)),
//   q the lower order, clamped) — or Euler with a fixed step.
// - Aiming: where the problem predicts a boundary closer than the step, the step ends just past
//   it (so that a step ends beside a boundary instead of straddling it); the step size is not
//   grown after an aimed step.
// - Kinks: where the field is only C¹ (a support boundary), a step that crosses one well before
//   its end is taken again, ending there: the stages beyond it would spoil the step (and its
//   dense output) by more than the error estimate shows.
// - Every accepted step goes to the problem with its dense output (`curve`, t ∈ [0, 1]) and a
//   way to recompute a point of it exactly by a shorter step (`exact`); the problem locates its
//   events there and says when it is done.
// - It gives up (the caller falls back) when the field vanishes, the path grows too long or the
//   step budget is spent.
//
// A problem provides:
//   Vec3 Direction(const Vec3& p);                       // the unit direction field
//   double DistanceAhead(const Vec3& p, const Vec3& f);  // to the next boundary along f (∞: none)
//   double FirstKink(const Vec3& a, const Vec3& b, const Curve& curve);  // t ∈ (0, 1], 1: none
//   bool Accept(const OdeStep<Curve, Exact>& step);      // true: done (an event, an early end)
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "blobtex/math/bogacki_shampine.h"
#include "blobtex/math/dormand_prince.h"
#include "blobtex/math/vec.h"

namespace blobtex {

enum class OdeMethod { DormandPrince, BogackiShampine, Euler };

struct OdeSettings {
    OdeMethod method = OdeMethod::DormandPrince;
    double eulerStep = 1e-3;
    double tolerance = 1e-6;  // absolute error per step
    double maxStep = 1;       // the first step is half of it
    int maxSteps = 1000;      // Euler: at least enough steps for maxLength
    double maxLength = std::numeric_limits<double>::infinity();
    // The problem's length scale: a step under 1e-9 of it is accepted whatever its error, and
    // an aimed step overshoots its boundary by 1e-3 of the distance plus 1e-6 of it.
    double scale = 1;
    double kinkSlack = 0;  // a kink within this of a step's end is not split at
};

enum class OdeEnd { Done, Stalled, TooLong, TooManySteps };

struct OdeResult {
    OdeEnd end = OdeEnd::TooManySteps;
    int steps = 0;  // accepted steps, the last one included
};

// An accepted step from `start` to `end`, of arc length `length`.
template <class Curve, class Exact>
struct OdeStep {
    const Vec3& start;
    const Vec3& end;
    const Vec3& endSlope;  // the direction at `end`
    double length;
    const Curve& curve;  // t ∈ [0, 1] → the point at t·length (dense output)
    const Exact& exact;  // the same point, recomputed by a shorter step
};

namespace detail {

template <class Problem>
OdeResult IntegrateEuler(Problem& problem, Vec3 p, Vec3 f, const OdeSettings& s) {
    OdeResult r;
    const double delta = s.eulerStep;
    const int maxSteps = std::max(s.maxSteps, static_cast<int>(s.maxLength / delta) + 1);
    while (r.steps < maxSteps) {
        if (f == Vec3(0)) return {OdeEnd::Stalled, r.steps};
        const Vec3 p1 = p + delta * f;
        const Vec3 f1 = problem.Direction(p1);
        const auto line = [&](double t) { return p + (t * delta) * f; };
        ++r.steps;
        if (problem.Accept(OdeStep<decltype(line), decltype(line)>{p, p1, f1, delta, line, line}))
            return {OdeEnd::Done, r.steps};
        p = p1;
        f = f1;
    }
    return r;
}

// `take(direction, p, f, h)` takes one step of the pair, whose lower order is `lowOrder`.
template <class Problem, class TakeStep>
OdeResult IntegrateEmbedded(Problem& problem, Vec3 p, Vec3 f, const OdeSettings& s,
                            const TakeStep& take, int lowOrder) {
    OdeResult r;
    const auto direction = [&](const Vec3& x) { return problem.Direction(x); };
    using Step = decltype(take(direction, p, f, 1.0));
    const double exponent = 1.0 / (lowOrder + 1);
    const auto growth = [&](double err) {
        return 0.9 * std::pow(s.tolerance / std::max(err, 1e-300), exponent);
    };
    double h = 0.5 * s.maxStep, length = 0;
    // Offers a step to the problem; on true the path is done.
    const auto accept = [&](const Step& step, double len) {
        const Vec3 p0 = p, f0 = f;
        const auto curve = [&](double t) { return step.At(t); };
        const auto exact = [&](double t) { return take(direction, p0, f0, t * len).end; };
        ++r.steps;
        if (problem.Accept(OdeStep<decltype(curve), decltype(exact)>{p0, step.end, step.endSlope,
                                                                     len, curve, exact}))
            return true;
        p = step.end;
        f = step.endSlope;
        length += len;
        return false;
    };
    while (r.steps < s.maxSteps) {
        if (f == Vec3(0)) return {OdeEnd::Stalled, r.steps};
        if (length > s.maxLength) return {OdeEnd::TooLong, r.steps};
        // h is the error-controlled step; a boundary predicted closer shortens this step.
        const double ahead = problem.DistanceAhead(p, f);
        const bool aimed = ahead < h;
        const double len = aimed ? ahead * (1 + 1e-3) + 1e-6 * s.scale : h;  // just past it
        const Step step = take(direction, p, f, len);
        const double err = glm::length(step.error);
        if (!(err <= s.tolerance) && len > 1e-9 * s.scale) {
            h = len * std::clamp(growth(err), 0.2, 0.9);
            continue;
        }
        const double kink =
            len > s.kinkSlack ? problem.FirstKink(p, step.end, [&](double t) { return step.At(t); })
                              : 1;
        if (kink < 1 && (1 - kink) * len > s.kinkSlack) {
            const double partLength = kink * len;
            if (accept(take(direction, p, f, partLength), partLength))
                return {OdeEnd::Done, r.steps};
            continue;  // h stays: the step was accurate, it only met a kink
        }
        if (accept(step, len)) return {OdeEnd::Done, r.steps};
        if (!aimed) h = std::min(s.maxStep, h * std::clamp(growth(err), 1.0, 5.0));
    }
    return r;
}

}  // namespace detail

// Walks the path from p, where the direction is f (= problem.Direction(p)).
template <class Problem>
OdeResult IntegratePath(Problem& problem, const Vec3& p, const Vec3& f, const OdeSettings& s) {
    const auto dormandPrince = [](const auto& dir, const Vec3& y, const Vec3& slope, double h) {
        return TakeDormandPrinceStep(dir, y, slope, h);
    };
    const auto bogackiShampine = [](const auto& dir, const Vec3& y, const Vec3& slope, double h) {
        return TakeBogackiShampineStep(dir, y, slope, h);
    };
    switch (s.method) {
        case OdeMethod::Euler:
            return detail::IntegrateEuler(problem, p, f, s);
        case OdeMethod::BogackiShampine:
            return detail::IntegrateEmbedded(problem, p, f, s, bogackiShampine, 2);
        case OdeMethod::DormandPrince:
            break;
    }
    return detail::IntegrateEmbedded(problem, p, f, s, dormandPrince, 4);
}

}  // namespace blobtex
