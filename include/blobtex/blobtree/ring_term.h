// A circle primitive whose kernel profile is a cubic in s = r²/R² (soft objects, the cubic
// kernel) with positive strength, in world space, as the ray tracer's chord steps bound it.
//
// With w = p - centre, h = w·n its height over the plane and ρ = |w - h n| its distance from
// the axis, the squared distance to the circle of radius a is
//   r² = h² + (ρ - a)² = |w|² + a² - 2aρ.
// Along a ray |w|² is a quadratic in t; ρ = |m + t e| (m, e the in-plane parts of the offset
// and the direction) is not, but it is convex, being the norm of an affine function of t. Over a
// step [t0, t1] its chord lies above it, so
//   s(t) ≥ S(t) = (|w(t)|² + a² - 2a·chord(t)) / R²,
// a quadratic in t, equal to s at both ends. The profile h falls on (-∞, 1] (checked when the
// term is made) and h(1) = 0, so where S ≤ 1 the cubic h(S) is an upper bound of the field, and
// where S > 1 the field is 0: the term counts only over the interval where S ≤ 1. The chord
// exceeds ρ by at most max ρ''/2 · (t - t0)(t1 - t) with ρ'' = |e_⊥|²/ρ ≤ |e|²/ρ_min, ρ_min
// the step's least distance from the axis; so S is within a|e|²/(ρ_min R²)·(t - t0)(t1 - t) of s,
// and times the profile's largest slope over the values S takes, that bounds h(S) - f from
// above: the allowance of the lower bound, second order in the step's length.
#pragma once

#include <cmath>
#include <optional>

#include "blobtex/blobtree/node.h"
#include "blobtex/math/affine.h"
#include "blobtex/math/ray.h"
#include "blobtex/skeleton/circle.h"

namespace blobtex {

class Primitive;

struct RingTerm {
    Vec3 center{0}, normal{0, 1, 0}, seam{1, 0, 0};
    double circleRadius = 0, radius = 0, invRSq = 0;
    double k[4] = {0, 0, 0, 0};  // c·h(s) = Σ k_i s^i for s < 1, the strength folded in
    double peak = 0;             // the distance where |df/dr| peaks
    double lipschitz = 0;        // |c| max |df/dr|
    // Whether ChordAlong's bounds hold: a positive strength and a profile falling on (-∞, 1]
    // to 0 at 1.
    bool chordBounds = false;

    RingForm Form() const { return {center, normal, seam, circleRadius, radius}; }
    // The squared distance to the circle over R², and c·h of it.
    double Scaled(const Vec3& p) const noexcept {
        const Vec3 w = p - center;
        const double h = glm::dot(w, normal);
        const Vec3 m = w - h * normal;
        const double rho = std::sqrt(glm::dot(m, m)) - circleRadius;
        return (h * h + rho * rho) * invRSq;
    }
    double Value(const Vec3& p) const noexcept {
        const double s = Scaled(p);
        return s >= 1 ? 0.0 : k[0] + s * (k[1] + s * (k[2] + s * k[3]));
    }
    SkeletonQuery Nearest(const Vec3& p) const noexcept { return RingNearest(Form(), p); }
    // c·f (Value's arithmetic) and its gradient 2 c h'(s) (p - closest)/R².
    FieldSample Sample(const Vec3& p) const noexcept {
        const double s = Scaled(p);
        if (s >= 1) return {};
        const Vec3 offset = p - Nearest(p).closest;
        const double value = k[0] + s * (k[1] + s * (k[2] + s * k[3]));
        const double slope = k[1] + s * (2 * k[2] + s * (3 * k[3]));
        return {value, (slope * 2 * invRSq) * offset};
    }

    // S over [t0, t1] of the ray as q[0] + q[1] u + q[2] u², u = t - t0; [lo, hi] where S ≤ 1
    // (empty: lo > hi, the term is 0 over the step); `allowance` A with
    //   c·h(S(t)) - A·v(1 - v) ≤ f(ray(t)) ≤ c·h(S(t)),  v = (t - t0)/(t1 - t0),
    // over [lo, hi] ∩ [t0, t1], and f = 0 elsewhere on the step. False where the step comes within
    // a rounding error of the axis (ρ is not smooth there).
    struct Chord {
        double q[3] = {0, 0, 0};
        double lo = 0, hi = 0;
        double allowance = 0;
    };
    bool ChordAlong(const Ray& ray, double t0, double t1, Chord* out) const noexcept;

    // [t0, t1] narrowed to where the ray is inside both the slab |h| < R and the cylinder
    // ρ < a + R, which hold the torus; false if that is empty.
    bool ClipToHull(const Ray& ray, double* t0, double* t1) const noexcept;
};

// The primitive's ring term under worldFromLocal, a similarity of uniform scale σ > 0 (so that
// lengths in world are those in local over σ), or nothing when its skeleton is no ring or its
// profile no cubic.
std::optional<RingTerm> MakeRingTerm(const Primitive& primitive, const Affine& worldFromLocal,
                                     double sigma);

}  // namespace blobtex
