#include "blobtex/render/scene_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "blobtex/blobtree/primitive.h"
#include "blobtex/blobtree/sum_blend.h"
#include "blobtex/skeleton/line.h"
#include "blobtex/skeleton/point.h"

namespace blobtex {

SceneField::SceneField(const Node& root, double iso) : iso_(iso) {
    Flatten(root);
    std::vector<Box> boxes;
    std::vector<double> sizes;
    for (uint32_t i = 0; i < items_.size(); ++i) {
        const Box b = items_[i]->SupportBox();
        bounds_.Extend(b);
        if (!b.IsEmpty()) sizes.push_back(2 * b.HalfDiagonal());
        if (items_[i]->VanishesOutsideSupport()) {
            boxes.push_back(b);
        } else {
            alwaysActive_.push_back(i);
            boxes.push_back(Box::Empty());  // the BVH skips empty boxes
        }
    }
    bvh_ = std::make_unique<Bvh>(boxes);
    size_ = bounds_.IsEmpty() ? 1.0 : std::max(2 * bounds_.HalfDiagonal(), 1e-12);
    if (!sizes.empty()) {
        std::nth_element(sizes.begin(), sizes.begin() + static_cast<long>(sizes.size() / 2),
                         sizes.end());
        typicalItemSize_ = sizes[sizes.size() / 2];
    }
    const Ball all = Ball::Bounding(bounds_);
    for (const Node* item : items_) globalLipschitz_ += item->LipschitzBound(all);
}

void SceneField::Flatten(const Node& n) {
    // Nested sums are one sum (eq. 1 is associative); so are the eq. 3 shares.
    if (dynamic_cast<const SumBlend*>(&n)) {
        n.ForEachChild([this](const Node& c) { Flatten(c); });
    } else {
        items_.push_back(&n);
        const auto* prim = dynamic_cast<const Primitive*>(&n);
        primitiveItems_.push_back(prim);
        Capsule cap;
        if (prim) {
            const Skeleton& sk = prim->GetSkeleton();
            if (const auto* p = dynamic_cast<const PointSkeleton*>(&sk)) {
                cap = {true, p->Center(), p->Center(), p->MaxSupportRadius()};
            } else if (const auto* l = dynamic_cast<const LineSkeleton*>(&sk)) {
                cap = {true, l->From(), l->To(), l->MaxSupportRadius()};
            }
        }
        capsules_.push_back(cap);
    }
}

double SceneField::Value(const Vec3& p, const std::vector<uint32_t>& active) const noexcept {
    double f = 0;
    for (uint32_t i : active) f += items_[i]->Value(p);
    return f;
}

RegionBound SceneField::BoundAlong(const Vec3& a, const Vec3& b,
                                   const std::vector<uint32_t>& active) const noexcept {
    RegionBound sum;
    for (uint32_t i : active) {
        const RegionBound bound = items_[i]->BoundAlong(a, b);
        sum.value += bound.value;
        sum.lipschitz += bound.lipschitz;
    }
    return sum;
}

FieldSample SceneField::Shade(const Vec3& p, const std::vector<uint32_t>& active,
                              std::vector<PrimitiveWeight>& weights) const {
    weights.clear();
    FieldSample sum;
    double total = 0;
    thread_local std::vector<double> values;
    values.clear();
    for (uint32_t i : active) {
        const FieldSample s = items_[i]->Sample(p);
        sum.value += s.value;
        sum.gradient += s.gradient;
        values.push_back(s.value);
        total += std::max(0.0, s.value);
    }
    if (!(total > 0)) return sum;
    // eq. 3: shares c_i f_i / Σ c_j f_j; an item that is a subtree splits its share itself.
    for (size_t k = 0; k < active.size(); ++k) {
        if (!(values[k] > 0)) continue;
        const uint32_t i = active[k];
        if (primitiveItems_[i]) {
            weights.push_back({primitiveItems_[i], values[k] / total, p});
        } else {
            items_[i]->AccumulateWeights(p, values[k] / total, weights);
        }
    }
    return sum;
}

namespace {
// The ray's interval inside the ball |x - c| < R, if any.
bool RayBall(const Ray& ray, const Vec3& c, double R, double* t0, double* t1) {
    const Vec3 oc = ray.origin - c;
    const double b = glm::dot(oc, ray.direction);
    const double disc = b * b - (glm::dot(oc, oc) - R * R);
    if (disc <= 0) return false;
    const double h = std::sqrt(disc);
    *t0 = -b - h;
    *t1 = -b + h;
    return true;
}
}  // namespace

bool SceneField::ClipToSupport(uint32_t i, const Ray& ray, double* t0, double* t1) const noexcept {
    const Capsule& c = capsules_[i];
    if (!c.exact) return true;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, s0, s1;
    // A capsule is convex: its interval is the hull of those of its parts.
    if (RayBall(ray, c.a, c.radius, &s0, &s1)) lo = std::min(lo, s0), hi = std::max(hi, s1);
    if (c.b != c.a) {
        if (RayBall(ray, c.b, c.radius, &s0, &s1)) lo = std::min(lo, s0), hi = std::max(hi, s1);
        // The finite cylinder: |w - (w·u)u| < R with w = x - a, and 0 < w·u < l.
        const Vec3 axis = c.b - c.a;
        const double l = glm::length(axis);
        const Vec3 u = axis / l;
        const Vec3 w0 = ray.origin - c.a;
        const double du = glm::dot(ray.direction, u), wu = glm::dot(w0, u);
        const Vec3 dp = ray.direction - du * u, wp = w0 - wu * u;
        const double A = glm::dot(dp, dp), B = glm::dot(wp, dp),
                     C = glm::dot(wp, wp) - c.radius * c.radius;
        double c0 = -std::numeric_limits<double>::infinity(), c1 = -c0;
        bool ok = true;
        if (A > 1e-300) {
            const double disc = B * B - A * C;
            if (disc <= 0) {
                ok = false;
            } else {
                const double h = std::sqrt(disc);
                c0 = (-B - h) / A;
                c1 = (-B + h) / A;
            }
        } else if (C >= 0) {
            ok = false;  // parallel to the axis, outside the cylinder
        }
        if (ok && du != 0) {
            double e0 = -wu / du, e1 = (l - wu) / du;
            if (e0 > e1) std::swap(e0, e1);
            c0 = std::max(c0, e0);
            c1 = std::min(c1, e1);
        } else if (ok && (wu <= 0 || wu >= l)) {
            ok = false;
        }
        if (ok && c0 < c1) lo = std::min(lo, c0), hi = std::max(hi, c1);
    }
    *t0 = std::max(*t0, lo);
    *t1 = std::min(*t1, hi);
    return *t0 < *t1;
}

}  // namespace blobtex
