// The exact fast path (what POV-Ray does for its blobs), the default intersector: where every
// active item is a capsule term of the compiled field — a point or line primitive with a
// polynomial kernel (soft, cubic), transforms folded in — and the ray is
// inside each one's support, r_i²(t) is a quadratic in t (for a line, piecewise: three pieces
// where the projection is clamped), so F(t) - T is a polynomial of degree ≤ 6. Its first root
// is isolated by Bernstein subdivision (the convex hull property proves pieces root-free;
// Descartes' rule of signs on the Bernstein coefficients proves a single root) and polished
// by the Illinois method to |F - T| < 1e-9. A poly-line's segments are capsule terms too: its
// field is the largest of theirs, so F ≥ T first where some choice of one segment per poly-line
// does, each choice a plain sum.
#pragma once

#include <optional>
#include <vector>

#include "blobtex/blobtree/compiled_field.h"
#include "blobtex/math/ray.h"

namespace blobtex {

class PolynomialSpans {
  public:
    // exponent n > 1: the field traced is not the sum of the items but their power sum
    // (Σ f_i^n)^(1/n), a Ricci blend of positive terms, whose F ≥ T is Σ f_i^n ≥ T^n: a
    // polynomial of degree 6n along the span.
    static constexpr int MaxExponent = 4;
    // A span over poly-line segments is solved once per choice of one segment of each
    // poly-line there; with more choices than this it is segment-traced.
    static constexpr size_t MaxPieceChoices = 64;
    explicit PolynomialSpans(const CompiledField& field, int exponent = 1);

    // Whether every item in `active` has a polynomial form along rays.
    bool Applies(const std::vector<uint32_t>& active) const noexcept;
    // The first t in [a, b] with F ≥ T, given the ray is inside the support of every active
    // item over [a, b] (exact supports). Adds one field evaluation per item and piece.
    // `cuts` is scratch space (one per thread).
    std::optional<double> FirstRoot(const Ray& ray, double a, double b,
                                    const std::vector<uint32_t>& active,
                                    std::vector<double>& cuts) const;

    // Whether FirstRootOfBound can answer over these items: CompiledField::HasSpanTerms, and
    // no more than MaxPieceChoices choices of poly-line segments.
    bool BoundsApply(const std::vector<uint32_t>& active) const noexcept;
    // The first t in [a, b] where Σ_terms c·f(term ray(t)) + above·u(1 - u) ≥ T, with
    // u = (t - a)/(b - a), each term counted only over its [lo, hi] and a poly-line's
    // segments as the largest of theirs: with the terms and allowance of
    // CompiledField::SpanTerms, an upper bound of F, so F < T before it — a step that segment
    // tracing can take where terms are seen through a warp or are rings. Exponent 1 only.
    // `start` gets the sum at a (F there, for the terms of SpanTerms). `inside`, past that
    // root, gets the first root of the lower bound Σ_terms c·f - below·u(1 - u), where F ≥ T,
    // or ∞ if it has none on [a, b]: the first crossing of T lies between the two.
    std::optional<double> FirstRootOfBound(const std::vector<CompiledField::SpanTerm>& terms,
                                           double a, double b,
                                           const CompiledField::SpanAllowance& allowance,
                                           std::vector<double>& cuts, double* start,
                                           double* inside = nullptr) const;
    int Exponent() const { return exponent_; }

  private:
    // The same for the sum of terms along their rays (or their power sum): `Terms` gives each
    // one's capsule term, its ray and (if Clipped) the interval it counts over.
    struct TermOnRay {
        const CompiledField::CapsuleTerm* term;  // null: `listed` is a ring's quadratic
        Ray ray;
        const CompiledField::SpanTerm* listed = nullptr;
    };
    struct ActiveTerms;
    struct ListedTerms;
    template <class Terms>
    std::optional<double> FirstRootOfTerms(const Terms& terms, double a, double b,
                                           const CompiledField::SpanAllowance& allowance,
                                           std::vector<double>& cuts, double* start,
                                           double* inside) const;
    // The same for a plain sum of the items (or their power sum).
    std::optional<double> FirstRootOfSum(const Ray& ray, double a, double b,
                                         const std::vector<uint32_t>& items,
                                         std::vector<double>& cuts) const;

    const CompiledField& field_;         // its capsule terms are the polynomial items
    double iso_, isoPower_, tolerance_;  // isoPower_: T^exponent_, for power sums
    int exponent_;
};

}  // namespace blobtex
