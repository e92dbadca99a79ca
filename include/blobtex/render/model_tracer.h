// The ray's first meeting with the model, traced the way the top of the model is built. A
// union's field is max F_i, which reaches T exactly where the first of its children does, so
// the first hit of a union is the nearest of its children's first hits: each child is traced
// through a compiled field of its own — its own BVH, its own exact polynomial spans — instead
// of the union being one opaque item whose bounds mix every child. Below the top unions (and
// for a model without one) the compiled field is traced as a whole, as RayTracer does.
//
// TracePlan is built once per render and shared by the threads; each thread owns a
// ModelTracer (scratch buffers, one RayTracer per traced part).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "blobtex/render/ray_tracer.h"

namespace blobtex {

class TracePlan {
  public:
    // `whole` and `spans` are the model's compiled field and its polynomial spans (the
    // shading uses them too); a model without a union at the top is traced through them.
    TracePlan(const Node& model, const CompiledField& whole, const PolynomialSpans& spans,
              FieldEvaluator evaluator);

    // How many fields are traced separately (1: the whole model).
    size_t PartCount() const { return parts_.empty() ? 1 : parts_.size(); }

  private:
    friend class ModelTracer;
    struct Part {
        std::unique_ptr<CompiledField> field;
        std::unique_ptr<PolynomialSpans> spans;
    };
    void AddParts(const Node& node, double iso, FieldEvaluator evaluator);

    const CompiledField& whole_;
    const PolynomialSpans& wholeSpans_;
    std::vector<Part> parts_;  // the children of the top unions, flattened; empty: the whole
};

class ModelTracer {
  public:
    ModelTracer(const TracePlan& plan, Intersector mode);

    // The first t in [tMin, tMax] with F(ray(t)) ≥ iso; Hit::active holds the items of the
    // whole model's compiled field that are active at the hit.
    std::optional<Hit> Intersect(const Ray& ray, double tMin, double tMax);
    bool Occluded(const Ray& ray, double tMin, double tMax);
    // Field evaluations of the last Intersect, over every part traced.
    int LastSteps() const { return lastSteps_; }

  private:
    const TracePlan& plan_;
    std::vector<RayTracer> tracers_;  // one per part (or the whole)
    int lastSteps_ = 0;
};

}  // namespace blobtex
