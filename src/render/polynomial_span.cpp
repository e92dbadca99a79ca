#include "blobtex/render/polynomial_span.h"

#include <algorithm>
#include <cmath>

#include "blobtex/blobtree/primitive.h"
#include "blobtex/math/bracketed_root.h"

namespace blobtex {

namespace {

constexpr int Degree = 6;
using Poly = double[Degree + 1];  // power basis, coefficient i of u^i

double Horner(const Poly p, double u) {
    double v = p[Degree];
    for (int i = Degree - 1; i >= 0; --i) v = v * u + p[i];
    return v;
}

// p += c · Σ_i k_i q^i for the quadratic q.
void AddComposed(Poly p, const double q[3], const double k[4], double c) {
    double q2[5] = {q[0] * q[0], 2 * q[0] * q[1], q[1] * q[1] + 2 * q[0] * q[2], 2 * q[1] * q[2],
                    q[2] * q[2]};
    double q3[7] = {0, 0, 0, 0, 0, 0, 0};
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 3; ++j) q3[i + j] += q2[i] * q[j];
    p[0] += c * k[0];
    for (int i = 0; i < 3; ++i) p[i] += c * k[1] * q[i];
    for (int i = 0; i < 5; ++i) p[i] += c * k[2] * q2[i];
    for (int i = 0; i < 7; ++i) p[i] += c * k[3] * q3[i];
}

// Bernstein coefficients on x ∈ [0, 1] of p(h x): b_j = Σ_{i ≤ j} C(j, i) / C(n, i) · p_i h^i.
void ToBernstein(const Poly p, double h, double b[Degree + 1]) {
    static const double binom[Degree + 1][Degree + 1] = {{1},
                                                         {1, 1},
                                                         {1, 2, 1},
                                                         {1, 3, 3, 1},
                                                         {1, 4, 6, 4, 1},
                                                         {1, 5, 10, 10, 5, 1},
                                                         {1, 6, 15, 20, 15, 6, 1}};
    double a[Degree + 1];
    double hp = 1;
    for (int i = 0; i <= Degree; ++i, hp *= h) a[i] = p[i] * hp;
    for (int j = 0; j <= Degree; ++j) {
        b[j] = 0;
        for (int i = 0; i <= j; ++i) b[j] += binom[j][i] / binom[Degree][i] * a[i];
    }
}

// The root on [x0, x1] (in u units) where g(x0) < 0 ≤ g(x1).
double Polish(const Poly g, double x0, double x1, double tolerance) {
    return IllinoisRoot(
        [&](double x) { return Horner(g, x); }, x0, x1, Horner(g, x0), Horner(g, x1),
        {.width = tolerance, .maxIterations = 100, .zero = 1e-9, .eitherSide = true});
}

// The first root of g on [lo, hi] (u units) from its Bernstein coefficients b there.
std::optional<double> FirstRootBernstein(const Poly g, const double b[Degree + 1], double lo,
                                         double hi, double tolerance, int depth) {
    if (b[0] >= 0) return lo;  // inside at the start
    int changes = 0;
    bool anyNonNegative = false;
    for (int j = 1; j <= Degree; ++j) {
        anyNonNegative |= b[j] >= 0;
        changes += (b[j] >= 0) != (b[j - 1] >= 0);
    }
    if (!anyNonNegative) return std::nullopt;  // convex hull below zero: no root
    // Exactly one root: polish it far below the sliver tolerance (polynomials are cheap).
    if (changes == 1 && b[Degree] >= 0) return Polish(g, lo, hi, 1e-5 * tolerance);
    if (hi - lo < tolerance || depth > 60) {
        // A near-tangent sliver thinner than the tolerance: a hit only if g reaches 0 here.
        const double mid = 0.5 * (lo + hi);
        if (Horner(g, mid) >= 0) return mid;
        return std::nullopt;
    }
    // de Casteljau at 1/2: left and right halves, searched front to back.
    double left[Degree + 1], right[Degree + 1], work[Degree + 1];
    std::copy(b, b + Degree + 1, work);
    for (int r = 0; r <= Degree; ++r) {
        left[r] = work[0];
        right[Degree - r] = work[Degree - r];
        for (int j = 0; j < Degree - r; ++j) work[j] = 0.5 * (work[j] + work[j + 1]);
    }
    const double mid = 0.5 * (lo + hi);
    if (auto r = FirstRootBernstein(g, left, lo, mid, tolerance, depth + 1)) return r;
    return FirstRootBernstein(g, right, mid, hi, tolerance, depth + 1);
}

}  // namespace

PolynomialSpans::PolynomialSpans(const CompiledField& field)
    : field_(field), iso_(field.Iso()), tolerance_(1e-7 * field.Size()) {}

bool PolynomialSpans::Applies(const std::vector<uint32_t>& active) const noexcept {
    for (uint32_t i : active)
        if (!field_.CapsuleOf(i).term) return false;
    return true;
}

std::optional<double> PolynomialSpans::FirstRoot(const Ray& ray, double a, double b,
                                                 const std::vector<uint32_t>& active,
                                                 std::vector<double>& cuts_) const {
    // A term in its own space sees the ray mapped there (same parameter t, another direction).
    const auto rayFor = [&](const CompiledField::CapsuleView& v) {
        if (!v.localFromWorld) return ray;
        return Ray{v.localFromWorld->Apply(ray.origin), v.localFromWorld->linear * ray.direction};
    };
    // Pieces: a line's distance switches form where the projection parameter crosses 0, 1.
    cuts_.clear();
    cuts_.push_back(a);
    cuts_.push_back(b);
    for (uint32_t i : active) {
        const CompiledField::CapsuleView view = field_.CapsuleOf(i);
        const CompiledField::CapsuleTerm& t = *view.term;
        if (t.IsPoint()) continue;
        const Ray r = rayFor(view);
        const Vec3& axis = t.ab;
        const double ll = glm::dot(axis, axis);
        const double du = glm::dot(r.direction, axis) / ll,
                     u0 = glm::dot(r.origin - t.a, axis) / ll;
        if (du == 0) continue;
        for (double tc : {(0 - u0) / du, (1 - u0) / du})
            if (tc > a && tc < b) cuts_.push_back(tc);
    }
    std::sort(cuts_.begin(), cuts_.end());
    EvaluationCounters& counters = ThreadEvaluationCounters();
    for (size_t k = 0; k + 1 < cuts_.size(); ++k) {
        const double t0 = cuts_[k], t1 = cuts_[k + 1];
        if (!(t1 > t0)) continue;
        const double tm = 0.5 * (t0 + t1);
        Poly g = {-iso_, 0, 0, 0, 0, 0, 0};
        for (uint32_t i : active) {
            const CompiledField::CapsuleView view = field_.CapsuleOf(i);
            const CompiledField::CapsuleTerm& t = *view.term;
            const Ray r = rayFor(view);
            const Vec3 o = r.At(t0);  // local parameter u = t - t0 keeps the powers small
            ++counters.fields;
            // r²(u) = |w + u d'|² with w, d' the offset and direction relative to the skeleton.
            Vec3 w = o - t.a, dd = r.direction;
            if (!t.IsPoint()) {
                const Vec3& axis = t.ab;
                const double ll = glm::dot(axis, axis);
                const double proj = glm::dot(r.At(tm) - t.a, axis) / ll;
                if (proj > 1) {
                    w = o - (t.a + t.ab);
                } else if (proj >= 0) {  // perpendicular part only
                    const Vec3 u = axis / std::sqrt(ll);
                    w -= glm::dot(w, u) * u;
                    dd -= glm::dot(dd, u) * u;
                }
            }
            const double q[3] = {glm::dot(w, w) * t.invRSq, 2 * glm::dot(w, dd) * t.invRSq,
                                 glm::dot(dd, dd) * t.invRSq};
            AddComposed(g, q, t.k, 1.0);  // the strength is folded into k
        }
        double bern[Degree + 1];
        ToBernstein(g, t1 - t0, bern);
        // Bernstein coefficients are on x = u / h; the search runs in u units.
        if (auto u = FirstRootBernstein(g, bern, 0, t1 - t0, tolerance_, 0)) return t0 + *u;
    }
    return std::nullopt;
}

}  // namespace blobtex
