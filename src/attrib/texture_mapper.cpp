#include "blobtex/attrib/texture_mapper.h"

#include <chrono>
#include <optional>

#include "blobtex/blobtree/transform.h"

namespace blobtex {

namespace {
using Clock = std::chrono::steady_clock;

// A primitive's auxiliary surface (in its own space) seen in world space through the
// transforms above it; none under warps. Radii scale by the transform's largest stretch.
std::optional<AuxiliarySurface> WorldAuxiliary(AuxiliarySurface g, const PrimitiveContext& c) {
    Affine localFromWorld;
    for (const auto* chain : {&c.rootToBlend, &c.blendToPrimitive})
        for (const Node* n : *chain) {
            const auto* t = dynamic_cast<const TransformNode*>(n);
            if (!t) return std::nullopt;
            localFromWorld = Compose(t->LocalFromWorld(), localFromWorld);
        }
    const Affine worldFromLocal = localFromWorld.Inverse();
    g.from = worldFromLocal.Apply(g.from);
    g.to = worldFromLocal.Apply(g.to);
    g.center = worldFromLocal.Apply(g.center);
    g.seam = worldFromLocal.linear * g.seam;
    g.radius *= SpectralNorm(worldFromLocal.linear);
    return g;
}
MappingMethod MethodOf(TrajectoryStatus s) {
    return s == TrajectoryStatus::Straight    ? MappingMethod::ClosedForm
           : s == TrajectoryStatus::Converged ? MappingMethod::Trajectory
                                              : MappingMethod::Fallback;
}
}  // namespace

const char* MappingModeName(MappingMode m) {
    switch (m) {
        case MappingMode::None:
            return "none";
        case MappingMode::Direct:
            return "direct";
        case MappingMode::Field:
            return "field";
        case MappingMode::ZonenscheinGlobal:
            return "zonenschein-global";
        case MappingMode::ZonenscheinPerPrimitive:
            return "zonenschein-per-primitive";
    }
    return "?";
}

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
                             MappingMode mode, const TrajectorySettings& trajectory,
                             const AuxiliaryMapping& auxiliary)
    : root_(root),
      rootSampler_(root),
      iso_(iso),
      mode_(mode),
      trajectory_(trajectory),
      auxiliaryWeight_(auxiliary.weight) {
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
        if (mode == MappingMode::ZonenscheinPerPrimitive)
            e.auxiliary = WorldAuxiliary(TightAuxiliarySurface(*p), e.context);
        entries_.emplace(p, std::move(e));
    }
    if (mode == MappingMode::ZonenscheinGlobal) {
        global_ = auxiliary.global ? *auxiliary.global : FitAuxiliaryCylinder(root, iso);
        globalTexture_ = auxiliary.globalTexture;
        for (const Primitive* p : primitives)
            if (!globalTexture_ && entries_.at(p).texture) globalTexture_ = entries_.at(p).texture;
    }
}

PrimitiveMapping TextureMapper::MapOnAuxiliary(const AuxiliarySurface& g,
                                               const Vec3& pWorld) const {
    const AuxiliaryTrace t =
        TraceToAuxiliarySurface(rootSampler_, iso_, g, pWorld, trajectory_, auxiliaryWeight_);
    PrimitiveMapping m;
    m.uv = g.Map(t.end);
    m.steps = t.steps;
    m.end = t.end;
    m.method = MethodOf(t.status);
    return m;
}

PrimitiveMapping TextureMapper::Map(const PrimitiveWeight& w, const Vec3& pWorld) const {
    if (mode_ == MappingMode::ZonenscheinGlobal) return MapOnAuxiliary(*global_, pWorld);
    const Entry& e = Find(w.primitive);
    if (e.auxiliary) return MapOnAuxiliary(*e.auxiliary, pWorld);
    PrimitiveMapping m = MapUv(e, w, pWorld);
    // The path's end on C's L = 0 surface (r = R): radially from p.
    const SkeletonQuery q = w.primitive->GetSkeleton().Closest(m.end);
    if (q.distance > 0) m.end = q.closest + (q.supportRadius / q.distance) * (m.end - q.closest);
    return m;
}

PrimitiveMapping TextureMapper::MapUv(const Entry& e, const PrimitiveWeight& w,
                                      const Vec3& pWorld) const {
    if (e.auxiliary) return MapOnAuxiliary(*e.auxiliary, pWorld);
    PrimitiveMapping m;
    Vec3 p = w.localPoint;
    if (mode_ == MappingMode::ZonenscheinPerPrimitive) m.method = MappingMethod::Fallback;
    if (mode_ == MappingMode::Field) {
        const TrajectoryResult t = TraceToSkeletonSurface(e.context, pWorld, trajectory_);
        p = t.endLocal;
        m.steps = t.steps;
        m.method = MethodOf(t.status);
    }
    m.uv = e.parametrization->Map(p);
    m.end = p;  // where the mapping was taken; Map() carries it out to L = 0
    return m;
}

Vec3 TextureMapper::Color(const std::vector<PrimitiveWeight>& weights, const Vec3& pWorld,
                          MappingCounters* counters) const {
    // Timed from the first texture look-up on (one pair of clock reads per textured point:
    // reading the clock per primitive would cost more than a closed-form mapping).
    std::optional<Clock::time_point> start;
    const auto lookUp = [&](const TextureSpec& texture, const PrimitiveMapping& m) {
        if (counters) {
            counters->closedForm += m.method == MappingMethod::ClosedForm;
            counters->trajectories += m.method == MappingMethod::Trajectory;
            counters->fallbacks += m.method == MappingMethod::Fallback;
            counters->trajectorySteps += static_cast<uint64_t>(m.steps);
        }
        return SampleTexture(texture, m.uv);
    };
    Vec3 color(0);
    if (mode_ == MappingMode::ZonenscheinGlobal && globalTexture_ && !weights.empty()) {
        // One texture for the whole model: it replaces the colours of all primitives.
        if (counters) start = Clock::now();
        color = lookUp(*globalTexture_, MapOnAuxiliary(*global_, pWorld));
    } else {
        for (const PrimitiveWeight& w : weights) {  // eq. 3 over looked-up colours
            const Attributes& a = w.primitive->GetAttributes();
            Vec3 c = a.color;
            const Entry& e = Find(w.primitive);
            if (mode_ != MappingMode::None && mode_ != MappingMode::ZonenscheinGlobal &&
                e.texture) {
                if (counters && !start) start = Clock::now();
                const Vec3 t = lookUp(*e.texture, MapUv(e, w, pWorld));
                c = a.modulate ? c * t : t;
            }
            color += w.weight * c;
        }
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
