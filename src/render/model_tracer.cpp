#include "blobtex/render/model_tracer.h"

namespace blobtex {

TracePlan::TracePlan(const Node& model, const CompiledField& whole, const PolynomialSpans& spans,
                     FieldEvaluator evaluator)
    : whole_(whole), wholeSpans_(spans) {
    if (model.Role() == NodeRole::Union) AddParts(model, whole.Iso(), evaluator);
}

// max(max(a, b), c) = max(a, b, c): unions below unions are opened too.
void TracePlan::AddParts(const Node& node, double iso, FieldEvaluator evaluator) {
    node.ForEachChild([&](const Node& child) {
        if (child.Role() == NodeRole::Union) {
            AddParts(child, iso, evaluator);
            return;
        }
        Part part;
        part.field = std::make_unique<CompiledField>(child, iso, evaluator);
        part.spans = std::make_unique<PolynomialSpans>(*part.field);
        parts_.push_back(std::move(part));
    });
}

ModelTracer::ModelTracer(const TracePlan& plan, Intersector mode) : plan_(plan) {
    if (plan.parts_.empty()) {
        tracers_.emplace_back(plan.whole_, mode, &plan.wholeSpans_);
        return;
    }
    tracers_.reserve(plan.parts_.size());
    for (const TracePlan::Part& part : plan.parts_)
        tracers_.emplace_back(*part.field, mode, part.spans.get());
}

std::optional<Hit> ModelTracer::Intersect(const Ray& ray, double tMin, double tMax) {
    if (plan_.parts_.empty()) {
        std::optional<Hit> hit = tracers_[0].Intersect(ray, tMin, tMax);
        lastSteps_ = tracers_[0].LastSteps();
        return hit;
    }
    // The nearest of the parts' first hits; each part is searched only up to the nearest hit
    // so far.
    std::optional<Hit> nearest;
    lastSteps_ = 0;
    for (RayTracer& tracer : tracers_) {
        std::optional<Hit> hit = tracer.Intersect(ray, tMin, nearest ? nearest->t : tMax);
        lastSteps_ += tracer.LastSteps();
        if (hit && (!nearest || hit->t < nearest->t)) nearest = std::move(hit);
    }
    if (nearest) plan_.whole_.ActiveAt(nearest->point, nearest->active);
    return nearest;
}

bool ModelTracer::Occluded(const Ray& ray, double tMin, double tMax) {
    for (RayTracer& tracer : tracers_)
        if (tracer.Occluded(ray, tMin, tMax)) return true;
    return false;
}

}  // namespace blobtex
