// Zonenschein et al.'s trajectories (docs/maths.md, baselines): from a surface point, follow
// dp/ds = normalize((1 - w) n_F + w n_G) — n_F = -∇F/|∇F| the outward normal of the model's
// field, n_G the outward direction of the auxiliary surface G — until the path crosses G, and
// take G's (u, v) there. The same integrators as eq. 7 (Dormand–Prince 5(4) with error control
// and dense-output event location, or fixed-step Euler), so Table 1 compares methods, not
// integrators.
#pragma once

#include <vector>

#include "blobtex/attrib/auxiliary_surface.h"
#include "blobtex/attrib/trajectory.h"
#include "blobtex/blobtree/compiled_field.h"

namespace blobtex {

// The weight w of n_G. The 1998 paper's exact weights are not available (docs/maths.md, baselines),
// so the policy is a choice: Linear w = clamp(1 - F/T, 0, 1) (the default), Smooth its smoothstep
// 3w² - 2w³ (leaves the surface normal more slowly, turns to G more gently).
enum class AuxiliaryWeight { Linear, Smooth };
double AuxiliaryWeightAt(AuxiliaryWeight policy, double F, double iso) noexcept;

struct AuxiliaryTrace {
    TrajectoryStatus status = TrajectoryStatus::Straight;  // Straight: p is already outside G
    Vec3 end{0};  // where the path crosses G (or p itself for Straight and Fallback)
    int steps = 0;
    int evaluations = 0;  // of the flow's direction field, the first one included
};

// Traces p (the model's space) out to G. The integration's length scale is G's radius (the
// tolerance and step cap of `settings` are fractions of it); the path is guarded at
// settings.maxLengthScale × G.Reach(). Never loops unbounded, never returns NaN. If `path` is
// given, it receives the accepted points.
AuxiliaryTrace TraceToAuxiliarySurface(const CompiledField& model, double iso,
                                       const AuxiliarySurface& g, const Vec3& p,
                                       const TrajectorySettings& settings = {},
                                       AuxiliaryWeight weight = AuxiliaryWeight::Linear,
                                       std::vector<Vec3>* path = nullptr);
// The same for a model given as its node (compiles it each call).
inline AuxiliaryTrace TraceToAuxiliarySurface(const Node& model, double iso,
                                              const AuxiliarySurface& g, const Vec3& p,
                                              const TrajectorySettings& settings = {},
                                              AuxiliaryWeight weight = AuxiliaryWeight::Linear,
                                              std::vector<Vec3>* path = nullptr) {
    return TraceToAuxiliarySurface(CompiledField(model, iso), iso, g, p, settings, weight, path);
}

}  // namespace blobtex
