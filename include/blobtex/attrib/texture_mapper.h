// Texture coordinates and colours at a surface point: for each primitive with an eq.-3 weight,
// its (u, v) (closed form on its own parametrization, or, in blends, through the eq.-7
// trajectory), its texture looked up there, and the colours blended by eq. 3 — the looked-up
// colours, never the (u, v) themselves (DESIGN.md §1).
#pragma once

#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "blobtex/attrib/mapping.h"
#include "blobtex/attrib/texture.h"
#include "blobtex/attrib/trajectory.h"

namespace blobtex {

enum class MappingMode {
    None,    // colours only
    Direct,  // closed form everywhere (Sherstyuk-style baseline)
    Field,   // the paper's method: closed form where the §4.2 cull allows, else eq. 7
};

enum class MappingMethod { ClosedForm, Trajectory, Fallback };
const char* MappingMethodName(MappingMethod m);

struct PrimitiveMapping {
    Uv uv;
    MappingMethod method = MappingMethod::ClosedForm;
    int steps = 0;
    Vec3 end{0};  // where the path ends on C's L = 0 surface, in the primitive's own space
};

struct MappingCounters {
    uint64_t closedForm = 0, trajectories = 0, fallbacks = 0, trajectorySteps = 0;
    double seconds = 0;  // in texture mappings and look-ups (monotonic clock)
};

class TextureMapper {
  public:
    TextureMapper(const Node& root, const std::vector<const Primitive*>& primitives,
                  const std::map<std::string, TextureSpec>& textures, double iso, MappingMode mode,
                  const TrajectorySettings& trajectory = {});

    MappingMode Mode() const { return mode_; }
    // The mapping of one weighted primitive at the surface point pWorld.
    PrimitiveMapping Map(const PrimitiveWeight& w, const Vec3& pWorld) const;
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
    };
    const Entry& Find(const Primitive* p) const { return entries_.at(p); }
    // Map() without carrying the end point out to L = 0 (`end` is where (u, v) was taken).
    PrimitiveMapping MapUv(const Entry& e, const PrimitiveWeight& w, const Vec3& pWorld) const;

    MappingMode mode_;
    bool hasBump_ = false;
    TrajectorySettings trajectory_;
    std::unordered_map<const Primitive*, Entry> entries_;
};

}  // namespace blobtex
