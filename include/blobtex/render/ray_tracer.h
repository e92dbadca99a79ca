// Ray–surface intersection with F = iso, exact up to stated tolerances (docs/architecture.md).
//
// With Intersector::Polynomial, spans whose active items are point and line primitives with a
// polynomial kernel are solved exactly instead (render/polynomial_span.h).
// The ray is walked in windows; the BVH gives the items whose supports each window crosses,
// and the window is cut into spans where that active set is fixed. Inside a span,
// *segment tracing* (Galin, Guérin, Paris, Peytavie 2020) steps by (T - F)/λ with λ a local
// Lipschitz bound of the active items over the step, or skips the step outright when their
// interval bound stays below T; *sphere tracing* uses the scene's global bound instead (the
// reference). With Intersector::Polynomial, a span of capsule and ring terms some of which are
// seen through a warp or are rings (no polynomial along the ray) also steps to the first root of
// an upper bound of F: each warped term on the chord of the ray's image, plus what the image can
// deviate from it, each ring on a quadratic below its r²/R² (CompiledField::SpanTerms,
// PolynomialSpans::FirstRootOfBound). That bound's slack is
// quadratic in the segment's length, so near a surface these *chord steps* converge
// quadratically where Lipschitz steps shrink by a constant factor each. Every step there ends
// where a bound says F ≤ T, and F at a step's start comes with its chord polynomial, so F itself
// is evaluated only after a step the least step length carried past that point, or where the
// lower bound (the same allowance subtracted) shows F ≥ T within that length of the step's end:
// the crossing is between, and the next chord reaches only to that point until then. A sign change
// is refined by the Illinois method until |F - T| < 1e-7 or the bracket is below 1e-6 of the scene
// size. Steps never fall below minStep = 1e-6 of the scene size: a sliver of surface thinner than
// that may be stepped over; nothing thicker is. Every ray's work is bounded: after StepBudget field
// evaluations in one query the rest of the ray is marched in even steps (MarchStep), counted as a
// budget fallback. One RayTracer per thread (it owns scratch buffers).
#pragma once

#include <optional>
#include <vector>

#include "blobtex/blobtree/compiled_field.h"
#include "blobtex/math/ray.h"
#include "blobtex/render/polynomial_span.h"

namespace blobtex {

enum class Intersector { Segment, Sphere, Polynomial };

struct Hit {
    double t = 0;
    Vec3 point{0};
    int steps = 0;                 // field evaluations along the ray (tracing + refinement)
    std::vector<uint32_t> active;  // the items active at the hit
};

class RayTracer {
  public:
    // `polynomial` is needed for Intersector::Polynomial (spans it does not apply to fall back
    // to segment tracing).
    RayTracer(const CompiledField& field, Intersector mode,
              const PolynomialSpans* polynomial = nullptr)
        : field_(field), mode_(mode), polynomial_(polynomial) {}

    // The first t in [tMin, tMax] with F(ray(t)) ≥ iso.
    std::optional<Hit> Intersect(const Ray& ray, double tMin, double tMax);
    // Whether any surface lies within [tMin, tMax] (shadow rays).
    bool Occluded(const Ray& ray, double tMin, double tMax);
    // The first t in [tMin, tMax] with F(ray(t)) < iso: where a ray inside the surface leaves
    // it (tMin itself when it starts outside), or nothing if it is inside all along. Segment
    // tracing on F - iso from above.
    std::optional<double> Exit(const Ray& ray, double tMin, double tMax);

    int LastSteps() const { return lastSteps_; }
    // Windows (BVH queries) of the last Intersect.
    int LastWindows() const { return lastWindows_; }
    // Rays on which sphere tracing used up its step budget and finished by segment tracing.
    uint64_t SphereFallbacks() const { return sphereFallbacks_; }

    // Sphere tracing steps by the scene's global Lipschitz bound: near a surface it crawls.
    // After this many steps on one ray the rest of the ray is segment-traced (the same
    // surface, found with local bounds), so the reference stays exact and bounded.
    static constexpr int SphereStepBudget = 4096;
    // Segment tracing needs few steps except where a ray runs along a surface with loose
    // bounds, where its steps can shrink to minStep: about 10^6 over a scene. After this many
    // evaluations in one query the rest of the ray is marched in even steps of MarchStep() (a
    // sign change is still refined exactly; a part of the surface thinner than the step may be
    // missed), so no ray costs more than about StepBudget + 7 400 evaluations.
    static constexpr int StepBudget = 1 << 15;
    // Rays (queries) that used up StepBudget and were finished by marching.
    uint64_t BudgetFallbacks() const { return budgetFallbacks_; }
    // A smaller budget (tests, the fuzz harness).
    void SetStepBudget(int budget) { stepBudget_ = budget; }
    // The marching step: 1/4096 of the scene's size (a ray crosses the bounds in ≤ 7 100).
    double MarchStep() const;

  private:
    // Searches one span with a fixed active set; on a hit fills hit_.
    bool TraceSpan(const Ray& ray, double a, double b, const std::vector<uint32_t>& active);
    // Segment tracing with chord steps (see above) over a span of capsule and ring terms.
    bool TraceChordSpan(const Ray& ray, double a, double b, const std::vector<uint32_t>& active);
    // Whether F ≥ T at ray(t) (counted); if so, fills hit_ there.
    bool ProbeInside(const Ray& ray, double t, const std::vector<uint32_t>& active);
    // F at the start of a span when it is known without evaluating it.
    std::optional<double> StartValue(double a) const;
    // Where this query has spent its budget, true (and counted once) from then on.
    bool OverBudget();
    double Refine(const Ray& ray, double ta, double fa, double tb, double fb,
                  const std::vector<uint32_t>& active);

    const CompiledField& field_;
    Intersector mode_;
    const PolynomialSpans* polynomial_;
    std::vector<Bvh::Crossing> crossings_;
    std::vector<double> cuts_, cuts2_;
    std::vector<uint32_t> active_;
    std::vector<CompiledField::SpanTerm> spanTerms_;
    CompiledField::SpanAllowance allowance_;
    Hit hit_;
    int lastSteps_ = 0, lastWindows_ = 0;
    uint64_t sphereFallbacks_ = 0;
    bool sphereSpent_ = false;  // this ray's sphere steps are used up
    bool anyHit_ = false;       // Occluded: any point with F ≥ T will do, not the first
    int stepBudget_ = StepBudget;
    uint64_t budgetFallbacks_ = 0;
    bool marching_ = false;  // this query's step budget is used up
    // Where the last segment-traced span of this ray ended and F there; where the last span
    // of any kind ended.
    double lastT_ = 0, lastF_ = 0, lastEnd_ = 0;
};

}  // namespace blobtex
