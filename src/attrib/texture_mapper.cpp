#include "blobtex/attrib/texture_mapper.h"

#include <chrono>
#include <optional>

namespace blobtex {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

const char* MappingMethodName(MappingMethod m) {
    switch (m) {
        case MappingMethod::ClosedForm:
            return "closed-form";
        case MappingMethod::Trajectory:
            return "trajectory";
        case MappingMethod::Fallback:
            return "fallback";
    }
    return "?";
}

TextureMapper::TextureMapper(const Node& root, const std::vector<const Primitive*>& primitives,
                             const std::map<std::string, TextureSpec>& textures, double iso,
                             MappingMode mode, const TrajectorySettings& trajectory)
    : mode_(mode), trajectory_(trajectory) {
    std::unordered_map<const Primitive*, PrimitiveContext> contexts;
    for (PrimitiveContext& c :
         BuildPrimitiveContexts(root, trajectory.ignoreHiddenPartners ? iso : -1))
        contexts[c.primitive] = std::move(c);
    for (const Primitive* p : primitives) {
        Entry e;
        if (auto it = contexts.find(p); it != contexts.end()) e.context = it->second;
        e.context.primitive = p;
        e.parametrization = MakeParametrization(*p, iso);
        const std::string& name = p->GetAttributes().texture;
        if (!name.empty()) e.texture = &textures.at(name);
        const std::string& bump = p->GetAttributes().bump;
        if (!bump.empty()) {
            e.bump = &textures.at(bump);
            hasBump_ = true;
        }
        entries_.emplace(p, std::move(e));
    }
}

PrimitiveMapping TextureMapper::Map(const PrimitiveWeight& w, const Vec3& pWorld) const {
    PrimitiveMapping m = MapUv(Find(w.primitive), w, pWorld);
    // The path's end on C's L = 0 surface (r = R): radially from p.
    const SkeletonQuery q = w.primitive->GetSkeleton().Closest(m.end);
    if (q.distance > 0) m.end = q.closest + (q.supportRadius / q.distance) * (m.end - q.closest);
    return m;
}

PrimitiveMapping TextureMapper::MapUv(const Entry& e, const PrimitiveWeight& w,
                                      const Vec3& pWorld) const {
    PrimitiveMapping m;
    Vec3 p = w.localPoint;
    if (mode_ == MappingMode::Field) {
        const TrajectoryResult t = TraceToSkeletonSurface(e.context, pWorld, trajectory_);
        p = t.endLocal;
        m.steps = t.steps;
        m.method = t.status == TrajectoryStatus::Straight    ? MappingMethod::ClosedForm
                   : t.status == TrajectoryStatus::Converged ? MappingMethod::Trajectory
                                                             : MappingMethod::Fallback;
    }
    m.uv = e.parametrization->Map(p);
    m.end = p;  // where the mapping was taken; Map() carries it out to L = 0
    return m;
}

Vec3 TextureMapper::Color(const std::vector<PrimitiveWeight>& weights, const Vec3& pWorld,
                          MappingCounters* counters) const {
    Vec3 color(0);
    // Timed from the first texture look-up on (one pair of clock reads per textured point:
    // reading the clock per primitive would cost more than a closed-form mapping).
    std::optional<Clock::time_point> start;
    for (const PrimitiveWeight& w : weights) {  // eq. 3 over looked-up colours
        const Attributes& a = w.primitive->GetAttributes();
        Vec3 c = a.color;
        const Entry& e = Find(w.primitive);
        if (mode_ != MappingMode::None && e.texture) {
            if (counters && !start) start = Clock::now();
            const PrimitiveMapping m = MapUv(e, w, pWorld);
            if (counters) {
                counters->closedForm += m.method == MappingMethod::ClosedForm;
                counters->trajectories += m.method == MappingMethod::Trajectory;
                counters->fallbacks += m.method == MappingMethod::Fallback;
                counters->trajectorySteps += static_cast<uint64_t>(m.steps);
            }
            const Vec3 t = SampleTexture(*e.texture, m.uv);
            c = a.modulate ? c * t : t;
        }
        color += w.weight * c;
    }
    if (start) counters->seconds += std::chrono::duration<double>(Clock::now() - *start).count();
    return color;
}

double TextureMapper::Height(const Node& root, const Vec3& pWorld) const {
    thread_local std::vector<PrimitiveWeight> weights;
    weights.clear();
    root.AccumulateWeights(pWorld, 1.0, weights);
    double h = 0;
    for (const PrimitiveWeight& w : weights) {  // eq. 3 over the heights
        const Entry& e = Find(w.primitive);
        if (!e.bump) continue;
        const Vec3 t = SampleTexture(*e.bump, MapUv(e, w, pWorld).uv);
        h += w.weight * w.primitive->GetAttributes().bumpScale *
             (0.2126 * t.x + 0.7152 * t.y + 0.0722 * t.z);
    }
    return h;
}

Vec3 TextureMapper::BumpNormal(const Node& root, const Vec3& pWorld, const Vec3& n,
                               double epsilon) const {
    const Vec3 t1 = AnyPerpendicular(n), t2 = glm::cross(n, t1);
    const double d1 =
        (Height(root, pWorld + epsilon * t1) - Height(root, pWorld - epsilon * t1)) / (2 * epsilon);
    const double d2 =
        (Height(root, pWorld + epsilon * t2) - Height(root, pWorld - epsilon * t2)) / (2 * epsilon);
    const Vec3 bumped = n - (d1 * t1 + d2 * t2);
    const double len = glm::length(bumped);
    return len > 0 && IsFinite(bumped) ? bumped / len : n;
}

}  // namespace blobtex
