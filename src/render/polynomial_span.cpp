#include "blobtex/render/polynomial_span.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "blobtex/blobtree/primitive.h"
#include "blobtex/core/error.h"
#include "blobtex/math/bracketed_root.h"

namespace blobtex {

namespace {

// One term's field along a span piece: c·f(s(u)) with s quadratic in u, degree 6.
constexpr int TermDegree = 6;
template <int D>
using Poly = std::array<double, D + 1>;  // power basis, coefficient i of u^i

template <int D>
double Horner(const Poly<D>& p, double u) {
    double v = p[D];
    for (int i = D - 1; i >= 0; --i) v = v * u + p[i];
    return v;
}

// p += c · Σ_i k_i q^i for the quadratic q.
void AddComposed(Poly<TermDegree>& p, const double q[3], const double k[4], double c) {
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

// C(n, k) as a double (exact for the degrees used here).
constexpr double Binomial(int n, int k) {
    double c = 1;
    for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
    return c;
}

// C(j, i) / C(D, i) for i ≤ j ≤ D, at compile time: computed in the loop below they were most
// of a Ricci render's time (two binomials, each a loop of divisions, per coefficient pair).
template <int D>
constexpr std::array<std::array<double, D + 1>, D + 1> BernsteinWeights() {
    std::array<std::array<double, D + 1>, D + 1> w{};
    for (int j = 0; j <= D; ++j)
        for (int i = 0; i <= j; ++i) w[j][i] = Binomial(j, i) / Binomial(D, i);
    return w;
}
template <int D>
constexpr auto BernsteinWeightTable = BernsteinWeights<D>();

// Bernstein coefficients on x ∈ [0, 1] of p(h x): b_j = Σ_{i ≤ j} C(j, i) / C(n, i) · p_i h^i.
template <int D>
void ToBernstein(const Poly<D>& p, double h, Poly<D>& b) {
    Poly<D> a;
    double hp = 1;
    for (int i = 0; i <= D; ++i, hp *= h) a[i] = p[i] * hp;
    const auto& w = BernsteinWeightTable<D>;
    for (int j = 0; j <= D; ++j) {
        b[j] = 0;
        for (int i = 0; i <= j; ++i) b[j] += w[j][i] * a[i];
    }
}

// The root on [x0, x1] (in u units) where g(x0) < 0 ≤ g(x1).
template <int D>
double Polish(const Poly<D>& g, double x0, double x1, double tolerance) {
    return IllinoisRoot(
        [&](double x) { return Horner<D>(g, x); }, x0, x1, Horner<D>(g, x0), Horner<D>(g, x1),
        {.width = tolerance, .maxIterations = 100, .zero = 1e-9, .eitherSide = true});
}

// The first root of g on [lo, hi] (u units) from its Bernstein coefficients b there.
template <int D>
std::optional<double> FirstRootBernstein(const Poly<D>& g, const Poly<D>& b, double lo, double hi,
                                         double tolerance, int depth) {
    if (b[0] >= 0) return lo;  // inside at the start
    int changes = 0;
    bool anyNonNegative = false;
    for (int j = 1; j <= D; ++j) {
        anyNonNegative |= b[j] >= 0;
        changes += (b[j] >= 0) != (b[j - 1] >= 0);
    }
    if (!anyNonNegative) return std::nullopt;  // convex hull below zero: no root
    // Exactly one root: polish it far below the sliver tolerance (polynomials are cheap).
    if (changes == 1 && b[D] >= 0) return Polish<D>(g, lo, hi, 1e-5 * tolerance);
    if (hi - lo < tolerance || depth > 60) {
        // A near-tangent sliver thinner than the tolerance: a hit only if g reaches 0 here.
        const double mid = 0.5 * (lo + hi);
        if (Horner<D>(g, mid) >= 0) return mid;
        return std::nullopt;
    }
    // de Casteljau at 1/2: left and right halves, searched front to back.
    Poly<D> left, right, work = b;
    for (int r = 0; r <= D; ++r) {
        left[r] = work[0];
        right[D - r] = work[D - r];
        for (int j = 0; j < D - r; ++j) work[j] = 0.5 * (work[j] + work[j + 1]);
    }
    const double mid = 0.5 * (lo + hi);
    if (auto r = FirstRootBernstein<D>(g, left, lo, mid, tolerance, depth + 1)) return r;
    return FirstRootBernstein<D>(g, right, mid, hi, tolerance, depth + 1);
}

// Σ_i p_i^n - T^n (isoPower = T^n), of degree 6n: a power-sum (Ricci) blend of terms that are all
// positive on the piece, where F ≥ T ⇔ Σ f_i^n ≥ T^n. Its first root on [0, h].
template <int N>
std::optional<double> FirstPowerSumRoot(const std::vector<Poly<TermDegree>>& terms, double isoPower,
                                        double h, double tolerance) {
    constexpr int D = TermDegree * N;
    Poly<D> g{};
    for (const Poly<TermDegree>& p : terms) {
        Poly<D> power{};  // p^N by repeated multiplication
        power[0] = 1;
        for (int k = 0; k < N; ++k) {
            Poly<D> next{};
            for (int i = 0; i <= TermDegree * k; ++i)
                for (int j = 0; j <= TermDegree; ++j) next[i + j] += power[i] * p[j];
            power = next;
        }
        for (int i = 0; i <= D; ++i) g[i] += power[i];
    }
    g[0] -= isoPower;  // T^N
    Poly<D> bern;
    ToBernstein<D>(g, h, bern);
    return FirstRootBernstein<D>(g, bern, 0, h, tolerance, 0);
}

// Scratch lists per thread, touched only where they are needed; one per use (Slot), so that
// none is in use twice at once.
enum class Slot { PowerSums, Choice, Order, SegmentPolys, SegmentOrder, SegmentChoice };
template <Slot S, class T>
std::vector<T>& ThreadScratch() {
    thread_local std::vector<T> list;
    return list;
}
// Power sums keep one polynomial per term; a span over poly-lines orders its items by poly-line
// and picks a choice of them; a piece of chord bounds keeps its segments' polynomials, their
// order by poly-line and a choice of them.
using SegmentPoly = std::pair<uint32_t, Poly<TermDegree>>;

// The number of ways to pick one segment of each poly-line in `active` (1 with none), or 0
// when there are more than `limit` (or more poly-lines than the count can follow).
size_t PieceChoices(const CompiledField& field, const std::vector<uint32_t>& active, size_t limit) {
    std::array<std::pair<uint32_t, size_t>, 4> groups{};
    size_t groupCount = 0;
    for (uint32_t i : active) {
        const uint32_t g = field.PieceGroup(i);
        if (g == 0) continue;
        size_t k = 0;
        while (k < groupCount && groups[k].first != g) ++k;
        if (k == groupCount) {
            if (groupCount == groups.size()) return 0;
            groups[groupCount++] = {g, 0};
        }
        ++groups[k].second;
    }
    size_t choices = 1;
    for (size_t k = 0; k < groupCount; ++k) {
        choices *= groups[k].second;
        if (choices > limit) return 0;
    }
    return choices;
}

// Calls visit(chosen) once for each choice of one segment of each poly-line: `order` holds
// the terms sorted by their poly-line group(x) (0 for none); every choice holds the terms of
// no poly-line first. At most 4 poly-lines (PieceChoices).
template <class T, class Group, class Visit>
void ForEachPieceChoice(const std::vector<T>& order, std::vector<T>& chosen, const Group& group,
                        const Visit& visit) {
    size_t firstPiece = 0;
    while (firstPiece < order.size() && group(order[firstPiece]) == 0) ++firstPiece;
    std::array<std::pair<size_t, size_t>, 4> runs{};  // [begin, end) in `order` per poly-line
    size_t runCount = 0;
    for (size_t k = firstPiece; k < order.size(); ++k) {
        if (k == firstPiece || group(order[k]) != group(order[k - 1])) {
            BLOBTEX_CHECK(runCount < runs.size());
            runs[runCount++] = {k, k};
        }
        ++runs[runCount - 1].second;
    }
    // Choice c picks digit c_r of poly-line r.
    size_t choices = 1;
    for (size_t r = 0; r < runCount; ++r) choices *= runs[r].second - runs[r].first;
    for (size_t c = 0; c < choices; ++c) {
        chosen.assign(order.begin(), order.begin() + static_cast<long>(firstPiece));
        size_t digits = c;
        for (size_t r = 0; r < runCount; ++r) {
            const size_t n = runs[r].second - runs[r].first;
            chosen.push_back(order[runs[r].first + digits % n]);
            digits /= n;
        }
        visit(chosen);
    }
}

}  // namespace

PolynomialSpans::PolynomialSpans(const CompiledField& field, int exponent)
    : field_(field),
      iso_(field.Iso()),
      isoPower_(std::pow(field.Iso(), exponent)),
      tolerance_(1e-7 * field.Size()),
      exponent_(exponent) {
    BLOBTEX_CHECK(exponent >= 1 && exponent <= MaxExponent);
}

bool PolynomialSpans::Applies(const std::vector<uint32_t>& active) const noexcept {
    bool pieces = false;
    for (uint32_t i : active) {
        if (!field_.CapsuleOf(i).term) return false;
        if (const uint32_t g = field_.PieceGroup(i)) {
            // F ≥ T with F = S + max_i P_i is "S + P_i ≥ T for some i"; a least (negative
            // strength), or a power of it, has no such form.
            if (!field_.PieceGroupTakesMax(g) || exponent_ > 1) return false;
            pieces = true;
        }
    }
    return !pieces || PieceChoices(field_, active, MaxPieceChoices) > 0;
}

bool PolynomialSpans::BoundsApply(const std::vector<uint32_t>& active) const noexcept {
    return exponent_ == 1 && field_.HasSpanTerms(active) &&
           PieceChoices(field_, active, MaxPieceChoices) > 0;
}

// F = S + Σ_poly-lines max_i P_i reaches T first where some choice of one segment per poly-line
// does (the largest of functions reaches T where one of them does): the least of the choices'
// first roots, each a plain sum, searched only before the best so far.
std::optional<double> PolynomialSpans::FirstRoot(const Ray& ray, double a, double b,
                                                 const std::vector<uint32_t>& active,
                                                 std::vector<double>& cuts) const {
    bool pieces = false;
    for (uint32_t i : active) pieces = pieces || field_.PieceGroup(i) != 0;
    if (!pieces) return FirstRootOfSum(ray, a, b, active, cuts);
    std::vector<uint32_t>& order = ThreadScratch<Slot::Order, uint32_t>();
    order.assign(active.begin(), active.end());
    std::stable_sort(order.begin(), order.end(), [&](uint32_t x, uint32_t y) {
        return field_.PieceGroup(x) < field_.PieceGroup(y);
    });
    std::optional<double> first;
    ForEachPieceChoice(
        order, ThreadScratch<Slot::Choice, uint32_t>(),
        [&](uint32_t i) { return field_.PieceGroup(i); },
        [&](const std::vector<uint32_t>& chosen) {
            if (const std::optional<double> t =
                    FirstRootOfSum(ray, a, first ? *first : b, chosen, cuts))
                first = t;
        });
    return first;
}

// The active items as terms along the ray: each one's ray mapped into its own space on the
// fly (a list of copies cost the plain spans 1-3 % of their instructions), inside its support
// all along.
struct PolynomialSpans::ActiveTerms {
    const CompiledField& field;
    const Ray& ray;
    const std::vector<uint32_t>& active;
    size_t size() const { return active.size(); }
    TermOnRay operator[](size_t k) const {
        const CompiledField::CapsuleView view = field.CapsuleOf(active[k]);
        const Affine* m = view.localFromWorld;
        return {view.term, m ? Ray{m->Apply(ray.origin), m->linear * ray.direction} : ray};
    }
    static constexpr bool Clipped = false;
    double Lo(size_t) const { return 0; }
    double Hi(size_t) const { return 0; }
};

// The span terms of CompiledField::SpanTerms, each counted only over its [lo, hi], with an
// allowance (only these have one, and a start value asked for).
struct PolynomialSpans::ListedTerms {
    const std::vector<CompiledField::SpanTerm>& terms;
    size_t size() const { return terms.size(); }
    TermOnRay operator[](size_t k) const { return {terms[k].term, terms[k].ray, &terms[k]}; }
    static constexpr bool Clipped = true;
    double Lo(size_t k) const { return terms[k].lo; }
    double Hi(size_t k) const { return terms[k].hi; }
};

std::optional<double> PolynomialSpans::FirstRootOfSum(const Ray& ray, double a, double b,
                                                      const std::vector<uint32_t>& active,
                                                      std::vector<double>& cuts) const {
    return FirstRootOfTerms(ActiveTerms{field_, ray, active}, a, b, {}, cuts, nullptr, nullptr);
}

std::optional<double> PolynomialSpans::FirstRootOfBound(
    const std::vector<CompiledField::SpanTerm>& terms, double a, double b,
    const CompiledField::SpanAllowance& allowance, std::vector<double>& cuts, double* start,
    double* inside) const {
    BLOBTEX_CHECK(exponent_ == 1);
    return FirstRootOfTerms(ListedTerms{terms}, a, b, allowance, cuts, start, inside);
}

template <class Terms>
std::optional<double> PolynomialSpans::FirstRootOfTerms(
    const Terms& terms, double a, double b, const CompiledField::SpanAllowance& allowance,
    std::vector<double>& cuts_, double* start, double* inside) const {
    // Pieces: a line's distance switches form where the projection parameter crosses 0, 1; a
    // term starts or stops counting where its ray enters or leaves its support.
    cuts_.clear();
    cuts_.push_back(a);
    cuts_.push_back(b);
    const auto cutAt = [&](double tc) {
        if (tc > a && tc < b) cuts_.push_back(tc);
    };
    for (size_t k = 0; k < terms.size(); ++k) {
        if constexpr (Terms::Clipped) {
            cutAt(terms.Lo(k));
            cutAt(terms.Hi(k));
        }
        const auto [term, r, listed] = terms[k];
        if (!term) continue;  // a ring's quadratic has one form
        const CompiledField::CapsuleTerm& t = *term;
        if (t.IsPoint()) continue;
        const Vec3& axis = t.ab;
        const double ll = glm::dot(axis, axis);
        const double du = glm::dot(r.direction, axis) / ll,
                     u0 = glm::dot(r.origin - t.a, axis) / ll;
        if (du == 0) continue;
        cutAt((0 - u0) / du);
        cutAt((1 - u0) / du);
    }
    std::sort(cuts_.begin(), cuts_.end());
    EvaluationCounters& counters = ThreadEvaluationCounters();
    if (inside) *inside = std::numeric_limits<double>::infinity();
    std::optional<double> root;  // the upper bound's, once found
    // Power sums keep one polynomial per term (scratch per thread, touched only for them).
    std::vector<Poly<TermDegree>>* powers =
        exponent_ > 1 ? &ThreadScratch<Slot::PowerSums, Poly<TermDegree>>() : nullptr;
    // A poly-line's segments counted on a piece, each with its polynomial there.
    std::vector<SegmentPoly>& segments = ThreadScratch<Slot::SegmentPolys, SegmentPoly>();
    for (size_t k = 0; k + 1 < cuts_.size(); ++k) {
        const double t0 = cuts_[k], t1 = cuts_[k + 1];
        if (!(t1 > t0)) continue;
        const double tm = 0.5 * (t0 + t1);
        Poly<TermDegree> g = {-iso_, 0, 0, 0, 0, 0, 0};
        if (powers) powers->clear();
        segments.clear();
        for (size_t j = 0; j < terms.size(); ++j) {
            if constexpr (Terms::Clipped)
                if (!(terms.Lo(j) <= tm && tm <= terms.Hi(j))) continue;
            const auto [term, r, listed] = terms[j];
            ++counters.fields;
            // The term's polynomial goes into the sum, or beside it for a poly-line's segment.
            Poly<TermDegree>* into = &g;
            if constexpr (Terms::Clipped) {
                if (listed->group != 0) {
                    segments.emplace_back(listed->group, Poly<TermDegree>{});
                    into = &segments.back().second;
                }
            }
            if (!term) {  // a ring: its quadratic about qFrom, moved to t0
                const double* q = listed->q;
                const double shift = t0 - listed->qFrom;
                const double moved[3] = {q[0] + shift * (q[1] + shift * q[2]),
                                         q[1] + 2 * shift * q[2], q[2]};
                AddComposed(*into, moved, listed->k, 1.0);
                continue;
            }
            const CompiledField::CapsuleTerm& t = *term;
            const Vec3 o = r.At(t0);  // local parameter u = t - t0 keeps the powers small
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
            if (exponent_ == 1) {
                AddComposed(*into, q, t.k, 1.0);  // the strength is folded into k
            } else {
                Poly<TermDegree>& power = powers->emplace_back();
                power.fill(0);
                AddComposed(power, q, t.k, 1.0);
            }
        }
        const auto firstRoot = [&](const Poly<TermDegree>& p) {
            Poly<TermDegree> bern;
            ToBernstein<TermDegree>(p, t1 - t0, bern);
            // Bernstein coefficients are on x = u / h; the search runs in u units.
            return FirstRootBernstein<TermDegree>(p, bern, 0, t1 - t0, tolerance_, 0);
        };
        if constexpr (!Terms::Clipped) {
            std::optional<double> u;
            switch (exponent_) {
                case 1:
                    u = firstRoot(g);
                    break;
                case 2:
                    u = FirstPowerSumRoot<2>(*powers, isoPower_, t1 - t0, tolerance_);
                    break;
                case 3:
                    u = FirstPowerSumRoot<3>(*powers, isoPower_, t1 - t0, tolerance_);
                    break;
                default:
                    u = FirstPowerSumRoot<4>(*powers, isoPower_, t1 - t0, tolerance_);
                    break;
            }
            if (u) return t0 + *u;
        } else {
            // + A (t - a)(b - t)/(b - a)² in u = t - t0: the upper bound, or (A < 0) the lower.
            const auto withAllowance = [&](Poly<TermDegree> p, double amount) {
                const double scale = amount / ((b - a) * (b - a));
                p[0] += scale * (t0 - a) * (b - t0);
                p[1] += scale * ((b - t0) - (t0 - a));
                p[2] -= scale;
                return p;
            };
            // The sum with one segment of each poly-line counted here: F ≤ S + max_i P_i + A·u(1 -
            // u) reaches T first where the sum with some choice does, and F ≥ S + P_i - A·u(1 - u)
            // for every choice, so both first roots are the least over the choices, and F at a
            // the largest (a poly-line's field is the largest of its segments').
            std::optional<double> upper, lower;
            double first = -std::numeric_limits<double>::infinity();
            const auto choice = [&](const Poly<TermDegree>& sum) {
                first = std::max(first, sum[0] + iso_);  // the allowance is 0 at a
                std::optional<double> up;
                if (!root) {
                    up = firstRoot(allowance.above > 0 ? withAllowance(sum, allowance.above) : sum);
                    if (!up) return;  // so the lower bound has none either
                    if (!upper || *up < *upper) upper = up;
                }
                if (!inside) return;
                const std::optional<double> down =
                    allowance.below > 0          ? firstRoot(withAllowance(sum, -allowance.below))
                    : allowance.above > 0 || !up ? firstRoot(sum)
                                                 : up;
                if (down && (!lower || *down < *lower)) lower = down;
            };
            if (segments.empty()) {
                choice(g);
            } else {
                std::vector<uint32_t>& order = ThreadScratch<Slot::SegmentOrder, uint32_t>();
                order.resize(segments.size());
                for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
                std::sort(order.begin(), order.end(), [&](uint32_t x, uint32_t y) {
                    return segments[x].first != segments[y].first
                               ? segments[x].first < segments[y].first
                               : x < y;
                });
                ForEachPieceChoice(
                    order, ThreadScratch<Slot::SegmentChoice, uint32_t>(),
                    [&](uint32_t i) { return segments[i].first; },
                    [&](const std::vector<uint32_t>& pick) {
                        Poly<TermDegree> sum = g;
                        for (uint32_t i : pick)
                            for (int c = 0; c <= TermDegree; ++c) sum[c] += segments[i].second[c];
                        choice(sum);
                    });
            }
            if (start && t0 == a) *start = first;
            if (upper) root = t0 + *upper;
            if (!inside) {
                if (root) return root;
                continue;
            }
            if (root && lower) {
                *inside = t0 + *lower;
                return root;
            }
        }
    }
    return root;
}

}  // namespace blobtex
