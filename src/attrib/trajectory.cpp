#include "blobtex/attrib/trajectory.h"

#include <algorithm>
#include <cmath>

#include "blobtex/blobtree/controlled_blend.h"
#include "blobtex/blobtree/primitive.h"
#include "blobtex/blobtree/ricci_blend.h"
#include "blobtex/blobtree/sum_blend.h"
#include "blobtex/blobtree/transform.h"
#include "blobtex/blobtree/warp.h"

namespace blobtex {

namespace {

bool IsBlend(const Node& n) {
    return dynamic_cast<const SumBlend*>(&n) || dynamic_cast<const RicciBlend*>(&n) ||
           dynamic_cast<const ControlledBlend*>(&n);
}
bool IsSpaceChange(const Node& n) {
    return dynamic_cast<const TransformNode*>(&n) || dynamic_cast<const WarpNode*>(&n);
}

// Maps a point one level down (into the child's space).
Vec3 Down(const Node* n, const Vec3& p) {
    if (const auto* t = dynamic_cast<const TransformNode*>(n)) return t->LocalFromWorld().Apply(p);
    return static_cast<const WarpNode*>(n)->GetWarp().Inverse(p);
}

// The primitives under `n` reached through sum blends only, and whether that is all of them.
void SumPartners(const Node& n, std::vector<const Primitive*>& out, bool& exact) {
    if (const auto* p = dynamic_cast<const Primitive*>(&n)) {
        out.push_back(p);
    } else if (dynamic_cast<const SumBlend*>(&n)) {
        n.ForEachChild([&](const Node& c) { SumPartners(c, out, exact); });
    } else {
        exact = false;
    }
}

// Whether F < T holds on all of the box, proved by interval bounds (subdividing up to depth).
bool ProvablyBelow(const Node& s, const Box& box, double T, int depth) {
    if (s.ValueBound(box).hi < T) return true;
    if (depth == 0) return false;
    const Vec3 mid = box.Center();
    for (int i = 0; i < 8; ++i) {
        Box child;
        child.Extend(box.Corner(i));
        child.Extend(mid);
        if (!ProvablyBelow(s, child, T, depth - 1)) return false;
    }
    return true;
}

struct Walker {
    double iso = -1;
    std::vector<PrimitiveContext> out;
    void Visit(const Node& n, const Node* blend, std::vector<const Node*> rootToBlend,
               std::vector<const Node*> blendToHere) {
        if (const auto* prim = dynamic_cast<const Primitive*>(&n)) {
            PrimitiveContext c;
            c.primitive = prim;
            c.blend = blend;
            c.rootToBlend = rootToBlend;
            c.blendToPrimitive = blendToHere;
            for (const Node* s : blendToHere)
                c.rigid &= dynamic_cast<const TransformNode*>(s) != nullptr;
            if (blend) {
                std::vector<const Primitive*> all;
                bool exact = dynamic_cast<const SumBlend*>(blend) != nullptr;
                SumPartners(*blend, all, exact);
                for (const Primitive* p : all)
                    if (p != prim) c.partners.push_back(p);
                c.partnersExact = exact && blendToHere.empty();
                if (iso > 0 && c.partnersExact && c.partners.size() <= 64)
                    for (const Primitive* j : c.partners)
                        if (ProvablyBelow(*blend, j->SupportBox(), iso, 4)) c.hidden.push_back(j);
            }
            out.push_back(std::move(c));
            return;
        }
        if (IsBlend(n)) {
            for (const Node* s : blendToHere) rootToBlend.push_back(s);
            n.ForEachChild([&](const Node& ch) { Visit(ch, &n, rootToBlend, {}); });
            return;
        }
        if (IsSpaceChange(n)) blendToHere.push_back(&n);
        n.ForEachChild([&](const Node& ch) { Visit(ch, blend, rootToBlend, blendToHere); });
    }
};

// Evaluation of the pieces of eq. 7 in S's space.
class BlendSpace {
  public:
    BlendSpace(const PrimitiveContext& ctx, bool ignoreHidden)
        : ctx_(ctx), ignored_(ignoreHidden ? &ctx.hidden : nullptr) {}
    bool Ignored(const blobtex::Primitive* j) const {
        return ignored_ && std::find(ignored_->begin(), ignored_->end(), j) != ignored_->end();
    }

    Vec3 ToPrimitive(const Vec3& pS) const {
        Vec3 p = pS;
        for (const Node* n : ctx_.blendToPrimitive) p = Down(n, p);
        return p;
    }
    // c_C f_C and its gradient in S's space (chain rule through the transforms and warps).
    FieldSample Primitive(const Vec3& pS) const {
        thread_local std::vector<Vec3> levels;
        levels.clear();
        Vec3 p = pS;
        for (const Node* n : ctx_.blendToPrimitive) {
            levels.push_back(p);
            p = Down(n, p);
        }
        FieldSample s = ctx_.primitive->Sample(p);
        for (size_t i = ctx_.blendToPrimitive.size(); i-- > 0;) {
            const Node* n = ctx_.blendToPrimitive[i];
            if (const auto* t = dynamic_cast<const TransformNode*>(n)) {
                s.gradient = glm::transpose(t->LocalFromWorld().linear) * s.gradient;
            } else {
                s.gradient =
                    glm::transpose(
                        static_cast<const WarpNode*>(n)->GetWarp().InverseJacobian(levels[i])) *
                    s.gradient;
            }
        }
        return s;
    }
    // dist_C - R_C: negative inside C's support, 0 on its L = 0 surface.
    double Event(const Vec3& pS) const {
        const SkeletonQuery q = ctx_.primitive->GetSkeleton().Closest(ToPrimitive(pS));
        return q.distance - q.supportRadius;
    }
    // -V/|V| (unit), or zero where V vanishes.
    Vec3 Direction(const Vec3& pS, double* kOut = nullptr, double* speed = nullptr) const {
        const FieldSample c = Primitive(pS);
        FieldSample s;
        if (ctx_.partnersExact) {
            // S is C plus its partners, all in S's space: reuse C's sample, add the others
            // (leaving out the hidden ones when asked).
            s = c;
            for (const blobtex::Primitive* j : ctx_.partners) {
                if (Ignored(j)) continue;
                const FieldSample js = j->Sample(pS);
                s.value += js.value;
                s.gradient += js.gradient;
            }
        } else {
            s = ctx_.blend->Sample(pS);
        }
        const double k = std::clamp(c.value, 0.0, 1.0);
        const Vec3 v = (1 - k) * c.gradient + k * s.gradient;  // eq. 7, DESIGN.md §1
        const double len = glm::length(v);
        if (kOut) *kOut = c.value;
        if (speed) *speed = len;
        return len > 1e-300 ? -v / len : Vec3(0);
    }
    // §4.2: does the straight radial path from pS to C's L = 0 surface avoid every partner?
    bool StraightFrom(const Vec3& pS) const {
        if (!ctx_.partnersExact || !ctx_.rigid) return false;
        const Vec3 pC = ToPrimitive(pS);
        const SkeletonQuery q = ctx_.primitive->GetSkeleton().Closest(pC);
        if (!(q.distance > 0)) return false;
        const Vec3 endC = q.closest + (q.supportRadius / q.distance) * (pC - q.closest);
        // partnersExact implies no transforms between S and C: the spaces coincide.
        for (const blobtex::Primitive* j : ctx_.partners)
            if (!Ignored(j) && j->GetSkeleton().SegmentMeetsSupport(pS, endC)) return false;
        return true;
    }

  private:
    const PrimitiveContext& ctx_;
    const std::vector<const blobtex::Primitive*>* ignored_;
};

// Dormand–Prince 5(4) tableau.
constexpr double A21 = 1.0 / 5;
constexpr double A31 = 3.0 / 40, A32 = 9.0 / 40;
constexpr double A41 = 44.0 / 45, A42 = -56.0 / 15, A43 = 32.0 / 9;
constexpr double A51 = 19372.0 / 6561, A52 = -25360.0 / 2187, A53 = 64448.0 / 6561,
                 A54 = -212.0 / 729;
constexpr double A61 = 9017.0 / 3168, A62 = -355.0 / 33, A63 = 46732.0 / 5247, A64 = 49.0 / 176,
                 A65 = -5103.0 / 18656;
constexpr double B1 = 35.0 / 384, B3 = 500.0 / 1113, B4 = 125.0 / 192, B5 = -2187.0 / 6784,
                 B6 = 11.0 / 84;
constexpr double E1 = B1 - 5179.0 / 57600, E3 = B3 - 7571.0 / 16695, E4 = B4 - 393.0 / 640,
                 E5 = B5 - -92097.0 / 339200, E6 = B6 - 187.0 / 2100, E7 = -1.0 / 40;

}  // namespace

std::vector<PrimitiveContext> BuildPrimitiveContexts(const Node& root, double iso) {
    Walker w;
    w.iso = iso;
    w.Visit(root, nullptr, {}, {});
    return std::move(w.out);
}

TrajectoryResult TraceToSkeletonSurface(const PrimitiveContext& ctx, const Vec3& pWorld,
                                        const TrajectorySettings& settings,
                                        std::vector<Vec3>* path) {
    TrajectoryResult r;
    Vec3 p = pWorld;
    for (const Node* n : ctx.rootToBlend) p = Down(n, p);
    if (path) path->assign(1, p);
    const BlendSpace space(ctx, settings.ignoreHiddenPartners);
    const Vec3 startLocal = space.ToPrimitive(p);
    r.endLocal = startLocal;
    if (!ctx.blend || space.StraightFrom(p)) return r;  // closed form (§4.2 cull)

    const double R = ctx.primitive->GetSkeleton().MaxSupportRadius();
    const double tol = settings.toleranceScale * R, hMax = settings.maxStepScale * R;
    double h = 0.5 * hMax, length = 0;
    double k0;
    Vec3 f0 = space.Direction(p, &k0);
    auto fallback = [&] {
        r.status = TrajectoryStatus::Fallback;  // radial projection from the start
        r.endLocal = startLocal;
        return r;
    };
    // After a step p → p1 whose path is curve(t), t ∈ [0, 1]: end on the event dist_C = R_C
    // (located by bisection on the curve), fall back if f_C rose (the path turned inward), or
    // end early where the rest of the path is straight (the exact early exit). True when done.
    auto advance = [&](const Vec3& p1, const Vec3& f1, double k1, const auto& curve) {
        ++r.steps;
        if (space.Event(p1) >= 0) {
            double lo = 0, hi = 1;
            for (int i = 0; i < 50; ++i) {
                const double mid = 0.5 * (lo + hi);
                (space.Event(curve(mid)) < 0 ? lo : hi) = mid;
            }
            const Vec3 end = curve(hi);
            r.status = TrajectoryStatus::Converged;
            r.endLocal = space.ToPrimitive(end);
            if (path) path->push_back(end);
            return true;
        }
        if (k1 > k0 + 1e-9) {
            fallback();
            return true;
        }
        p = p1;
        f0 = f1;
        k0 = k1;
        if (path) path->push_back(p);
        if (space.StraightFrom(p)) {
            r.status = TrajectoryStatus::Converged;
            r.endLocal = space.ToPrimitive(p);
            return true;
        }
        return false;
    };
    if (settings.integrator == TrajectoryIntegrator::Euler) {
        const double delta = settings.eulerStep;
        const int maxSteps =
            std::max(settings.maxSteps, static_cast<int>(settings.maxLengthScale * R / delta) + 1);
        while (r.steps < maxSteps) {
            if (f0 == Vec3(0)) return fallback();  // stalled: V vanishes
            const Vec3 p1 = p + delta * f0;
            double kNew;
            const Vec3 f1 = space.Direction(p1, &kNew);
            if (advance(p1, f1, kNew, [&](double t) { return p + (t * delta) * f0; })) return r;
        }
        return fallback();
    }
    while (r.steps < settings.maxSteps) {
        if (f0 == Vec3(0)) return fallback();  // stalled: V vanishes
        if (length > settings.maxLengthScale * R) return fallback();
        const Vec3 k1 = f0;
        const Vec3 k2 = space.Direction(p + h * (A21 * k1));
        const Vec3 k3 = space.Direction(p + h * (A31 * k1 + A32 * k2));
        const Vec3 k4 = space.Direction(p + h * (A41 * k1 + A42 * k2 + A43 * k3));
        const Vec3 k5 = space.Direction(p + h * (A51 * k1 + A52 * k2 + A53 * k3 + A54 * k4));
        const Vec3 k6 =
            space.Direction(p + h * (A61 * k1 + A62 * k2 + A63 * k3 + A64 * k4 + A65 * k5));
        const Vec3 p1 = p + h * (B1 * k1 + B3 * k3 + B4 * k4 + B5 * k5 + B6 * k6);
        double kNew;
        const Vec3 k7 = space.Direction(p1, &kNew);
        const double err =
            h * glm::length(E1 * k1 + E3 * k3 + E4 * k4 + E5 * k5 + E6 * k6 + E7 * k7);
        if (!(err <= tol) && h > 1e-9 * R) {
            h *= std::clamp(0.9 * std::pow(tol / std::max(err, 1e-300), 0.2), 0.2, 0.9);
            continue;
        }
        // The step's cubic Hermite interpolant (ends and unit tangents k1, k7).
        const Vec3 p0 = p;
        const double step = h;
        auto hermite = [&](double t) {
            const double t2 = t * t, t3 = t2 * t;
            return (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * step * k1 +
                   (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * step * k7;
        };
        if (advance(p1, k7, kNew, hermite)) return r;
        length += h;
        h = std::min(hMax,
                     h * std::clamp(0.9 * std::pow(tol / std::max(err, 1e-300), 0.2), 1.0, 5.0));
    }
    return fallback();
}

}  // namespace blobtex
