#include "blobtex/render/model_tracer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "blobtex/blobtree/node_ref.h"
#include "blobtex/blobtree/sum_blend.h"
#include "blobtex/blobtree/sum_terms.h"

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
    if (role == NodeRole::Union || role == NodeRole::Intersection || role == NodeRole::Difference ||
        model.PowerSumExponent() || !model.SummedGroups().empty())
        root_ = Build(model, whole.Iso(), evaluator);
    if (root_.op == Op::Field && root_.powerSum == None) fields_.clear();  // trace the whole
}

TracePlan::Part TracePlan::Build(const Node& node, double iso, FieldEvaluator evaluator) {
    const NodeRole role = node.Role();
    bool open = role == NodeRole::Union;
    if (role == NodeRole::Intersection || (role == NodeRole::Difference && iso < 1)) {
        open = true;
        node.ForEachChild([&](const Node& c) { open = open && c.VanishesOutsideSupport(); });
    }
    Part part;
    if (const std::span<const std::vector<size_t>> groups = node.SummedGroups(); !groups.empty()) {
        // The largest of the groups' sums: a union of sums.
        std::vector<const Node*> children;
        node.ForEachChild([&](const Node& c) { children.push_back(&c); });
        part.op = Op::Union;
        for (const std::vector<size_t>& group : groups) {
            std::vector<std::unique_ptr<Node>> members;
            for (size_t i : group) members.push_back(std::make_unique<NodeRef>(*children[i]));
            sums_.push_back(std::make_unique<SumBlend>(std::move(members)));
            part.children.push_back(Build(*sums_.back(), iso, evaluator));
        }
        return part;
    }
    if (!open) {
        part.field = fields_.size();
        TracedField traced;
        traced.field = std::make_unique<CompiledField>(node, iso, evaluator);
        traced.spans = std::make_unique<PolynomialSpans>(*traced.field);
        fields_.push_back(std::move(traced));
        part.powerSum = AddPowerSum(node, iso, evaluator);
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

// F = (Σ max(F_i, 0)^n)^(1/n) ≥ T ⇔ Σ f_i^n ≥ T^n where each child is a point or line term
// with positive strength (f_i ≥ 0 inside its support, 0 outside): the children compiled as a
// plain sum give the terms, their BVH the spans, and PolynomialSpans the power sum.
size_t TracePlan::AddPowerSum(const Node& node, double iso, FieldEvaluator evaluator) {
    const std::optional<double> n = node.PowerSumExponent();
    if (!n || *n != std::floor(*n) || *n < 2 || *n > PolynomialSpans::MaxExponent ||
        evaluator != FieldEvaluator::Compiled)
        return None;
    // Each child must be one term: a plain sum would open a blend child into its own terms, and
    // the power of a sum is not the sum of the powers.
    bool single = true;
    std::vector<std::unique_ptr<Node>> children;
    node.ForEachChild([&](const Node& c) {
        single = single && SumTermCount(c) == 1;
        children.push_back(std::make_unique<NodeRef>(c));
    });
    if (!single) return None;
    auto sum = std::make_unique<SumBlend>(std::move(children));
    auto field = std::make_unique<CompiledField>(*sum, iso, evaluator);
    for (uint32_t i = 0; i < field->ItemCount(); ++i) {
        const CompiledField::CapsuleTerm* term = field->CapsuleOf(i).term;
        if (!term || !(term->k[0] > 0)) return None;  // not a term, or a carving one
    }
    TracedField traced;
    traced.spans = std::make_unique<PolynomialSpans>(*field, static_cast<int>(*n));
    traced.field = std::move(field);
    sums_.push_back(std::move(sum));
    fields_.push_back(std::move(traced));
    return fields_.size() - 1;
}

ModelTracer::ModelTracer(const TracePlan& plan, Intersector mode) : plan_(plan), mode_(mode) {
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

uint64_t ModelTracer::SumOverTracers(uint64_t (RayTracer::*count)() const) const {
    uint64_t n = 0;
    for (const RayTracer& t : tracers_) n += (t.*count)();
    return n;
}

bool ModelTracer::Occluded(const Ray& ray, double tMin, double tMax) {
    if (plan_.fields_.empty()) return tracers_[0].Occluded(ray, tMin, tMax);
    return Intersect(ray, tMin, tMax).has_value();
}

// Entering a union is entering its first child; leaving an intersection, leaving its first.
// Entering an intersection is being inside every child at once; leaving a union, outside every
// child. A difference A − B is entered where A is entered and B left, left where A is left or B
// entered.
std::optional<double> ModelTracer::Enter(const Part& part, const Ray& ray, double t, double tMax) {
    const auto enter = [&](const Part& c, double s, double until) {
        return Enter(c, ray, s, until);
    };
    switch (part.op) {
        case TracePlan::Op::Field: {
            const bool exact = mode_ == Intersector::Polynomial && part.powerSum != TracePlan::None;
            RayTracer& tracer = tracers_[exact ? part.powerSum : part.field];
            const std::optional<Hit> hit = tracer.Intersect(ray, t, tMax);
            lastSteps_ += tracer.LastSteps();
            return hit ? std::optional<double>(hit->t) : std::nullopt;
        }
        case TracePlan::Op::Union:
            return FirstOf(part.children, enter, t, tMax);
        case TracePlan::Op::Intersection:
            return AllOf(
                part.children.size(),
                [&](size_t i, double s) { return Enter(part.children[i], ray, s, tMax); }, t);
        case TracePlan::Op::Difference:
            return AllOf(
                2,
                [&](size_t i, double s) {
                    return i == 0 ? Enter(part.children[0], ray, s, tMax)
                                  : Leave(part.children[1], ray, s, tMax);
                },
                t);
    }
    return std::nullopt;
}

std::optional<double> ModelTracer::Leave(const Part& part, const Ray& ray, double t, double tMax) {
    const auto leave = [&](const Part& c, double s, double until) {
        return Leave(c, ray, s, until);
    };
    switch (part.op) {
        case TracePlan::Op::Field: {
            RayTracer& tracer = tracers_[part.field];
            const std::optional<double> exit = tracer.Exit(ray, t, tMax);
            lastSteps_ += tracer.LastSteps();
            return exit;
        }
        case TracePlan::Op::Union:
            return AllOf(
                part.children.size(),
                [&](size_t i, double s) { return Leave(part.children[i], ray, s, tMax); }, t);
        case TracePlan::Op::Intersection:
            return FirstOf(part.children, leave, t, tMax);
        case TracePlan::Op::Difference: {
            const std::optional<double> a = Leave(part.children[0], ray, t, tMax);
            const std::optional<double> b = Enter(part.children[1], ray, t, a ? *a : tMax);
            if (a && b) return std::min(*a, *b);
            return a ? a : b;
        }
    }
    return std::nullopt;
}

// Each part is searched only up to the first answer so far.
template <class Query>
std::optional<double> ModelTracer::FirstOf(const std::vector<Part>& parts, const Query& query,
                                           double t, double tMax) {
    std::optional<double> first;
    for (const Part& c : parts)
        if (const auto e = query(c, t, first ? *first : tMax); e && (!first || *e < *first))
            first = e;
    return first;
}

// A condition found to hold from s on holds at s; one found at an earlier t may have stopped
// holding since, so each round asks again only those whose last answer is not the latest
// candidate. The condition that set a candidate is never asked again at it: its answer is its
// own surface point, exact to its tracer's tolerance, and asking again could only move it.
template <class Condition>
std::optional<double> ModelTracer::AllOf(size_t count, const Condition& holdsFrom, double t) {
    constexpr size_t OnStack = 16;
    std::array<double, OnStack> small;
    std::vector<double> large(count > OnStack ? count : 0);
    double* from = count > OnStack ? large.data() : small.data();
    std::fill(from, from + count, -std::numeric_limits<double>::infinity());
    for (int round = 0; round < MaxRounds; ++round) {
        double latest = t;
        for (size_t i = 0; i < count; ++i) {
            if (from[i] != t) {
                const std::optional<double> s = holdsFrom(i, t);
                if (!s) return std::nullopt;  // this one never holds again
                from[i] = *s;
            }
            latest = std::max(latest, from[i]);
        }
        if (latest == t) return t;  // every condition holds at t
        t = latest;
    }
    return t;
}

}  // namespace blobtex
