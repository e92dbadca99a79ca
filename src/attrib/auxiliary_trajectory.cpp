#include "blobtex/attrib/auxiliary_trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "blobtex/math/event_location.h"
#include "blobtex/math/ode_driver.h"

namespace blobtex {

double AuxiliaryWeightAt(AuxiliaryWeight policy, double F, double iso) noexcept {
    const double w = std::clamp(1 - F / iso, 0.0, 1.0);
    return policy == AuxiliaryWeight::Linear ? w : w * w * (3 - 2 * w);
}

namespace {

// Zonenschein's flow as a problem for the path driver (math/ode_driver.h): dp/ds =
// normalize((1 - w) n_F + w n_G) (docs/maths.md, baselines), zero where both vanish; the event
// is the crossing of G, aimed at where it is predicted within a step. The field has no kinks
// the flow must split at.
class AuxiliaryProblem {
  public:
    AuxiliaryProblem(const CompiledField& model, double iso, const AuxiliarySurface& g,
                     AuxiliaryWeight weight, std::vector<Vec3>* path)
        : model_(model), iso_(iso), g_(g), weight_(weight), path_(path) {}

    Vec3 Direction(const Vec3& x) {
        ++evaluations_;
        const FieldSample s = model_.Sample(x);  // counts its evaluations
        const double len = glm::length(s.gradient);
        const Vec3 nF = len > 0 ? s.gradient * (-1 / len) : Vec3(0);  // one division
        const double w = AuxiliaryWeightAt(weight_, s.value, iso_);
        const Vec3 v = (1 - w) * nF + w * g_.Outward(x);
        const double vl = glm::length(v);
        return vl > 1e-300 ? v * (1 / vl) : Vec3(0);
    }
    double DistanceAhead(const Vec3& p, const Vec3& f) const {
        const double rate = glm::dot(f, g_.Outward(p));
        return rate > 0.05 ? -g_.Event(p) / rate : std::numeric_limits<double>::infinity();
    }
    template <class Curve>
    double FirstKink(const Vec3&, const Vec3&, const Curve&) const {
        return 1;
    }
    // Done when the step crossed G, located on its dense output.
    template <class Curve, class Exact>
    bool Accept(const OdeStep<Curve, Exact>& step) {
        const double e1 = g_.Event(step.end);
        if (e1 < 0) {
            if (path_) path_->push_back(step.end);
            return false;
        }
        const double t = LocateEvent(g_.Event(step.curve(0)), e1, 1e-10 * g_.Scale(),
                                     [&](double s) { return g_.Event(step.curve(s)); });
        end_ = step.curve(t);
        if (path_) path_->push_back(end_);
        return true;
    }
    const Vec3& End() const { return end_; }
    int Evaluations() const { return evaluations_; }

  private:
    const CompiledField& model_;
    const double iso_;
    const AuxiliarySurface& g_;
    const AuxiliaryWeight weight_;
    std::vector<Vec3>* path_;
    Vec3 end_{0};
    int evaluations_ = 0;
};

}  // namespace

AuxiliaryTrace TraceToAuxiliarySurface(const CompiledField& model, double iso,
                                       const AuxiliarySurface& g, const Vec3& start,
                                       const TrajectorySettings& settings, AuxiliaryWeight weight,
                                       std::vector<Vec3>* path) {
    AuxiliaryTrace r;
    r.end = start;  // G's (u, v) at the start itself, unless the flow reaches G
    if (path) path->assign(1, start);
    if (!(g.Event(start) < 0)) return r;  // already on or outside G
    AuxiliaryProblem problem(model, iso, g, weight, path);
    OdeSettings ode;
    // Unset: Dormand–Prince. These flows are long and smooth (no kinks, one event), so their
    // steps are limited by their error, where fifth order pays.
    ode.method = OdeMethodOf(settings.integrator.value_or(TrajectoryIntegrator::DormandPrince));
    ode.eulerStep = settings.eulerStep;
    ode.tolerance = settings.toleranceScale.value_or(DefaultToleranceScale(ode.method)) * g.Scale();
    ode.maxStep = settings.auxiliaryMaxStepScale * g.Scale();
    ode.maxSteps = settings.maxSteps;
    ode.maxLength = settings.maxLengthScale * g.Reach();
    ode.scale = g.Scale();
    const OdeResult run = IntegratePath(problem, start, problem.Direction(start), ode);
    r.steps = run.steps;
    r.evaluations = problem.Evaluations();
    if (run.end == OdeEnd::Done) {
        r.status = TrajectoryStatus::Converged;
        r.end = problem.End();
    } else {
        r.status = TrajectoryStatus::Fallback;
    }
    return r;
}

}  // namespace blobtex
