#include "blobtex/render/model_tracer.h"

#include <functional>
#include <limits>

namespace blobtex {

namespace {
// A conjunction whose parts keep disagreeing by less than the tolerances (a ray along a crease)
// stops after this many rounds, at the last common candidate.
constexpr int MaxRounds = 64;
}  // namespace

TracePlan::TracePlan(const Node& model, const CompiledField& whole, const PolynomialSpans& spans,
                     FieldEvaluator evaluator)
    : whole_(whole), wholeSpans_(spans) {
    const NodeRole role = model.Role();
    if (role == NodeRole::Union || role == NodeRole::Intersection || role == NodeRole::Difference)
        root_ = Build(model, whole.Iso(), evaluator);
    if (root_.op == Op::Field) fields_.clear();  // nothing opened: trace the whole
}

TracePlan::Part TracePlan::Build(const Node& node, double iso, FieldEvaluator evaluator) {
    const NodeRole role = node.Role();
    bool open = role == NodeRole::Union;
    if (role == NodeRole::Intersection || (role == NodeRole::Difference && iso < 1)) {
        open = true;
        node.ForEachChild([&](const Node& c) { open = open && c.VanishesOutsideSupport(); });
    }
    Part part;
    if (!open) {
        part.field = fields_.size();
        TracedField traced;
        traced.field = std::make_unique<CompiledField>(node, iso, evaluator);
        traced.spans = std::make_unique<PolynomialSpans>(*traced.field);
        fields_.push_back(std::move(traced));
        return part;
    }
    part.op = role == NodeRole::Union          ? Op::Union
              : role == NodeRole::Intersection ? Op::Intersection
                                               : Op::Difference;
    int index = 0;
    node.ForEachChild([&](const Node& c) {
        // The second child of a difference is seen at iso 1 - T.
        const bool cut = part.op == Op::Difference && index++ == 1;
        part.children.push_back(Build(c, cut ? 1 - iso : iso, evaluator));
    });
    return part;
}

ModelTracer::ModelTracer(const TracePlan& plan, Intersector mode) : plan_(plan) {
    if (plan.fields_.empty()) {
        tracers_.emplace_back(plan.whole_, mode, &plan.wholeSpans_);
        return;
    }
    tracers_.reserve(plan.fields_.size());
    for (const TracePlan::TracedField& f : plan.fields_)
        tracers_.emplace_back(*f.field, mode, f.spans.get());
}

std::optional<Hit> ModelTracer::Intersect(const Ray& ray, double tMin, double tMax) {
    if (plan_.fields_.empty()) {
        std::optional<Hit> hit = tracers_[0].Intersect(ray, tMin, tMax);
        lastSteps_ = tracers_[0].LastSteps();
        return hit;
    }
    lastSteps_ = 0;
    const std::optional<double> t = Enter(plan_.root_, ray, tMin, tMax);
    if (!t) return std::nullopt;
    Hit hit;
    hit.t = *t;
    hit.point = ray.At(*t);
    hit.steps = lastSteps_;
    plan_.whole_.ActiveAt(hit.point, hit.active);
    return hit;
}

uint64_t ModelTracer::SphereFallbacks() const {
    uint64_t n = 0;
    for (const RayTracer& t : tracers_) n += t.SphereFallbacks();
    return n;
}

bool ModelTracer::Occluded(const Ray& ray, double tMin, double tMax) {
    return Intersect(ray, tMin, tMax).has_value();
}

std::optional<double> ModelTracer::Enter(const Part& part, const Ray& ray, double t, double tMax) {
    switch (part.op) {
        case TracePlan::Op::Field: {
            RayTracer& tracer = tracers_[part.field];
            const std::optional<Hit> hit = tracer.Intersect(ray, t, tMax);
            lastSteps_ += tracer.LastSteps();
            return hit ? std::optional<double>(hit->t) : std::nullopt;
        }
        case TracePlan::Op::Union: {  // the nearest child's entry
            std::optional<double> nearest;
            for (const Part& c : part.children)
                if (auto e = Enter(c, ray, t, nearest ? *nearest : tMax);
                    e && (!nearest || *e < *nearest))
                    nearest = e;
            return nearest;
        }
        case TracePlan::Op::Intersection: {
            std::vector<std::function<std::optional<double>(double)>> all;
            for (const Part& c : part.children)
                all.push_back([&, p = &c](double s) { return Enter(*p, ray, s, tMax); });
            return AllOf(all, ray, t, tMax);
        }
        case TracePlan::Op::Difference: {
            const Part& a = part.children[0];
            const Part& b = part.children[1];
            const std::vector<std::function<std::optional<double>(double)>> both = {
                [&](double s) { return Enter(a, ray, s, tMax); },
                [&](double s) { return Leave(b, ray, s, tMax); }};
            return AllOf(both, ray, t, tMax);
        }
    }
    return std::nullopt;
}

std::optional<double> ModelTracer::Leave(const Part& part, const Ray& ray, double t, double tMax) {
    switch (part.op) {
        case TracePlan::Op::Field: {
            RayTracer& tracer = tracers_[part.field];
            const std::optional<double> exit = tracer.Exit(ray, t, tMax);
            lastSteps_ += tracer.LastSteps();
            return exit;
        }
        case TracePlan::Op::Union: {  // outside every child at once
            std::vector<std::function<std::optional<double>(double)>> all;
            for (const Part& c : part.children)
                all.push_back([&, p = &c](double s) { return Leave(*p, ray, s, tMax); });
            return AllOf(all, ray, t, tMax);
        }
        case TracePlan::Op::Intersection: {  // the first child left
            std::optional<double> first;
            for (const Part& c : part.children)
                if (auto e = Leave(c, ray, t, first ? *first : tMax); e && (!first || *e < *first))
                    first = e;
            return first;
        }
        case TracePlan::Op::Difference: {  // leaving A or entering B
            std::optional<double> a = Leave(part.children[0], ray, t, tMax);
            std::optional<double> b = Enter(part.children[1], ray, t, a ? *a : tMax);
            if (a && b) return std::min(*a, *b);
            return a ? a : b;
        }
    }
    return std::nullopt;
}

// A condition found to hold from s on holds at s; one found at an earlier t may have stopped
// holding since, so each round asks again only those whose last answer is not the latest
// candidate. The condition that set a candidate is never asked again at it: its answer is its
// own surface point, exact to its tracer's tolerance, and asking again could only move it.
template <class Condition>
std::optional<double> ModelTracer::AllOf(const std::vector<Condition>& conditions, const Ray&,
                                         double t, double) {
    std::vector<double> holdsFrom(conditions.size(), -std::numeric_limits<double>::infinity());
    for (int round = 0; round < MaxRounds; ++round) {
        double latest = t;
        for (size_t i = 0; i < conditions.size(); ++i) {
            if (holdsFrom[i] != t) {
                const std::optional<double> s = conditions[i](t);
                if (!s) return std::nullopt;  // this one never holds again
                holdsFrom[i] = *s;
            }
            latest = std::max(latest, holdsFrom[i]);
        }
        if (latest == t) return t;  // every condition holds at t
        t = latest;
    }
    return t;
}

}  // namespace blobtex
