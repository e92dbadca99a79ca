#include "blobtex/render/ray_tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "blobtex/core/error.h"
#include "blobtex/math/bracketed_root.h"

namespace blobtex {

namespace {
Vec3 Reciprocal(const Vec3& d) { return {1 / d.x, 1 / d.y, 1 / d.z}; }
}  // namespace

std::optional<Hit> RayTracer::Intersect(const Ray& ray, double tMin, double tMax) {
    lastSteps_ = lastWindows_ = 0;
    hit_.steps = 0;
    sphereSpent_ = false;
    marching_ = false;
    lastT_ = lastEnd_ = -std::numeric_limits<double>::infinity();
    const Vec3 inv = Reciprocal(ray.direction);
    double t0, t1;
    if (!IntersectBox(field_.Bounds(), ray.origin, inv, tMin, tMax, &t0, &t1)) return std::nullopt;
    // Starting inside the bounds (a shadow ray), F may be > 0: the first span evaluates it.
    if (t0 == tMin) lastEnd_ = t0;
    // Windows about two supports long keep each BVH query local: the cost per ray follows the
    // density of supports along it, not their number (four supports long cost 7-13% more
    // instructions on the scale scenes: crossings a ray hitting early never reaches).
    // Where a window holds no change of the active set (a ray inside one support much larger
    // than the typical, or inside its box and outside the support), the next is twice as long:
    // such a stretch costs windows in proportion to the log of its length, not to its length
    // (a support 10^6 times the others cost 10^5 evaluations and 10^5 BVH queries per ray).
    const double baseWindow = 2 * field_.TypicalItemSize();
    double window = baseWindow;
    const std::vector<uint32_t>& always = field_.AlwaysActive();
    double t = t0;
    // Empty space is skipped with a search for the next support (NextEntry) only after a
    // window that met none: where supports are dense, a ray is nearly always inside one, and
    // the window's own query is all it needs.
    bool seek = false;
    while (t < t1) {
        if (always.empty() && seek) {
            t = std::max(t, field_.GetBvh().NextEntry(ray, inv, t, t1));
            if (!(t < t1)) break;
        }
        const double end = std::min(t1, t + window);
        ++lastWindows_;
        crossings_.clear();
        field_.GetBvh().Query(ray, inv, t, end, crossings_);
        // Boxes → exact supports where known (fewer, shorter active spans).
        size_t kept = 0;
        for (Bvh::Crossing c : crossings_)
            if (field_.ClipToSupport(c.item, ray, &c.t0, &c.t1)) crossings_[kept++] = c;
        crossings_.resize(kept);
        // Cut [t, end] where the active set changes.
        cuts_.clear();
        cuts_.push_back(t);
        cuts_.push_back(end);
        for (const Bvh::Crossing& c : crossings_) {
            if (c.t0 > t && c.t0 < end) cuts_.push_back(c.t0);
            if (c.t1 > t && c.t1 < end) cuts_.push_back(c.t1);
        }
        std::sort(cuts_.begin(), cuts_.end());
        // The span that reaches the window's end is left to the next window, which starts
        // where it starts: a window's end is no change of the active set, and cutting a span
        // there would evaluate its terms twice.
        double stop = end;
        if (end < t1 && cuts_.size() > 2 && cuts_[cuts_.size() - 2] > t) {
            stop = cuts_[cuts_.size() - 2];
            cuts_.pop_back();
        }
        for (size_t k = 0; k + 1 < cuts_.size(); ++k) {
            const double a = cuts_[k], b = cuts_[k + 1];
            if (!(b > a)) continue;
            const double mid = 0.5 * (a + b);
            active_ = always;
            for (const Bvh::Crossing& c : crossings_)
                if (c.t0 <= mid && mid <= c.t1) active_.push_back(c.item);
            if (active_.empty()) continue;
            if (mode_ == Intersector::Polynomial && polynomial_ && polynomial_->Applies(active_)) {
                if (auto root = polynomial_->FirstRoot(ray, a, b, active_, cuts2_)) {
                    hit_.t = *root;
                    hit_.point = ray.At(*root);
                    hit_.active = active_;
                    lastSteps_ = hit_.steps;
                    return hit_;
                }
                lastEnd_ = b;  // F at b is unknown here: the next span evaluates it
                continue;
            }
            if (TraceSpan(ray, a, b, active_)) {
                lastSteps_ = hit_.steps;
                hit_.active = active_;
                return hit_;
            }
        }
        t = stop;
        seek = crossings_.empty();
        window = cuts_.size() == 2 ? 2 * window : baseWindow;
    }
    lastSteps_ = hit_.steps;
    return std::nullopt;
}

bool RayTracer::Occluded(const Ray& ray, double tMin, double tMax) {
    anyHit_ = true;
    const bool hit = Intersect(ray, tMin, tMax).has_value();
    anyHit_ = false;
    return hit;
}

bool RayTracer::TraceSpan(const Ray& ray, double a, double b, const std::vector<uint32_t>& active) {
    // Spans of capsule and ring terms some of which are seen through a warp or are rings (no
    // polynomial along the ray): chord steps.
    if (mode_ == Intersector::Polynomial && polynomial_ && polynomial_->BoundsApply(active))
        return TraceChordSpan(ray, a, b, active);
    const double T = field_.Iso();
    const double minStep = 1e-6 * field_.Size();
    double t = a;
    double f;
    if (const std::optional<double> known = StartValue(a)) {
        f = *known;
    } else {
        f = field_.Value(ray.At(t), active);
        ++hit_.steps;
    }
    if (f >= T) {  // the span starts inside (a ray starting inside the surface)
        hit_.t = t;
        hit_.point = ray.At(t);
        return true;
    }
    const double globalL = field_.GlobalLipschitz();
    double candidate = b - a;
    while (t < b) {
        double step;
        if (mode_ == Intersector::Sphere && !sphereSpent_ && hit_.steps >= SphereStepBudget) {
            sphereSpent_ = true;
            ++sphereFallbacks_;
        }
        if (OverBudget()) {
            step = MarchStep();
        } else if (mode_ == Intersector::Sphere && !sphereSpent_) {
            step = globalL > 0 ? (T - f) / globalL : b - t;
        } else {
            const double s = std::min(candidate, b - t);
            const RegionBound bound = field_.BoundAlong(ray.At(t), ray.At(t + s), active);
            if (bound.value.hi < T) {
                step = s;  // the interval bound proves no root in [t, t + s]
            } else if (anyHit_ && ProbeInside(ray, t + s, active)) {
                return true;  // a shadow ray needs only a point inside
            } else {
                // F(t + h) ≤ f + λh < T for h < (T - f)/λ, λ bounding |∇F| over [t, t + s].
                step = bound.lipschitz > 0 ? std::min(s, (T - f) / bound.lipschitz) : s;
            }
            candidate = 2 * std::max(step, minStep);
        }
        step = std::max(step, minStep);
        const double tNext = std::min(b, t + step);
        const double fNext = field_.Value(ray.At(tNext), active);
        ++hit_.steps;
        if (fNext >= T) {  // a shadow ray needs no more than a point inside
            hit_.t = anyHit_ ? tNext : Refine(ray, t, f, tNext, fNext, active);
            hit_.point = ray.At(hit_.t);
            return true;
        }
        t = tNext;
        f = fNext;
    }
    lastT_ = lastEnd_ = t;
    lastF_ = f;
    return false;
}

// A shadow ray's step that its bound does not prove clear may end inside: F at its end, once,
// tells (and saves the Lipschitz steps that would creep up to the surface from outside).
bool RayTracer::ProbeInside(const Ray& ray, double t, const std::vector<uint32_t>& active) {
    ++hit_.steps;
    if (field_.Value(ray.At(t), active) < field_.Iso()) return false;
    hit_.t = t;
    hit_.point = ray.At(t);
    return true;
}

// F is continuous and every item is 0 on the boundary of its support box: a span that
// continues the last one starts at the value it ended with (when that is known), and one that
// starts after a gap (nothing active before) starts at 0. Only always-active items need a fresh
// look.
std::optional<double> RayTracer::StartValue(double a) const {
    if (a == lastT_) return lastF_;
    if (field_.AlwaysActive().empty() && a != lastEnd_) return 0.0;
    return std::nullopt;
}

// Every step ends where an upper bound of F is at most T, so F < T there without looking: F is
// evaluated only after a step that the least step length (or the step budget's marching) carried
// past that point. Where a step needs F at its start (for the Lipschitz step), the chord
// polynomial gives it: its chords pass through the images of the step's ends.
bool RayTracer::TraceChordSpan(const Ray& ray, double a, double b,
                               const std::vector<uint32_t>& active) {
    const double T = field_.Iso();
    const double minStep = 1e-6 * field_.Size();
    const double closeEnough = std::max(minStep, 1e-3 * field_.TypicalItemSize());
    double t = a;
    std::optional<double> f = StartValue(a);  // F(t), where known
    if (f && *f >= T) {  // the span starts inside (a ray starting inside the surface)
        hit_.t = t;
        hit_.point = ray.At(t);
        return true;
    }
    const auto valueAt = [&](double u) {
        ++hit_.steps;
        return field_.Value(ray.At(u), active);
    };
    double candidate = b - a;
    while (t < b) {
        double safe;  // F < T on [t, t + safe]
        if (OverBudget()) {
            safe = 0;
            if (!f) f = valueAt(t);
        } else {
            const double s = std::min(candidate, b - t);
            RegionBound bound;
            const bool chord =
                field_.SpanTerms(ray, t, t + s, active, spanTerms_, &allowance_, &bound);
            if (!chord) bound = field_.BoundAlong(ray.At(t), ray.At(t + s), active);
            double inside = std::numeric_limits<double>::infinity();  // F ≥ T there
            if (bound.value.hi < T) {
                safe = s;  // the interval bound proves no root in [t, t + s]
            } else {
                std::optional<double> root;
                if (chord) {
                    double start;
                    ++hit_.steps;
                    root = polynomial_->FirstRootOfBound(spanTerms_, t, t + s, allowance_, cuts2_,
                                                         &start, &inside);
                    f = start;
                } else if (!f) {
                    f = valueAt(t);
                }
                if (*f >= T) {  // only where a span starts: every step ends below T
                    hit_.t = t;
                    hit_.point = ray.At(t);
                    return true;
                }
                // F ≥ T where the lower bound reaches T: a shadow ray needs no more.
                if (anyHit_ && inside <= t + s) {
                    hit_.t = inside;
                    hit_.point = ray.At(inside);
                    return true;
                }
                // The first crossing is between the bounds' first roots (F < T before the upper
                // bound's, F ≥ T at the lower bound's): once they are within a thousandth of a
                // typical item's size (or the least step), the root of F itself between them is
                // found (Illinois, to the least step), not the next chord's (2-3 chords a hit
                // before, each as dear as ~8 values of F). A crossing found there is the first
                // unless F crosses T three times within that gap (a ray grazing a sliver thinner
                // than it), and is never farther than the gap from it. (The two polished roots may
                // swap when they all but coincide.)
                if (root && inside - *root <= closeEnough) {
                    const double end = std::max(inside, *root);
                    const double fEnd = valueAt(end);
                    if (fEnd >= T) {
                        const double fRoot = end == *root ? fEnd : valueAt(*root);
                        hit_.t = fRoot >= T ? *root : Refine(ray, *root, fRoot, end, fEnd, active);
                        hit_.point = ray.At(hit_.t);
                        return true;
                    }
                }
                // The longer of the chord step and the Lipschitz step (both are safe).
                safe = bound.lipschitz > 0 ? std::min(s, (T - *f) / bound.lipschitz) : s;
                if (chord) safe = std::max(safe, (root ? *root : t + s) - t);
            }
            // The next chord reaches just the point known to be inside, when there is one: its
            // allowance shrinks with the square of that gap. Else it is twice this step (8 times
            // saved the node benchmark's twist 2-3 % of its instructions, and cost its circle
            // 42 %: a ring's longer chords fail their bound).
            const double gap = inside - (t + safe);
            candidate = gap > 0 && std::isfinite(gap) ? gap : 2 * std::max(safe, minStep);
        }
        const double step = std::max(safe, OverBudget() ? MarchStep() : minStep);
        const double tNext = std::min(b, t + step);
        if (tNext - t <= safe) {
            t = tNext;
            f.reset();
            continue;
        }
        const double fNext = valueAt(tNext);
        if (fNext >= T) {
            hit_.t = Refine(ray, t, f ? *f : valueAt(t), tNext, fNext, active);
            hit_.point = ray.At(hit_.t);
            return true;
        }
        t = tNext;
        f = fNext;
    }
    lastEnd_ = t;
    lastT_ = f ? t : -std::numeric_limits<double>::infinity();
    lastF_ = f ? *f : 0;
    return false;
}

std::optional<double> RayTracer::Exit(const Ray& ray, double tMin, double tMax) {
    const double T = field_.Iso();
    BLOBTEX_CHECK(T > 0);  // outside the bounds every item is ≤ 0 (its support box), so F < T
    hit_.steps = 0;
    marching_ = false;
    const Vec3 inv = Reciprocal(ray.direction);
    double t0, t1;
    const double infinity = std::numeric_limits<double>::infinity();
    if (!IntersectBox(field_.Bounds(), ray.origin, inv, tMin, infinity, &t0, &t1) || t0 > tMin) {
        lastSteps_ = 0;
        return tMin;
    }
    const double end = std::min(t1, tMax), minStep = 1e-6 * field_.Size();
    double t = tMin;
    double f = field_.Value(ray.At(t));
    ++hit_.steps;
    double candidate = 2 * field_.TypicalItemSize();
    std::optional<double> exit;
    while (f >= T) {
        if (!(t < end)) {
            if (t1 <= tMax) exit = t1;  // the bounds' exit, where F ≤ 0
            break;
        }
        // F(t + h) ≥ f - λh > T for h < (f - T)/λ; a lower bound above T skips the segment.
        const double s = std::min(candidate, end - t);
        const Vec3 a = ray.At(t), b = ray.At(t + s);
        Box box;
        box.Extend(a);
        box.Extend(b);
        field_.ActiveOver(box, active_);
        const RegionBound bound = field_.BoundAlong(a, b, active_);
        double step = bound.value.lo >= T || !(bound.lipschitz > 0)
                          ? s
                          : std::min(s, (f - T) / bound.lipschitz);
        step = std::min(std::max(step, OverBudget() ? MarchStep() : minStep), s);
        const double tNext = t + step;
        const double fNext = field_.Value(ray.At(tNext), active_);
        ++hit_.steps;
        if (fNext < T) {
            const auto g = [&](double u) {
                ++hit_.steps;
                return T - field_.Value(ray.At(u), active_);
            };
            exit = IllinoisRoot(g, t, tNext, T - f, T - fNext,
                                {.width = 1e-6 * field_.Size(),
                                 .maxIterations = 100,
                                 .zero = 1e-7,
                                 .eitherSide = true});
            break;
        }
        t = tNext;
        f = fNext;
        candidate = 2 * step;
    }
    if (f < T && t == tMin) exit = tMin;
    lastSteps_ = hit_.steps;
    return exit;
}

double RayTracer::MarchStep() const { return field_.Size() / 4096; }

bool RayTracer::OverBudget() {
    if (!marching_ && hit_.steps >= stepBudget_) {
        marching_ = true;
        ++budgetFallbacks_;
    }
    return marching_;
}

double RayTracer::Refine(const Ray& ray, double ta, double fa, double tb, double fb,
                         const std::vector<uint32_t>& active) {
    // F - T with F(ta) < T ≤ F(tb): the result is on or just inside the surface.
    const double T = field_.Iso();
    const auto g = [&](double t) {
        ++hit_.steps;
        return field_.Value(ray.At(t), active) - T;
    };
    return IllinoisRoot(
        g, ta, tb, fa - T, fb - T,
        {.width = 1e-6 * field_.Size(), .maxIterations = 100, .zero = 1e-7, .eitherSide = true});
}

}  // namespace blobtex
