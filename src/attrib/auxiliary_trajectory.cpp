#include "blobtex/attrib/auxiliary_trajectory.h"

#include <algorithm>
#include <cmath>

#include "blobtex/math/dormand_prince.h"
#include "blobtex/math/event_location.h"

namespace blobtex {

double AuxiliaryWeightAt(AuxiliaryWeight policy, double F, double iso) noexcept {
    const double w = std::clamp(1 - F / iso, 0.0, 1.0);
    return policy == AuxiliaryWeight::Linear ? w : w * w * (3 - 2 * w);
}

AuxiliaryTrace TraceToAuxiliarySurface(const CompiledField& model, double iso,
                                       const AuxiliarySurface& g, const Vec3& start,
                                       const TrajectorySettings& settings, AuxiliaryWeight weight,
                                       std::vector<Vec3>* path) {
    AuxiliaryTrace r;
    r.end = start;
    if (path) path->assign(1, start);
    if (!(g.Event(start) < 0)) return r;  // already on or outside G
    // dp/ds = normalize((1 - w) n_F + w n_G) (docs/maths.md, baselines); zero where both vanish.
    const auto direction = [&](const Vec3& x) {
        const FieldSample s = model.Sample(x);  // counts its evaluations
        const double len = glm::length(s.gradient);
        const Vec3 nF = len > 0 ? s.gradient * (-1 / len) : Vec3(0);  // one division
        const double w = AuxiliaryWeightAt(weight, s.value, iso);
        const Vec3 v = (1 - w) * nF + w * g.Outward(x);
        const double vl = glm::length(v);
        return vl > 1e-300 ? v * (1 / vl) : Vec3(0);
    };
    const auto fallback = [&] {
        r.status = TrajectoryStatus::Fallback;  // G's (u, v) at the start itself
        r.end = start;
        return r;
    };
    const double scale = g.Scale();
    const double maxLength = settings.maxLengthScale * g.Reach();
    Vec3 p = start, f0 = direction(p);
    double length = 0;
    // After a step to p1 along curve(t): done if it crossed G (located on the curve).
    const auto crossed = [&](const Vec3& p1, const auto& curve) {
        ++r.steps;
        const double e1 = g.Event(p1);
        if (e1 < 0) return false;
        const double t = LocateEvent(g.Event(curve(0)), e1, 1e-10 * scale,
                                     [&](double s) { return g.Event(curve(s)); });
        r.status = TrajectoryStatus::Converged;
        r.end = curve(t);
        if (path) path->push_back(r.end);
        return true;
    };
    if (settings.integrator == TrajectoryIntegrator::Euler) {
        const double delta = settings.eulerStep;
        const int maxSteps = std::max(settings.maxSteps, static_cast<int>(maxLength / delta) + 1);
        while (r.steps < maxSteps) {
            if (f0 == Vec3(0)) return fallback();  // stalled
            const Vec3 p1 = p + delta * f0;
            if (crossed(p1, [&](double t) { return p + (t * delta) * f0; })) return r;
            p = p1;
            f0 = direction(p);
            if (path) path->push_back(p);
        }
        return fallback();
    }
    const double tol = settings.toleranceScale * scale, hMax = settings.maxStepScale * scale;
    double h = 0.5 * hMax;
    while (r.steps < settings.maxSteps) {
        if (f0 == Vec3(0) || length > maxLength) return fallback();
        // Aim at G when it is predicted within the step (as the field method aims at its
        // boundaries): the step then ends just past it.
        const double rate = glm::dot(f0, g.Outward(p));
        const double ahead = rate > 0.05 ? -g.Event(p) / rate : h;
        const double len = ahead < h ? ahead * (1 + 1e-3) + 1e-6 * scale : h;
        const DormandPrinceStep<Vec3> step = TakeDormandPrinceStep(direction, p, f0, len);
        const double err = glm::length(step.error);
        const double factor = 0.9 * std::pow(tol / std::max(err, 1e-300), 0.2);
        if (!(err <= tol) && len > 1e-9 * scale) {
            h = len * std::clamp(factor, 0.2, 0.9);
            continue;
        }
        if (crossed(step.end, [&](double t) { return step.At(t); })) return r;
        p = step.end;
        f0 = step.endSlope;
        length += len;
        if (path) path->push_back(p);
        if (len == h) h = std::min(hMax, h * std::clamp(factor, 1.0, 5.0));
    }
    return fallback();
}

}  // namespace blobtex
