#include "blobtex/attrib/trajectory.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <unordered_map>

#include "blobtex/blobtree/primitive.h"
#include "blobtex/math/event_location.h"
#include "blobtex/math/ode_driver.h"

namespace blobtex {

namespace {

bool IsBlend(const Node& n) { return n.Role() == NodeRole::Sum || n.Role() == NodeRole::Blend; }
bool IsSpaceChange(const Node& n) { return n.Role() == NodeRole::SpaceChange; }

// The primitives under `n` reached through sum blends only, and whether that is all of them.
void SumPartners(const Node& n, std::vector<const Primitive*>& out, bool& exact) {
    if (const Primitive* p = n.AsPrimitive()) {
        out.push_back(p);
    } else if (n.Role() == NodeRole::Sum) {
        n.ForEachChild([&](const Node& c) { SumPartners(c, out, exact); });
    } else {
        exact = false;
    }
}

// What the primitives of one blend S share: its primitives reached through sums (in S's
// space) with a BVH over their support boxes, and its compiled field.
struct BlendIndex {
    explicit BlendIndex(const Node& blend) {
        exact = blend.Role() == NodeRole::Sum;
        SumPartners(blend, primitives, exact);
        // A plain sum is sampled from C and its partners; anything else from its compiled field.
        if (!exact) field = std::make_shared<const CompiledField>(blend, 0.5);
        std::vector<Box> boxes;
        boxes.reserve(primitives.size());
        for (const Primitive* p : primitives) boxes.push_back(p->SupportBox());
        bvh = Bvh(boxes);
        if (exact) {
            samplers.reserve(primitives.size());
            for (const Primitive* p : primitives) samplers.emplace_back(*p);
        }
    }
    // A bound of F_S over the box when S is a plain sum: only the primitives whose support
    // box meets it can be non-zero there.
    Interval ValueBound(const Box& box) const {
        thread_local std::vector<uint32_t> hits;
        hits.clear();
        bvh.Overlapping(box, hits);
        Interval sum(0);
        for (uint32_t i : hits) sum += primitives[i]->ValueBound(Ball::Bounding(box));
        return sum;
    }
    std::vector<const Primitive*> primitives;
    std::vector<PrimitiveSampler> samplers;  // primitives[i]'s, when exact
    bool exact = true;
    Bvh bvh;
    std::shared_ptr<const CompiledField> field;  // when not exact
};

// Whether F < T holds on all of the box, proved by interval bounds (subdividing up to depth).
bool ProvablyBelow(const BlendIndex& s, const Box& box, double T, int depth) {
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

}  // namespace

// Each primitive's context comes from its chain of ancestors. S is found by walking up from
// C: past anything (CSG, transforms, warps) up to the nearest blend, then on through blends,
// transforms and warps — nested blends are one surface — and no further than a CSG node above
// a blend (union(sum(C, D), E): E is another object, not a partner).
struct PrimitiveContexts::Impl {
    double iso = -1;
    std::unordered_map<const Node*, const Node*> parent;
    std::mutex mutex;  // guards the shared parts below
    std::unordered_map<const Node*, std::shared_ptr<const BlendIndex>> blends;
    StraightPathCull::SiblingCache siblings;

    void Link(const Node& n) {
        n.ForEachChild([&](const Node& c) {
            parent[&c] = &n;
            Link(c);
        });
    }

    PrimitiveContext Context(const Primitive& prim) {
        std::vector<const Node*> stack;  // root first, C's parent last
        for (auto it = parent.find(&prim); it != parent.end(); it = parent.find(it->second))
            stack.push_back(it->second);
        std::reverse(stack.begin(), stack.end());
        PrimitiveContext c;
        c.primitive = &prim;
        c.sampler = PrimitiveSampler(prim);
        c.supportRadiusInBlend = prim.GetSkeleton().MaxSupportRadius();
        long s = static_cast<long>(stack.size()) - 1;
        while (s >= 0 && !IsBlend(*stack[s])) --s;
        for (long j = s - 1; s >= 0 && j >= 0; --j) {
            if (IsBlend(*stack[j]))
                s = j;
            else if (!IsSpaceChange(*stack[j]))
                break;
        }
        const size_t top = s < 0 ? 0 : static_cast<size_t>(s);
        for (size_t i = 0; i < stack.size(); ++i) {
            if (!IsSpaceChange(*stack[i])) continue;
            (s >= 0 && i > top ? c.blendToPrimitive : c.rootToBlend).push_back(stack[i]);
        }
        if (s < 0) return c;  // C blends with nothing
        c.blend = stack[top];
        Affine primitiveFromBlend;
        for (const Node* n : c.blendToPrimitive) {
            const Affine* down = n->AffineToChild();
            c.rigid &= down != nullptr;
            if (down) primitiveFromBlend = Compose(*down, primitiveFromBlend);
        }
        if (c.rigid) {
            c.blendFromPrimitive = primitiveFromBlend.Inverse();
            c.supportRadiusInBlend *= SpectralNorm(c.blendFromPrimitive.linear);
        }

        std::lock_guard<std::mutex> lock(mutex);
        std::shared_ptr<const BlendIndex>& index = blends[c.blend];
        if (!index) index = std::make_shared<const BlendIndex>(*c.blend);
        c.blendField = index->field;
        c.partnersExact = index->exact && c.blendToPrimitive.empty();
        if (c.partnersExact) {
            std::vector<uint32_t> hits;
            index->bvh.Overlapping(prim.SupportBox(), hits);
            std::sort(hits.begin(), hits.end());  // in the blend's order, whatever the BVH's
            c.partners.reserve(hits.size());
            c.partnerSamplers.reserve(hits.size());
            for (uint32_t i : hits) {
                if (index->primitives[i] == &prim) continue;
                c.partners.push_back(index->primitives[i]);
                c.partnerSamplers.push_back(&index->samplers[i]);
            }
            c.blendIndex = index;
            if (iso > 0 && c.partners.size() <= 64)
                for (const Primitive* j : c.partners)
                    if (ProvablyBelow(*index, j->SupportBox(), iso, 4)) c.hidden.push_back(j);
        }
        std::vector<const Node*> path(stack.begin() + s, stack.end());
        path.push_back(&prim);
        c.cull = std::make_shared<const StraightPathCull>(path, siblings);
        return c;
    }
};

namespace {

// Evaluation of the pieces of eq. 7 in S's space.
class BlendSpace {
  public:
    BlendSpace(const PrimitiveContext& ctx, bool ignoreHidden)
        : ctx_(ctx), ignored_(ignoreHidden ? &ctx.hidden : nullptr) {}
    // The inline samples are counted as field evaluations once, at the end.
    ~BlendSpace() { ThreadEvaluationCounters().fields += samples_; }
    BlendSpace(const BlendSpace&) = delete;
    BlendSpace& operator=(const BlendSpace&) = delete;
    bool Ignored(const blobtex::Primitive* j) const {
        return ignored_ && std::find(ignored_->begin(), ignored_->end(), j) != ignored_->end();
    }

    Vec3 ToPrimitive(const Vec3& pS) const { return PrimitiveFromBlend(ctx_, pS); }
    // c_C f_C and its gradient in S's space (chain rule through the transforms and warps).
    // Beyond C's support, where f_C and its gradient vanish, the gradient is replaced by that
    // of -dist_C: the limit direction of ∇f_C at the support boundary. It keeps the direction
    // field continuous across dist_C = R_C, so a Runge–Kutta step that overshoots the event
    // is accurate instead of rejected (its stages would otherwise see V = 0 past the event).
    FieldSample Primitive(const Vec3& pS) const {
        if (ctx_.blendToPrimitive.empty()) {  // the common case: C lives in S's space
            const bool inlined = ctx_.sampler.primitive() && ctx_.sampler.Inline();
            samples_ += inlined;  // Primitive::Sample counts itself
            FieldSample s = inlined ? ctx_.sampler.Sample(pS) : ctx_.primitive->Sample(pS);
            if (s.gradient == Vec3(0)) s.gradient = OutsideGradient(pS);
            return s;
        }
        thread_local std::vector<Vec3> levels;
        levels.clear();
        Vec3 p = pS;
        for (const Node* n : ctx_.blendToPrimitive) {
            levels.push_back(p);
            p = n->ToChild(p);
        }
        FieldSample s = ctx_.primitive->Sample(p);
        if (s.gradient == Vec3(0)) s.gradient = OutsideGradient(p);
        for (size_t i = ctx_.blendToPrimitive.size(); i-- > 0;)
            s.gradient = ctx_.blendToPrimitive[i]->GradientFromChild(levels[i], s.gradient);
        return s;
    }
    // C's skeleton query at pC (C's space), without the parameter (no path asks for it).
    SkeletonQuery Nearest(const Vec3& pC) const {
        return ctx_.sampler.primitive() ? ctx_.sampler.Nearest(pC)
                                        : ctx_.primitive->GetSkeleton().Nearest(pC);
    }
    // ∇(-dist_C) at pC (C's space): where ∇f_C vanishes, its direction in the limit.
    Vec3 OutsideGradient(const Vec3& pC) const {
        const SkeletonQuery q = Nearest(pC);
        return q.distance > 0 ? (q.closest - pC) / q.distance : Vec3(0);
    }
    // dist_C - R_C: negative inside C's support, 0 on its L = 0 surface.
    double Event(const Vec3& pS) const {
        const SkeletonQuery q = Nearest(ToPrimitive(pS));
        return q.distance - q.supportRadius;
    }
    // -V/|V| (unit), or zero where V vanishes. `others` receives Σ_{j≠C} c_j f_j when S is an
    // exact sum (else NaN).
    Vec3 Direction(const Vec3& pS, double* kOut = nullptr, double* others = nullptr) const {
        const FieldSample c = Primitive(pS);
        FieldSample s;
        if (others) *others = std::numeric_limits<double>::quiet_NaN();
        if (ctx_.partnersExact) {
            // S is C plus its partners, all in S's space: reuse C's sample, add the others
            // (leaving out the hidden ones when asked).
            s = c;
            double rest = 0;
            for (size_t i = 0; i < ctx_.partners.size(); ++i) {
                if (Ignored(ctx_.partners[i])) continue;
                samples_ += ctx_.partnerSamplers[i]->Inline();
                const FieldSample js = ctx_.partnerSamplers[i]->Sample(pS);
                rest += js.value;
                s.gradient += js.gradient;
            }
            s.value += rest;
            if (others) *others = rest;
        } else {
            s = ctx_.blendField->Sample(pS);
        }
        const double k = std::clamp(c.value, 0.0, 1.0);
        const Vec3 v = (1 - k) * c.gradient + k * s.gradient;  // eq. 7, docs/maths.md
        const double len = glm::length(v);
        if (kOut) *kOut = c.value;
        return len > 1e-300 ? v * (-1 / len) : Vec3(0);  // one division, not three
    }
    // §4.2: does the straight radial path from pS to C's L = 0 surface meet nothing but C?
    bool StraightFrom(const Vec3& pS) const {
        if (!ctx_.cull || !ctx_.cull->Usable() || !ctx_.rigid) return false;
        const Vec3 pC = ToPrimitive(pS);
        const SkeletonQuery q = Nearest(pC);
        if (!(q.distance > 0)) return false;
        Vec3 end = OntoSupportBoundary(q, pC);
        // Back to S's space: affine maps keep the path a segment.
        end = ctx_.blendFromPrimitive.Apply(end);
        return ctx_.cull->Misses(pS, end, ignored_);
    }

    // The arc length from pS along the unit direction `dir` to the nearest boundary ahead —
    // C's L = 0 surface, or a partner's support boundary being left or entered — predicted
    // from the rate at which dir moves across it (exact for a straight path), or +infinity.
    // The integrator aims its steps there, so that they end just past a boundary instead of
    // straddling it. Partners in S's own space only (they are known only there); C's own
    // boundary also through affine maps between S and C, which keep a straight path straight.
    double DistanceToNextBoundary(const Vec3& pS, const Vec3& dir) const {
        double best = std::numeric_limits<double>::infinity();
        // dist - R along p + s·d, s the arc length in S: d is dir seen in the space of p.
        const auto consider = [&](const SkeletonQuery& q, const Vec3& p, const Vec3& d,
                                  bool primitive) {
            if (!(q.distance > 0)) return;
            const double e = q.distance - q.supportRadius;  // < 0 inside
            const double rate = glm::dot(d, (p - q.closest) / q.distance - q.supportRadiusGradient);
            if (e < 0 && rate > 0.05) best = std::min(best, -e / rate);
            if (!primitive && e > 0 && rate < -0.05) best = std::min(best, e / -rate);
        };
        if (!ctx_.blendToPrimitive.empty()) {
            if (!ctx_.rigid) return best;
            const Vec3 pC = ToPrimitive(pS), dirC = ToPrimitive(pS + dir) - pC;  // affine
            consider(Nearest(pC), pC, dirC, true);
            return best;
        }
        consider(Nearest(pS), pS, dir, true);
        if (ctx_.partnersExact)
            for (size_t i = 0; i < ctx_.partners.size(); ++i)
                if (!Ignored(ctx_.partners[i]))
                    consider(ctx_.partnerSamplers[i]->Nearest(pS), pS, dir, false);
        return best;
    }

    // Where a step a → b (along curve(t), t ∈ [0, 1]) first crosses the support boundary of a
    // partner, or 1. A partner's field is only C¹ there (∇f_j is kinked), which fools a
    // Runge–Kutta error estimate, so the integrator stops its step at the crossing and starts
    // the next one from the other side. Only for exact sums (the partners are the whole
    // story); a step that enters and leaves a support between a and b is not seen (steps are
    // capped well below a support radius).
    template <class Curve>
    double FirstSupportCrossing(const Vec3& a, const Vec3& b, const Curve& curve) const {
        if (!ctx_.partnersExact) return 1;
        double first = 1;
        for (size_t i = 0; i < ctx_.partners.size(); ++i) {
            if (Ignored(ctx_.partners[i])) continue;
            const PrimitiveSampler& sk = *ctx_.partnerSamplers[i];
            const auto outside = [&](const Vec3& p) {
                const SkeletonQuery q = sk.Nearest(p);
                return q.distance - q.supportRadius;
            };
            const double ea = outside(a), eb = outside(b);
            if ((ea < 0) == (eb < 0)) continue;
            const double sign = ea < 0 ? 1 : -1;  // LocateEvent wants a rising function
            first = std::min(first,
                             LocateEvent(sign * ea, sign * eb,
                                         1e-9 * ctx_.partners[i]->GetSkeleton().MaxSupportRadius(),
                                         [&](double t) { return sign * outside(curve(t)); }));
        }
        return first;
    }

  private:
    const PrimitiveContext& ctx_;
    const std::vector<const blobtex::Primitive*>* ignored_;
    mutable uint64_t samples_ = 0;
};

}  // namespace

PrimitiveContexts::PrimitiveContexts(const Node& root, double iso)
    : impl_(std::make_unique<Impl>()) {
    impl_->iso = iso;
    impl_->Link(root);
}

PrimitiveContexts::~PrimitiveContexts() = default;

PrimitiveContext PrimitiveContexts::Of(const Primitive& primitive) const {
    return impl_->Context(primitive);
}

std::vector<PrimitiveContext> BuildPrimitiveContexts(const Node& root, double iso) {
    const PrimitiveContexts contexts(root, iso);
    std::vector<PrimitiveContext> out;
    std::function<void(const Node&)> visit = [&](const Node& n) {
        if (const Primitive* p = n.AsPrimitive()) out.push_back(contexts.Of(*p));
        n.ForEachChild(visit);
    };
    visit(root);
    return out;
}

namespace {

// Eq. 7 as a problem for the path driver (math/ode_driver.h): the direction -V/|V| in S's
// space, C's and its partners' support boundaries to aim at and split at, and the event
// dist_C = R_C with the exact early exit.
class SkeletonSurfaceProblem {
  public:
    SkeletonSurfaceProblem(const PrimitiveContext& ctx, const BlendSpace& space,
                           std::vector<Vec3>* path, double k0, int exitEvery)
        : ctx_(ctx),
          space_(space),
          path_(path),
          R_(ctx.supportRadiusInBlend),
          k_(k0),
          exitEvery_(exitEvery) {}

    Vec3 Direction(const Vec3& x) {
        ++evaluations_;
        return space_.Direction(x, &lastK_);
    }
    int Evaluations() const { return evaluations_; }
    double DistanceAhead(const Vec3& p, const Vec3& f) const {
        return space_.DistanceToNextBoundary(p, f);
    }
    template <class Curve>
    double FirstKink(const Vec3& a, const Vec3& b, const Curve& curve) const {
        return space_.FirstSupportCrossing(a, b, curve);
    }

    // After a step: end on the event dist_C = R_C, fall back if f_C rose (the path turned
    // inward), or end early where the rest of the path is straight (the exact early exit).
    // The event is located on the step's dense output. C's field is only C¹ there, which
    // spoils the dense output of a step across it, so the point is computed exactly — unless
    // the event lies within `Slack()` of the step's end: the part beyond is then too short to
    // matter (the error grows as its length squared).
    template <class Curve, class Exact>
    bool Accept(const OdeStep<Curve, Exact>& step) {
        const double k1 = lastK_;  // the direction was last taken at the step's end
        const double e1 = space_.Event(step.end);
        if (e1 >= 0) {
            const double t = LocateEvent(space_.Event(step.curve(0)), e1, 1e-10 * R_,
                                         [&](double s) { return space_.Event(step.curve(s)); });
            const bool close = (1 - t) * step.length <= Slack();
            // The point is within the curve's error of the event, where the path runs
            // radially out of C (k → 0, V → ∇f_C): finish on dist_C = R_C radially, which
            // leaves C's (u, v) unchanged.
            const Vec3 endS = close ? step.curve(t) : step.exact(t),
                       endC = space_.ToPrimitive(endS);
            const SkeletonQuery q = ctx_.primitive->GetSkeleton().Closest(endC);
            status_ = TrajectoryStatus::Converged;
            endLocal_ = OntoSupportBoundary(q, endC);
            if (path_) path_->push_back(ctx_.blendToPrimitive.empty() ? endLocal_ : endS);
            return true;
        }
        if (k1 > k_ + 1e-9) {
            status_ = TrajectoryStatus::Fallback;
            return true;
        }
        k_ = k1;
        if (path_) path_->push_back(step.end);
        // Every `exitEvery_`-th step tests the early exit. Testing later loses nothing: once
        // the radial path from a point misses the partners, so does that from every later
        // point of it.
        if (++sinceExitTest_ >= exitEvery_) {
            sinceExitTest_ = 0;
            if (space_.StraightFrom(step.end)) {
                status_ = TrajectoryStatus::Converged;
                endLocal_ = space_.ToPrimitive(step.end);
                return true;
            }
        }
        return false;
    }

    double Slack() const { return 1e-3 * R_; }
    TrajectoryStatus Status() const { return status_; }
    const Vec3& EndLocal() const { return endLocal_; }

  private:
    const PrimitiveContext& ctx_;
    const BlendSpace& space_;
    std::vector<Vec3>* path_;
    const double R_;
    double k_;          // c_C f_C at the current point
    double lastK_ = 0;  // at the last point the direction was taken
    const int exitEvery_;
    int sinceExitTest_ = 0;
    int evaluations_ = 0;
    TrajectoryStatus status_ = TrajectoryStatus::Fallback;
    Vec3 endLocal_{0};
};

}  // namespace

OdeMethod OdeMethodOf(TrajectoryIntegrator integrator) {
    switch (integrator) {
        case TrajectoryIntegrator::Euler:
            return OdeMethod::Euler;
        case TrajectoryIntegrator::BogackiShampine:
            return OdeMethod::BogackiShampine;
        case TrajectoryIntegrator::DormandPrince:
            break;
    }
    return OdeMethod::DormandPrince;
}

TrajectoryIntegrator DefaultIntegrator(const PrimitiveContext& ctx) {
    return ctx.partnersExact ? TrajectoryIntegrator::BogackiShampine
                             : TrajectoryIntegrator::DormandPrince;
}

double DefaultToleranceScale(OdeMethod method) {
    return method == OdeMethod::BogackiShampine ? 1e-3 : 1e-4;
}

Vec3 BlendFromWorld(const PrimitiveContext& ctx, const Vec3& pWorld) {
    Vec3 p = pWorld;
    for (const Node* n : ctx.rootToBlend) p = n->ToChild(p);
    return p;
}

Vec3 PrimitiveFromBlend(const PrimitiveContext& ctx, const Vec3& pS) {
    Vec3 p = pS;
    for (const Node* n : ctx.blendToPrimitive) p = n->ToChild(p);
    return p;
}

bool StartsStraight(const PrimitiveContext& ctx, const Vec3& pS,
                    const TrajectorySettings& settings) {
    if (!ctx.blend) return true;
    const BlendSpace space(ctx, settings.ignoreHiddenPartners);
    double others0;
    space.Direction(pS, nullptr, &others0);
    return !(std::abs(others0) > 0) && space.StraightFrom(pS);  // as TraceFromBlend's test
}

TrajectoryResult TraceToSkeletonSurface(const PrimitiveContext& ctx, const Vec3& pWorld,
                                        const TrajectorySettings& settings,
                                        std::vector<Vec3>* path) {
    return TraceFromBlend(ctx, BlendFromWorld(ctx, pWorld), settings, path);
}

TrajectoryResult TraceFromBlend(const PrimitiveContext& ctx, const Vec3& p,
                                const TrajectorySettings& settings, std::vector<Vec3>* path) {
    TrajectoryResult r;
    r.paths = ctx.blend != nullptr;
    if (path) path->assign(1, p);
    const BlendSpace space(ctx, settings.ignoreHiddenPartners);
    r.endLocal = space.ToPrimitive(p);
    if (!ctx.blend) return r;
    double k0, others0;
    const Vec3 f0 = space.Direction(p, &k0, &others0);
    r.evaluations = 1;
    // §4.2 shortcut: a partner's field is non-zero at p0 itself, so the straight path starts
    // inside its support and the cull cannot succeed. Otherwise try the cull (closed form).
    const bool insidePartner = std::abs(others0) > 0;  // false when unknown (NaN)
    if (!insidePartner && space.StraightFrom(p)) {
        r.paths = 0;
        return r;
    }

    // The path is integrated in S's space: its length scale is C's support radius seen there.
    const double R = ctx.supportRadiusInBlend;
    OdeSettings ode;
    ode.method = OdeMethodOf(settings.integrator.value_or(DefaultIntegrator(ctx)));
    ode.eulerStep = settings.eulerStep;
    ode.tolerance = settings.toleranceScale.value_or(DefaultToleranceScale(ode.method)) * R;
    ode.maxStep = settings.maxStepScale * R;
    ode.maxSteps = settings.maxSteps;
    ode.maxLength = settings.maxLengthScale * R;
    ode.scale = R;
    // Euler's tiny steps test the early exit once per 0.02 R of path (a test costs about a
    // step); Runge–Kutta pairs' after every step.
    const int exitEvery = ode.method == OdeMethod::Euler
                              ? std::clamp(static_cast<int>(0.02 * R / settings.eulerStep), 1, 1000)
                              : 1;
    SkeletonSurfaceProblem problem(ctx, space, path, k0, exitEvery);
    // A step across a support boundary (where the direction field is only C¹) by d is off by
    // about d² times the jump of its curvature: at 5 slacks (5e-3 R) a few 1e-6 R, a hundredth
    // of the step tolerance. Tighter, aimed steps that bend into a boundary a little sooner than
    // the straight line predicted were taken twice (at 1 slack: 0.33 evaluations per path more;
    // end points against a 1e-9 reference the same, worst and mean within 2 %). Aiming along
    // the parabola of the last step's bending instead saved 0.06 evaluations per path and cost
    // 5 % more instructions in the paths (a support-crossing test a step).
    ode.kinkSlack = 5 * problem.Slack();
    const OdeResult run = IntegratePath(problem, p, f0, ode);
    r.steps = run.steps;
    r.evaluations += problem.Evaluations();
    if (run.end == OdeEnd::Done && problem.Status() == TrajectoryStatus::Converged) {
        r.status = TrajectoryStatus::Converged;
        r.endLocal = problem.EndLocal();
    } else {
        r.status = TrajectoryStatus::Fallback;  // radial projection from the start
    }
    return r;
}

}  // namespace blobtex
