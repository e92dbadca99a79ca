// Texture coordinates and colours at a surface point: for each primitive with an eq.-3 weight,
// its (u, v) (closed form on its own parametrization, or, in blends, through the eq.-7
// trajectory), its texture looked up there, and the colours blended by eq. 3 — the looked-up
// colours, never the (u, v) themselves (DESIGN.md §1).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "blobtex/attrib/auxiliary_trajectory.h"
#include "blobtex/attrib/mapping.h"
#include "blobtex/attrib/texture.h"
#include "blobtex/attrib/trajectory.h"

namespace blobtex {

enum class MappingMode {
    None,    // colours only
    Direct,  // closed form everywhere (Sherstyuk-style baseline)
    Field,   // the paper's method: closed form where the §4.2 cull allows, else eq. 7
    // Zonenschein et al. (DESIGN.md §2): one auxiliary surface around the whole model and one
    // texture for it (Figure 7(a)), or a tight one per primitive, colours blended by eq. 3
    // (Figure 7(b)). Every shading point follows a trajectory.
    ZonenscheinGlobal,
    ZonenscheinPerPrimitive,
};
const char* MappingModeName(MappingMode m);

enum class MappingMethod { ClosedForm, Trajectory, Fallback };
const char* MappingMethodName(MappingMethod m);

struct PrimitiveMapping {
    Uv uv;
    MappingMethod method = MappingMethod::ClosedForm;
    int steps = 0;
    // Where the path ends: on C's L = 0 surface in the primitive's own space, or, for the
    // Zonenschein modes, on the auxiliary surface in world space.
    Vec3 end{0};
};

// The auxiliary surfaces of the Zonenschein modes.
struct AuxiliaryMapping {
    std::optional<AuxiliarySurface> global;      // the scene's; fitted to the model when absent
    const TextureSpec* globalTexture = nullptr;  // else the first primitive texture in the tree
    AuxiliaryWeight weight = AuxiliaryWeight::Linear;
};

struct MappingCounters {
    uint64_t closedForm = 0, trajectories = 0, fallbacks = 0, trajectorySteps = 0;
    double seconds = 0;  // in texture mappings and look-ups (monotonic clock)
};

class TextureMapper {
  public:
    TextureMapper(const Node& root, const std::vector<const Primitive*>& primitives,
                  const std::map<std::string, TextureSpec>& textures, double iso, MappingMode mode,
                  const TrajectorySettings& trajectory = {},
                  const AuxiliaryMapping& auxiliary = {});

    MappingMode Mode() const { return mode_; }
    // The mapping of one weighted primitive at the surface point pWorld (for
    // ZonenscheinGlobal, the model's one mapping, the same for every primitive).
    PrimitiveMapping Map(const PrimitiveWeight& w, const Vec3& pWorld) const;
    // The global auxiliary surface (ZonenscheinGlobal only).
    const std::optional<AuxiliarySurface>& GlobalSurface() const { return global_; }
    // Eq. 3 over the primitives' colours, textured ones looked up at their (u, v).
    Vec3 Color(const std::vector<PrimitiveWeight>& weights, const Vec3& pWorld,
               MappingCounters* counters = nullptr) const;

    // Whether any primitive has a bump map.
    bool HasBump() const { return hasBump_; }
    // The bump height at pWorld: eq. 3 over the primitives' bump heights (scale × luminance of
    // their bump texture at their (u, v)); `root` gives the weights there.
    double Height(const Node& root, const Vec3& pWorld) const;
    // The shading normal perturbed by the tangential gradient of the height (central
    // differences over `epsilon` along two tangents): n' = normalize(n - ∇_t H).
    Vec3 BumpNormal(const Node& root, const Vec3& pWorld, const Vec3& n, double epsilon) const;

  private:
    struct Entry {
        std::unique_ptr<Parametrization> parametrization;
        const TextureSpec* texture = nullptr;
        const TextureSpec* bump = nullptr;
        PrimitiveContext context;
        // ZonenscheinPerPrimitive: the tight auxiliary surface in world space (absent under
        // warps, where the closed form is used and counted as a fallback).
        std::optional<AuxiliarySurface> auxiliary;
    };
    PrimitiveMapping MapOnAuxiliary(const AuxiliarySurface& g, const Vec3& pWorld) const;
    const Entry& Find(const Primitive* p) const { return entries_.at(p); }
    // Map() without carrying the end point out to L = 0 (`end` is where (u, v) was taken).
    PrimitiveMapping MapUv(const Entry& e, const PrimitiveWeight& w, const Vec3& pWorld) const;

    const Node& root_;
    NodeSampler rootSampler_;  // the Zonenschein flows sample the model through it
    double iso_;
    MappingMode mode_;
    bool hasBump_ = false;
    TrajectorySettings trajectory_;
    AuxiliaryWeight auxiliaryWeight_;
    std::optional<AuxiliarySurface> global_;
    const TextureSpec* globalTexture_ = nullptr;
    std::unordered_map<const Primitive*, Entry> entries_;
};

}  // namespace blobtex
