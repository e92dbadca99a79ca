// Texture coordinates and colours at a surface point: for each primitive with an eq.-3 weight,
// its (u, v) (closed form on its own parametrization, or, in blends, through the eq.-7
// trajectory), its texture looked up there, and the colours blended by eq. 3 — the looked-up
// colours, never the (u, v) themselves (docs/maths.md).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "blobtex/attrib/auxiliary_trajectory.h"
#include "blobtex/attrib/end_point_cache.h"
#include "blobtex/attrib/mapping.h"
#include "blobtex/attrib/texture.h"
#include "blobtex/attrib/trajectory.h"
#include "blobtex/core/flat_key_map.h"
#include "blobtex/core/named_choices.h"

namespace blobtex {

enum class MappingMode {
    None,    // colours only
    Direct,  // closed form everywhere (Sherstyuk-style baseline)
    Field,   // the paper's method: closed form where the §4.2 cull allows, else eq. 7
    // Zonenschein et al. (docs/maths.md, baselines): one auxiliary surface around the whole model
    // and one texture for it (Figure 7(a)), or a tight one per primitive, colours blended by eq. 3
    // (Figure 7(b)). Every shading point follows a trajectory.
    ZonenscheinGlobal,
    ZonenscheinPerPrimitive,
};
const char* MappingModeName(MappingMode m);
// Every mode by its name (core/named_choices.h), field first.
const NamedChoices<MappingMode>& MappingModeNames();

// How a primitive's (u, v) was found: its closed form; an eq.-7 trajectory; an auxiliary
// surface's (u, v) where a Zonenschein flow crossed it (or at the point, already outside it);
// or the closed form after a path that failed.
enum class MappingMethod { ClosedForm, Trajectory, Auxiliary, Fallback };
const char* MappingMethodName(MappingMethod m);

struct PrimitiveMapping {
    Uv uv;
    MappingMethod method = MappingMethod::ClosedForm;
    int steps = 0;
    int evaluations = 0;        // of the path's direction field (eq. 7's, or Zonenschein's flow)
    int paths = 0;              // integrated for this mapping (an end-point cache's block: several)
    bool interpolated = false;  // eq. 7's end point from an end-point cache
    // Where the path ends: on C's L = 0 surface in the primitive's own space, or, for the
    // Zonenschein modes, on the auxiliary surface in world space.
    Vec3 end{0};
};

// A subtree mapped its own way (a model node's `mapping:`), so that the paper's method and
// Zonenschein et al.'s co-exist in one model (§5: the seashell's whorls through one auxiliary
// surface each, its spikes and bumps by eq. 7). A primitive belongs to its nearest enclosing
// region; the rest of the model keeps the mapper's mode. Colours still blend by eq. 3 across
// the regions' boundaries: only the (u, v) each primitive's texture is looked up at differ.
struct MappingRegion {
    std::string name;                 // the node's `name`
    const Node* node = nullptr;       // the subtree's root, inside the mapped model
    std::optional<MappingMode> mode;  // absent: the model's (a region for its texture alone)
    // zonenschein-global: the region's one auxiliary surface, in the node's own space (fitted
    // to the subtree when absent); the flow follows the subtree's own field.
    std::optional<AuxiliarySurface> surface;
    // The region's texture: under zonenschein-global it covers every primitive of the region
    // (one texture for the whole region); under the other modes it is the texture of the
    // region's primitives that have none of their own. Empty: none.
    std::string texture;
    TexturePlacement placement;
    std::vector<const Primitive*> primitives;  // those for which it is the nearest region
};

// The auxiliary surfaces of the Zonenschein modes, and the model's mapping regions.
struct AuxiliaryMapping {
    std::optional<AuxiliarySurface> global;      // the scene's; fitted to the model when absent
    const TextureSpec* globalTexture = nullptr;  // else each primitive's own texture
    AuxiliaryWeight weight = AuxiliaryWeight::Linear;
    std::span<const MappingRegion> regions;  // ignored when the mode is None
};

struct MappingCounters {
    uint64_t closedForm = 0, trajectories = 0, fallbacks = 0, trajectorySteps = 0;
    uint64_t trajectoryEvaluations = 0;  // of the paths' direction fields
    uint64_t interpolated = 0;           // eq.-7 mappings whose end point an end-point cache gave
    // Mappings whose (u, v) came from a path's end, traced or interpolated (not closed form):
    // with a cache, fewer paths than these are traced.
    uint64_t pathMappings = 0;
    // In texture mappings and look-ups (a monotonic clock), when `timed`: two clock reads per
    // textured point cost about a third of a closed-form mapping, so they are not read unless
    // somebody asks for the time.
    double seconds = 0;
    bool timed = false;

    // Sums another's counts and time (a thread's into a whole render's).
    MappingCounters& operator+=(const MappingCounters& o) {
        closedForm += o.closedForm;
        trajectories += o.trajectories;
        fallbacks += o.fallbacks;
        trajectorySteps += o.trajectorySteps;
        trajectoryEvaluations += o.trajectoryEvaluations;
        interpolated += o.interpolated;
        pathMappings += o.pathMappings;
        seconds += o.seconds;
        return *this;
    }
};

// Set-up is linear in the textured primitives: the mapping state of a primitive (its
// parametrization, texture, trajectory context, auxiliary surface) is built up front only for
// primitives with a texture or a bump map, and on first use (probes, the uv AOV) for the rest.
class TextureMapper {
  public:
    // `field` is the model's compiled field, for the Zonenschein flows and bump weights; when
    // null, the mapper compiles one itself if it needs it.
    TextureMapper(const Node& root, const std::vector<const Primitive*>& primitives,
                  const std::map<std::string, TextureSpec>& textures, double iso, MappingMode mode,
                  const TrajectorySettings& trajectory = {}, const AuxiliaryMapping& auxiliary = {},
                  const CompiledField* field = nullptr);
    ~TextureMapper();

    // The mode of the model outside its regions (None: no texturing anywhere).
    MappingMode Mode() const { return regions_[0].mode; }
    // The mapping of one weighted primitive at the surface point pWorld (under
    // zonenschein-global, its region's one mapping, the same for every primitive there).
    PrimitiveMapping Map(const PrimitiveWeight& w, const Vec3& pWorld) const;
    // The mode of the primitive's region and that region's name (empty outside the regions).
    MappingMode ModeOf(const Primitive* p) const { return Region(p).mode; }
    const std::string& RegionOf(const Primitive* p) const { return Region(p).name; }
    // The global auxiliary surface (when the model's mode is ZonenscheinGlobal).
    const std::optional<AuxiliarySurface>& GlobalSurface() const { return regions_[0].surface; }
    // Eq. 3 over the primitives' colours, textured ones looked up at their (u, v).
    Vec3 Color(const std::vector<PrimitiveWeight>& weights, const Vec3& pWorld,
               MappingCounters* counters = nullptr) const;
    // The same from mappings already taken, mappings[i] = Map(weights[i], pWorld) (a probe
    // reports them and colours with them, tracing each trajectory once).
    Vec3 Color(const std::vector<PrimitiveWeight>& weights,
               const std::vector<PrimitiveMapping>& mappings) const;

    // Whether any primitive has a bump map.
    bool HasBump() const { return hasBump_; }
    // The bump height at pWorld: eq. 3 over the primitives' bump heights (scale × luminance of
    // their bump texture at their (u, v)), with the weights of the compiled field there.
    double Height(const Vec3& pWorld) const;
    // The shading normal perturbed by the tangential gradient of the height (central
    // differences over `epsilon` along two tangents): n' = normalize(n - ∇_t H).
    Vec3 BumpNormal(const Vec3& pWorld, const Vec3& n, double epsilon) const;
    // How many primitives have mapping state (textured ones, and those asked for since).
    size_t EntryCount() const;
    // The end-point caches' blocks and paths so far, summed over the primitives.
    EndPointCache::Counts CacheCounts() const;

  private:
    // The model outside its regions (regions_[0], over the whole tree) or one region.
    struct RegionState {
        std::string name;
        MappingMode mode = MappingMode::Field;
        const Node* node = nullptr;
        std::vector<const Node*> path;         // from the model's root down to `node`, exclusive
        const CompiledField* field = nullptr;  // zonenschein-global: the subtree's field
        std::unique_ptr<CompiledField> ownField;
        std::optional<AuxiliarySurface> surface;  // zonenschein-global, in `node`'s space
        const TextureSpec* texture = nullptr;
        TexturePlacement placement;
    };
    struct Entry {
        uint32_t region = 0;  // in regions_
        MappingMode mode = MappingMode::Field;
        std::unique_ptr<Parametrization> parametrization;
        const TextureSpec* texture = nullptr;
        const TexturePlacement* placement = nullptr;  // where `texture` sits on the (u, v)
        const TextureSpec* bump = nullptr;
        PrimitiveContext context;
        // ZonenscheinPerPrimitive: the tight auxiliary surface in world space (absent under
        // warps, where the closed form is used and counted as a fallback).
        std::optional<AuxiliarySurface> auxiliary;
        // Field mode in a blend: eq. 7's end points (absent when the settings trace every path).
        std::unique_ptr<EndPointCache> cache;
    };
    // The index in regions_ of the primitive's region (0 outside them: no look-up without).
    uint32_t RegionIndex(const Primitive* p) const {
        if (regionOf_.empty()) return 0;
        const auto it = regionOf_.find(p);
        return it == regionOf_.end() ? 0 : it->second;
    }
    const RegionState& Region(const Primitive* p) const { return regions_[RegionIndex(p)]; }
    // Zonenschein's flow from pWorld out to a region's auxiliary surface (g, in the space
    // where `field` is), the point carried down `path` first.
    PrimitiveMapping MapOnAuxiliary(const CompiledField& field, const AuxiliarySurface& g,
                                    std::span<const Node* const> path, const Vec3& pWorld) const;
    PrimitiveMapping MapOnRegion(const RegionState& r, const Vec3& pWorld) const {
        return MapOnAuxiliary(*r.field, *r.surface, r.path, pWorld);
    }
    template <class MappingOf>
    Vec3 BlendColors(const std::vector<PrimitiveWeight>& weights, const MappingOf& mappingOf,
                     MappingCounters* counters) const;
    Entry MakeEntry(const Primitive& p) const;
    // Gives a field-mode entry in a blend its end-point cache, once it sits where it stays.
    void AddCache(Entry& e) const;
    // The textured primitive's entry, or null for untextured ones.
    const Entry* Textured(const Primitive* p) const {
        const Entry* const* e = texturedEntries_.Find(PrimitiveKey(p));
        return e ? *e : nullptr;
    }
    static uint64_t PrimitiveKey(const Primitive* p) {
        return MixKey(reinterpret_cast<uintptr_t>(p));  // never 0: p is not null
    }
    // Any primitive's entry, built on first use for the untextured ones.
    const Entry& Find(const Primitive* p) const;
    // Map() without carrying the end point out to L = 0 (`end` is where (u, v) was taken).
    PrimitiveMapping MapUv(const Entry& e, const PrimitiveWeight& w, const Vec3& pWorld) const;

    const Node& root_;
    const CompiledField* field_ = nullptr;  // the Zonenschein flows and bump weights use it
    std::unique_ptr<CompiledField> ownField_;
    std::unique_ptr<PrimitiveContexts> contexts_;  // Field and per-primitive modes
    const std::map<std::string, TextureSpec>& textures_;
    double iso_;
    bool hasBump_ = false;
    TrajectorySettings trajectory_;
    AuxiliaryWeight auxiliaryWeight_;
    // The end-point caches' blocks, shared by all of them: about 70 MB.
    std::shared_ptr<EndPointCache::Budget> cacheBudget_ =
        std::make_shared<EndPointCache::Budget>(int64_t{1} << 15);
    std::vector<RegionState> regions_;                         // [0]: outside every region
    std::unordered_map<const Primitive*, uint32_t> regionOf_;  // the regions' primitives
    std::unordered_map<const Primitive*, Entry> entries_;      // textured primitives
    // entries_ looked up by every textured point: std::unordered_map's prime bucket count is
    // a 64-bit division per look-up.
    FlatKeyMap<const Entry*> texturedEntries_;
    mutable std::mutex lazyMutex_;
    mutable std::unordered_map<const Primitive*, std::unique_ptr<Entry>> lazy_;  // the others
};

}  // namespace blobtex
