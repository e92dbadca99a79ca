#include "blobtex/attrib/texture_mapper.h"

#include <algorithm>
#include <chrono>
#include <optional>

namespace blobtex {

namespace {
using Clock = std::chrono::steady_clock;

// A primitive's auxiliary surface (in its own space) seen in world space through the
// transforms above it; none under warps. Radii scale by the transform's largest stretch.
std::optional<AuxiliarySurface> WorldAuxiliary(AuxiliarySurface g, const PrimitiveContext& c) {
    Affine localFromWorld;
    for (const auto* chain : {&c.rootToBlend, &c.blendToPrimitive})
        for (const Node* n : *chain) {
            const Affine* down = n->AffineToChild();
            if (!down) return std::nullopt;
            localFromWorld = Compose(*down, localFromWorld);
        }
    const Affine worldFromLocal = localFromWorld.Inverse();
    g.from = worldFromLocal.Apply(g.from);
    g.to = worldFromLocal.Apply(g.to);
    g.center = worldFromLocal.Apply(g.center);
    g.seam = worldFromLocal.linear * g.seam;
    g.radius *= SpectralNorm(worldFromLocal.linear);
    return g;
}
// Sorts primitives along a Morton (Z-order) curve through their support boxes' centres.
void SortSpatially(std::vector<const Primitive*>& primitives) {
    if (primitives.size() < 2) return;
    Box bounds;
    for (const Primitive* p : primitives) bounds.Extend(p->SupportBox().Center());
    const Vec3 extent = glm::max(bounds.Extent(), Vec3(1e-300));
    const auto spread = [](uint64_t v) {  // 21 bits to every third bit of 63
        v &= 0x1fffff;
        v = (v | v << 32) & 0x1f00000000ffffULL;
        v = (v | v << 16) & 0x1f0000ff0000ffULL;
        v = (v | v << 8) & 0x100f00f00f00f00fULL;
        v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
        v = (v | v << 2) & 0x1249249249249249ULL;
        return v;
    };
    std::vector<std::pair<uint64_t, const Primitive*>> keyed;
    keyed.reserve(primitives.size());
    for (const Primitive* p : primitives) {
        const Vec3 u = (p->SupportBox().Center() - bounds.lo) / extent;
        uint64_t key = 0;
        for (int a = 0; a < 3; ++a)
            key |= spread(static_cast<uint64_t>(std::clamp(u[a], 0.0, 1.0) * 2097151)) << a;
        keyed.emplace_back(key, p);
    }
    std::sort(keyed.begin(), keyed.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    for (size_t i = 0; i < keyed.size(); ++i) primitives[i] = keyed[i].second;
}

MappingMethod MethodOf(TrajectoryStatus s) {
    return s == TrajectoryStatus::Straight    ? MappingMethod::ClosedForm
           : s == TrajectoryStatus::Converged ? MappingMethod::Trajectory
                                              : MappingMethod::Fallback;
}

// The nodes from `from` down to `target` (exclusive), outermost first; false if `target` is
// not in the tree.
bool FindPath(const Node& from, const Node* target, std::vector<const Node*>& path) {
    if (&from == target) return true;
    bool found = false;
    path.push_back(&from);
    from.ForEachChild([&](const Node& c) { found = found || FindPath(c, target, path); });
    if (!found) path.pop_back();
    return found;
}

bool NeedsContexts(MappingMode m) {
    return m == MappingMode::Field || m == MappingMode::ZonenscheinPerPrimitive;
}

void Count(MappingCounters* counters, const PrimitiveMapping& m) {
    if (!counters) return;
    // An auxiliary flow counts as a trajectory, or as a closed form when the point was already
    // outside the surface (no step), as eq. 7's do.
    counters->closedForm += m.method == MappingMethod::ClosedForm ||
                            (m.method == MappingMethod::Auxiliary && m.steps == 0);
    counters->trajectories += static_cast<uint64_t>(m.paths);
    counters->interpolated += m.interpolated;
    counters->pathMappings += m.method == MappingMethod::Trajectory ||
                              (m.method == MappingMethod::Auxiliary && m.steps > 0) ||
                              (m.method == MappingMethod::Fallback && m.paths > 0);
    counters->fallbacks += m.method == MappingMethod::Fallback;
    counters->trajectorySteps += static_cast<uint64_t>(m.steps);
    counters->trajectoryEvaluations += static_cast<uint64_t>(m.evaluations);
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

const NamedChoices<MappingMode>& MappingModeNames() {
    static const NamedChoices<MappingMode> names = [] {
        NamedChoices<MappingMode> all;
        for (MappingMode m : {MappingMode::Field, MappingMode::Direct, MappingMode::None,
                              MappingMode::ZonenscheinGlobal, MappingMode::ZonenscheinPerPrimitive})
            all.emplace_back(MappingModeName(m), m);
        return all;
    }();
    return names;
}

const char* MappingMethodName(MappingMethod m) {
    switch (m) {
        case MappingMethod::ClosedForm:
            return "closed-form";
        case MappingMethod::Trajectory:
            return "trajectory";
        case MappingMethod::Auxiliary:
            return "auxiliary";
        case MappingMethod::Fallback:
            return "fallback";
    }
    return "?";
}

TextureMapper::TextureMapper(const Node& root, const std::vector<const Primitive*>& primitives,
                             const std::map<std::string, TextureSpec>& textures, double iso,
                             MappingMode mode, const TrajectorySettings& trajectory,
                             const AuxiliaryMapping& auxiliary, const CompiledField* field)
    : root_(root),
      field_(field),
      textures_(textures),
      iso_(iso),
      trajectory_(trajectory),
      auxiliaryWeight_(auxiliary.weight) {
    for (const Primitive* p : primitives) hasBump_ |= !p->GetAttributes().bump.empty();
    RegionState& model = regions_.emplace_back();
    model.mode = mode;
    model.node = &root;
    model.surface = auxiliary.global;
    model.texture = auxiliary.globalTexture;
    std::vector<const Primitive*> textured;  // with a texture or a bump of their own or a region's
    if (mode != MappingMode::None) {
        for (const MappingRegion& r : auxiliary.regions) {
            RegionState& s = regions_.emplace_back();
            s.name = r.name;
            s.mode = r.mode.value_or(mode);
            s.node = r.node;
            s.surface = r.surface;
            s.placement = r.placement;
            if (!r.texture.empty()) s.texture = &textures_.at(r.texture);
            BLOBTEX_CHECK(FindPath(root, r.node, s.path));  // a region of another model
            for (const Primitive* p : r.primitives) {
                regionOf_[p] = static_cast<uint32_t>(regions_.size() - 1);
                if (s.texture && s.mode != MappingMode::None) textured.push_back(p);
            }
        }
    }
    bool zonenschein = false, contexts = false;
    for (const RegionState& r : regions_) {
        zonenschein |= r.mode == MappingMode::ZonenscheinGlobal ||
                       r.mode == MappingMode::ZonenscheinPerPrimitive;
        contexts |= NeedsContexts(r.mode);
    }
    if (!field_ && (zonenschein || hasBump_)) {
        ownField_ = std::make_unique<CompiledField>(root, iso);
        field_ = ownField_.get();
    }
    if (contexts)
        contexts_ =
            std::make_unique<PrimitiveContexts>(root, trajectory.ignoreHiddenPartners ? iso : -1);
    for (size_t i = 0; i < regions_.size(); ++i) {
        RegionState& r = regions_[i];
        if (r.mode != MappingMode::ZonenscheinGlobal) continue;
        if (i == 0) {
            r.field = field_;
        } else {
            r.ownField = std::make_unique<CompiledField>(*r.node, iso);
            r.field = r.ownField.get();
        }
        if (!r.surface) r.surface = FitAuxiliaryCylinder(*r.node, *r.field);
    }
    for (const Primitive* p : primitives) {
        const Attributes& a = p->GetAttributes();
        if (!a.texture.empty() || !a.bump.empty()) textured.push_back(p);
    }
    std::sort(textured.begin(), textured.end());
    textured.erase(std::unique(textured.begin(), textured.end()), textured.end());
    // Built in spatial order: consecutive partner queries then meet the same BVH nodes.
    SortSpatially(textured);
    entries_.reserve(textured.size());
    for (const Primitive* p : textured) {
        Entry& e = entries_.emplace(p, MakeEntry(*p)).first->second;
        AddCache(e);
        texturedEntries_.Insert(PrimitiveKey(p), &e);  // entries_' elements stay where they are
    }
}

TextureMapper::~TextureMapper() = default;

TextureMapper::Entry TextureMapper::MakeEntry(const Primitive& p) const {
    Entry e;
    e.region = RegionIndex(&p);
    const RegionState& region = regions_[e.region];
    e.mode = region.mode;
    if (contexts_ && NeedsContexts(e.mode)) e.context = contexts_->Of(p);
    e.context.primitive = &p;
    e.parametrization = MakeParametrization(p, iso_);
    const Attributes& a = p.GetAttributes();
    if (!a.texture.empty()) {
        e.texture = &textures_.at(a.texture);
        e.placement = &a.placement;
    }
    // The region's texture: over all of a zonenschein-global region, else for those without.
    if (region.texture && (e.mode == MappingMode::ZonenscheinGlobal || !e.texture)) {
        e.texture = region.texture;
        e.placement = &region.placement;
    }
    if (e.mode == MappingMode::None) e.texture = nullptr;  // a region left untextured
    if (!a.bump.empty()) e.bump = &textures_.at(a.bump);
    if (e.mode == MappingMode::ZonenscheinPerPrimitive)
        e.auxiliary = WorldAuxiliary(TightAuxiliarySurface(p), e.context);
    return e;
}

void TextureMapper::AddCache(Entry& e) const {
    const bool euler = trajectory_.integrator == TrajectoryIntegrator::Euler;
    if (e.mode == MappingMode::Field && e.context.blend && trajectory_.cache &&
        trajectory_.sampleDensity && !euler)
        e.cache = std::make_unique<EndPointCache>(e.context, trajectory_, cacheBudget_);
}

const TextureMapper::Entry& TextureMapper::Find(const Primitive* p) const {
    if (const Entry* e = Textured(p)) return *e;
    std::lock_guard<std::mutex> lock(lazyMutex_);
    std::unique_ptr<Entry>& e = lazy_[p];
    if (!e) {
        e = std::make_unique<Entry>(MakeEntry(*p));
        AddCache(*e);
    }
    return *e;
}

size_t TextureMapper::EntryCount() const {
    std::lock_guard<std::mutex> lock(lazyMutex_);
    return entries_.size() + lazy_.size();
}

EndPointCache::Counts TextureMapper::CacheCounts() const {
    EndPointCache::Counts sum;
    const auto add = [&](const Entry& e) {
        if (!e.cache) return;
        const EndPointCache::Counts c = e.cache->GetCounts();
        sum.blocks += c.blocks;
        sum.accepted += c.accepted;
        sum.nodePaths += c.nodePaths;
    };
    for (const auto& [p, e] : entries_) add(e);
    std::lock_guard<std::mutex> lock(lazyMutex_);
    for (const auto& [p, e] : lazy_) add(*e);
    return sum;
}

PrimitiveMapping TextureMapper::MapOnAuxiliary(const CompiledField& field,
                                               const AuxiliarySurface& g,
                                               std::span<const Node* const> path,
                                               const Vec3& pWorld) const {
    Vec3 p = pWorld;
    for (const Node* n : path) p = n->ToChild(p);
    const AuxiliaryTrace t =
        TraceToAuxiliarySurface(field, iso_, g, p, trajectory_, auxiliaryWeight_);
    PrimitiveMapping m;
    m.uv = g.Map(t.end);
    m.steps = t.steps;
    m.evaluations = t.evaluations;
    m.end = t.end;
    m.paths = t.steps > 0;
    m.method =
        t.status == TrajectoryStatus::Fallback ? MappingMethod::Fallback : MappingMethod::Auxiliary;
    return m;
}

PrimitiveMapping TextureMapper::Map(const PrimitiveWeight& w, const Vec3& pWorld) const {
    const RegionState& r = Region(w.primitive);
    if (r.mode == MappingMode::ZonenscheinGlobal) return MapOnRegion(r, pWorld);
    const Entry& e = Find(w.primitive);
    if (e.auxiliary) return MapOnAuxiliary(*field_, *e.auxiliary, {}, pWorld);
    PrimitiveMapping m = MapUv(e, w, pWorld);
    // The path's end on C's L = 0 surface (r = R): radially from p.
    const SkeletonQuery q = w.primitive->GetSkeleton().Closest(m.end);
    m.end = OntoSupportBoundary(q, m.end);
    return m;
}

PrimitiveMapping TextureMapper::MapUv(const Entry& e, const PrimitiveWeight& w,
                                      const Vec3& pWorld) const {
    if (e.mode == MappingMode::ZonenscheinGlobal) return MapOnRegion(regions_[e.region], pWorld);
    if (e.auxiliary) return MapOnAuxiliary(*field_, *e.auxiliary, {}, pWorld);
    PrimitiveMapping m;
    Vec3 p = w.localPoint;
    if (e.mode == MappingMode::ZonenscheinPerPrimitive) m.method = MappingMethod::Fallback;
    if (e.mode == MappingMode::Field) {
        const TrajectoryResult t = e.cache ? e.cache->Trace(pWorld)
                                           : TraceToSkeletonSurface(e.context, pWorld, trajectory_);
        p = t.endLocal;
        m.steps = t.steps;
        m.evaluations = t.evaluations;
        m.paths = t.paths;
        m.interpolated = t.interpolated;
        m.method = MethodOf(t.status);
    }
    m.uv = e.parametrization->Map(p);
    m.end = p;  // where the mapping was taken; Map() carries it out to L = 0
    return m;
}

// Eq. 3 over the primitives' colours, each textured one looked up at its mapping,
// mappingOf(i, its entry or null). A zonenschein-global region's primitives all take its
// texture (when it has one).
template <class MappingOf>
Vec3 TextureMapper::BlendColors(const std::vector<PrimitiveWeight>& weights,
                                const MappingOf& mappingOf, MappingCounters* counters) const {
    // Timed from the first texture look-up on (one pair of clock reads per textured point:
    // reading the clock per primitive would cost more than a closed-form mapping).
    std::optional<Clock::time_point> start;
    Vec3 color(0);
    if (Mode() == MappingMode::None) {
        for (const PrimitiveWeight& w : weights)
            color += w.weight * w.primitive->GetAttributes().color;
        return color;
    }
    for (size_t i = 0; i < weights.size(); ++i) {  // eq. 3 over looked-up colours
        const PrimitiveWeight& w = weights[i];
        const Attributes& a = w.primitive->GetAttributes();
        Vec3 c = a.color;
        const TextureSpec* texture = nullptr;
        const TexturePlacement* placement = nullptr;
        const Entry* e = Textured(w.primitive);  // one look-up, handed on to the mapping
        if (e) {
            texture = e->texture;
            placement = e->placement;
        } else if (const RegionState& r = Region(w.primitive);
                   r.mode == MappingMode::ZonenscheinGlobal && r.texture) {
            texture = r.texture;  // the model's global texture over untextured primitives
            placement = &r.placement;
        }
        if (texture) {
            if (counters && counters->timed && !start) start = Clock::now();
            const Vec3 t =
                SampleTexture(*texture, placement->Apply(mappingOf(i, e).uv), w.localPoint);
            c = a.modulate ? c * t : t;
        }
        color += w.weight * c;
    }
    if (start) counters->seconds += std::chrono::duration<double>(Clock::now() - *start).count();
    return color;
}

Vec3 TextureMapper::Color(const std::vector<PrimitiveWeight>& weights, const Vec3& pWorld,
                          MappingCounters* counters) const {
    // A zonenschein-global region's one flow serves all its primitives at this point.
    struct Taken {
        uint32_t region;
        PrimitiveMapping mapping;
    };
    thread_local std::vector<Taken> taken;
    taken.clear();
    const auto mappingOf = [&](size_t i, const Entry* textured) {
        const PrimitiveWeight& w = weights[i];
        const uint32_t region = RegionIndex(w.primitive);
        if (regions_[region].mode == MappingMode::ZonenscheinGlobal) {
            for (const Taken& t : taken)
                if (t.region == region) return t.mapping;
            taken.push_back({region, MapOnRegion(regions_[region], pWorld)});
            Count(counters, taken.back().mapping);
            return taken.back().mapping;
        }
        const PrimitiveMapping m = MapUv(*textured, w, pWorld);
        Count(counters, m);
        return m;
    };
    return BlendColors(weights, mappingOf, counters);
}

Vec3 TextureMapper::Color(const std::vector<PrimitiveWeight>& weights,
                          const std::vector<PrimitiveMapping>& mappings) const {
    return BlendColors(
        weights, [&](size_t i, const Entry*) { return mappings.at(i); }, nullptr);
}

double TextureMapper::Height(const Vec3& pWorld) const {
    if (!hasBump_) return 0;  // (and no field was compiled)
    thread_local std::vector<PrimitiveWeight> weights;
    field_->SampleWithShares(pWorld, weights);
    double h = 0;
    for (const PrimitiveWeight& w : weights) {  // eq. 3 over the heights
        const Entry* e = Textured(w.primitive);
        if (!e || !e->bump) continue;
        const Vec3 t = SampleTexture(
            *e->bump, w.primitive->GetAttributes().placement.Apply(MapUv(*e, w, pWorld).uv),
            w.localPoint);
        h += w.weight * w.primitive->GetAttributes().bumpScale *
             (0.2126 * t.x + 0.7152 * t.y + 0.0722 * t.z);
    }
    return h;
}

Vec3 TextureMapper::BumpNormal(const Vec3& pWorld, const Vec3& n, double epsilon) const {
    const Vec3 t1 = AnyPerpendicular(n), t2 = glm::cross(n, t1);
    const double d1 =
        (Height(pWorld + epsilon * t1) - Height(pWorld - epsilon * t1)) / (2 * epsilon);
    const double d2 =
        (Height(pWorld + epsilon * t2) - Height(pWorld - epsilon * t2)) / (2 * epsilon);
    const Vec3 bumped = n - (d1 * t1 + d2 * t2);
    const double len = glm::length(bumped);
    return len > 0 && IsFinite(bumped) ? bumped / len : n;
}

}  // namespace blobtex
