// The ray's first meeting with the model, traced the way the top of the model is built, so
// that each part is traced through a compiled field of its own — its own BVH, its own exact
// polynomial spans — instead of the whole CSG tree being one opaque item whose bounds mix
// every child:
//   union         max F_i ≥ T where some child is inside: the nearest of the children's hits;
//   intersection  min F_i ≥ T where every child is inside;
//   difference    min(F_1, 1 - F_2) ≥ T where F_1 ≥ T and F_2 < 1 - T: inside the first
//                 child and outside the second's surface at iso 1 - T.
// Each part answers "where does the ray next enter me" and "where does it next leave me"; a
// conjunction (intersection, difference) walks the entries of its parts until all hold at
// once. A controlled blend, max over cliques K of Σ_{i∈K} F_i, is a union of its cliques'
// sums, each traced as a plain sum. A Ricci blend of integer n ≤ 4 over point and line children (at
// the top or as such a part) is entered by the exact polynomial spans of its children's power sum,
// Σ f_i^n ≥ T^n, with the polynomial intersector. Below the top CSG nodes (and for a model without
// one) the compiled field is traced as a whole, as RayTracer does. Intersections and differences
// are opened only where their children's fields vanish outside their supports and, for differences,
// the iso is below 1 (so that far from B, F_2 = 0 < 1 - T).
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
    // shading uses them too); a model without a CSG node at the top is traced through them.
    TracePlan(const Node& model, const CompiledField& whole, const PolynomialSpans& spans,
              FieldEvaluator evaluator);

    // How many fields are traced separately (1: the whole model).
    size_t PartCount() const { return fields_.empty() ? 1 : fields_.size(); }

  private:
    friend class ModelTracer;
    enum class Op { Field, Union, Intersection, Difference };
    static constexpr size_t None = SIZE_MAX;
    struct Part {
        Op op = Op::Field;
        size_t field = 0;  // Field: index into fields_ (and the thread's tracers)
        // Field: its power-sum form (its children as terms, spans of their power sum), or None.
        size_t powerSum = None;
        std::vector<Part> children;
    };
    struct TracedField {
        std::unique_ptr<CompiledField> field;
        std::unique_ptr<PolynomialSpans> spans;
    };
    Part Build(const Node& node, double iso, FieldEvaluator evaluator);
    // The power-sum form of a Ricci blend of point and line children, or None.
    size_t AddPowerSum(const Node& node, double iso, FieldEvaluator evaluator);

    const CompiledField& whole_;
    const PolynomialSpans& wholeSpans_;
    Part root_;
    std::vector<TracedField> fields_;          // empty: the whole model is one part
    std::vector<std::unique_ptr<Node>> sums_;  // the children of power sums, as plain sums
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
    // Over every part's tracer (RayTracer::SphereFallbacks).
    uint64_t SphereFallbacks() const { return SumOverTracers(&RayTracer::SphereFallbacks); }
    // Over every part's tracer (RayTracer::BudgetFallbacks).
    uint64_t BudgetFallbacks() const { return SumOverTracers(&RayTracer::BudgetFallbacks); }
    // Every part's tracer's (RayTracer::SetStepBudget).
    void SetStepBudget(int budget) {
        for (RayTracer& t : tracers_) t.SetStepBudget(budget);
    }

  private:
    using Part = TracePlan::Part;
    uint64_t SumOverTracers(uint64_t (RayTracer::*count)() const) const;
    // The first t in [t, tMax] inside (entering) or outside (leaving) the part.
    std::optional<double> Enter(const Part& part, const Ray& ray, double t, double tMax);
    std::optional<double> Leave(const Part& part, const Ray& ray, double t, double tMax);
    // The first of the parts' answers to query(part, t, tMax) (Enter or Leave).
    template <class Query>
    std::optional<double> FirstOf(const std::vector<Part>& parts, const Query& query, double t,
                                  double tMax);
    // The first t' ≥ t at which all `count` conditions hold; holdsFrom(i, s) is condition i's
    // first t ≥ s, or nothing if it never holds again.
    template <class Condition>
    std::optional<double> AllOf(size_t count, const Condition& holdsFrom, double t);

    const TracePlan& plan_;
    Intersector mode_;
    std::vector<RayTracer> tracers_;  // one per traced field (or the whole model)
    int lastSteps_ = 0;
};

}  // namespace blobtex
