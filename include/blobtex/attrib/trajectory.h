// Eq. 7, the field-interpolated mapping of blends (§4.2, corrected in docs/maths.md): a surface
// point p0 of the blend S is carried to the L = 0 surface of its primitive C (dist_C = R_C)
// along dp/ds = -V/|V|, V = (1 - k)∇f_C + k∇F_S, k = clamp(c_C f_C, 0, 1), integrated in arc
// length by Dormand–Prince 5(4) with error control and located on the event dist_C = R_C by
// Illinois root finding (math/bracketed_root.h) on the step's dense output. The (u, v) come
// from C's parametrization at the end. Before and during the integration the §4.2 cull is
// tried: once the straight radial path to C's L = 0 surface meets no other support of S, the
// path is straight from there and the mapping is closed-form.
// Paper note: the paper's eq. 7 adds δ·V; with inward gradients that walks into the skeleton,
// so we step along -V. "The L = 0 level surface of C" is dist_C = R_C, where f_C = 0.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "blobtex/attrib/mapping.h"
#include "blobtex/attrib/straight_path_cull.h"
#include "blobtex/blobtree/compiled_field.h"
#include "blobtex/blobtree/node.h"
#include "blobtex/blobtree/primitive_sampler.h"
#include "blobtex/math/ode_driver.h"

namespace blobtex {

enum class TrajectoryStatus { Straight, Converged, Fallback };

struct TrajectoryResult {
    TrajectoryStatus status = TrajectoryStatus::Straight;
    Vec3 endLocal{0};     // the end point in C's own space
    int steps = 0;        // accepted integration steps
    int evaluations = 0;  // of the direction field -V/|V|, the first one included
    int paths = 0;        // paths integrated: 1, or 0 when straight, or a cache's lattice paths
    bool interpolated = false;  // the end point came from an EndPointCache's interpolation
};

// Where a primitive sits in the tree, for the trajectory: its blend S and the transforms and
// warps on the way from the root to S and from S to C. S is the surface C contributes to: from
// C up past anything to the nearest blend, then on up through blends, transforms and warps
// (nested blends are one surface), stopping below the first CSG node above a blend.
struct PrimitiveContext {
    const Primitive* primitive = nullptr;
    const Node* blend = nullptr;                // S, or null when C blends with nothing
    std::vector<const Node*> rootToBlend;       // transform and warp nodes, outermost first
    std::vector<const Node*> blendToPrimitive;  // likewise, from S down to C
    bool rigid = true;                          // blendToPrimitive are affine transforms only
    Affine blendFromPrimitive;                  // when rigid: their composed inverse
    // C's support radius in S's space, where eq. 7 is integrated: through transforms, scaled
    // by their largest stretch (a whorl copy scaled 13 times has steps 13 times longer);
    // through warps, as in C's own space. Once per context: a spectral norm is not free.
    double supportRadiusInBlend = 0;
    // S's other primitives reached through sums (so in S's own space) whose support box
    // overlaps C's: all that can bend C's trajectories when S is a plain sum.
    std::vector<const Primitive*> partners;
    bool partnersExact = true;  // S is a sum of primitives only, C among them
    // S's compiled field (when S is not a plain sum of primitives, ∇F_S comes from it).
    std::shared_ptr<const CompiledField> blendField;
    // Partners whose support provably holds no point of the surface (F_S < T on all of it):
    // a blob hidden inside C's support. Filled when the contexts are built with an iso value.
    std::vector<const Primitive*> hidden;
    // The §4.2 cull over the other subtrees between S and C (shared: contexts are copied).
    std::shared_ptr<const StraightPathCull> cull;
    // C and its partners, sampled inline (partnerSamplers[i] is partners[i]); the partners'
    // samplers belong to S's index, shared by every context of S (one per primitive, not one
    // per pair), which `blendIndex` keeps alive.
    PrimitiveSampler sampler;
    std::vector<const PrimitiveSampler*> partnerSamplers;
    std::shared_ptr<const void> blendIndex;
};

// Builds primitives' contexts on demand, in time and memory linear in what is asked for. The
// tree is walked once (parent links); what the primitives of one blend S share is built once
// per S, on first use: the index of S's primitives with a BVH over their supports (a
// primitive's partners are those whose support box overlaps its own, found through the BVH:
// only they can be non-zero on C's trajectories, which stay inside C's support, where k =
// c_C f_C > 0 is what lets ∇F_S bend them), S's compiled field, and the siblings of each node
// for the §4.2 cull. Safe to call from several threads.
class PrimitiveContexts {
  public:
    // With an iso value, contexts also carry their hidden partners.
    explicit PrimitiveContexts(const Node& root, double iso = -1);
    ~PrimitiveContexts();
    PrimitiveContexts(const PrimitiveContexts&) = delete;
    PrimitiveContexts& operator=(const PrimitiveContexts&) = delete;

    // The context of a primitive of the tree.
    PrimitiveContext Of(const Primitive& primitive) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The contexts of every primitive of the tree (tests and plots; renders ask PrimitiveContexts
// for the textured ones only).
std::vector<PrimitiveContext> BuildPrimitiveContexts(const Node& root, double iso = -1);

enum class TrajectoryIntegrator { DormandPrince, BogackiShampine, Euler };
OdeMethod OdeMethodOf(TrajectoryIntegrator integrator);
// The tolerance (× the path's length scale) an unset TrajectorySettings::toleranceScale means.
double DefaultToleranceScale(OdeMethod method);
// The integrator an unset TrajectorySettings::integrator means for C's paths (see there).
TrajectoryIntegrator DefaultIntegrator(const PrimitiveContext& ctx);

// How far apart a caller's neighbouring samples lie on the surface near p (scene units):
// spacing + angle·|p − eye|. A render's: its pixel's angle over √spp from its eye; a mesh's: its
// lattice's cell.
struct SampleDensity {
    Vec3 eye{0};
    double angle = 0, spacing = 0;
    double SpacingAt(const Vec3& p) const { return spacing + angle * glm::length(p - eye); }
    // SpacingAt(p) ≤ s, without a square root (asked once per look-up by a cache).
    bool AtMost(const Vec3& p, double s) const {
        const double rest = s - spacing;
        if (rest < 0) return false;
        const Vec3 d = p - eye;
        return angle * angle * glm::dot(d, d) <= rest * rest;
    }
};

struct TrajectorySettings {
    // Unset: each kind of path takes what suits it. Eq. 7's paths are short (two steps, capped
    // at maxStepScale, aimed at boundaries and split at kinks), so where C's partners are known
    // exactly (a plain sum in C's space: the aims and kinks are found) Bogacki–Shampine's three
    // evaluations a step beat Dormand–Prince's six; elsewhere the error estimate alone guards
    // the steps, and Dormand–Prince's is the sharper. Zonenschein's flows are long and smooth:
    // Dormand–Prince.
    std::optional<TrajectoryIntegrator> integrator;
    // Euler's fixed arc-length step δ in scene units. Paper note: the paper steps δ·V; with V
    // unnormalised that never reaches dist = R (∇f_C vanishes there), so our Euler steps δ
    // along -V/|V|: the same curves, ending on the event.
    double eulerStep = 1e-3;
    // The local error tolerance per step, × R_C; unset: 1e-3 for Bogacki–Shampine, 1e-4 for
    // Dormand–Prince. Bogacki–Shampine's embedded 2nd-order estimate overstates the error of
    // the 3rd-order solution carried on, about tenfold on eq. 7's paths, so at 1e-3 R most of
    // their steps are as long as the cap below allows, and the cap sets their accuracy.
    std::optional<double> toleranceScale;
    // The step cap, × R_C (see FirstSupportCrossing for kinks); the first step is half of it.
    // Measured on 4 564 starts in the default scene's blend against a 1e-9 R reference, with
    // Bogacki–Shampine at 1e-3 R: the worst end point is off by 1.12e-4 R at a cap of 0.25
    // (the same at tolerances down to 1e-4 R: the cap decided those steps), 8.7e-5 R at 0.15,
    // 5.1e-5 R at 0.1; the default render then takes 3% and 7% more direction evaluations.
    double maxStepScale = 0.15;
    // Zonenschein's flows' step cap, × their auxiliary surface's scale: long, smooth flows
    // that reach it too (at 0.15, Figure 7(a)'s render took 37% more evaluations).
    double auxiliaryMaxStepScale = 0.25;
    double maxLengthScale = 3;  // arc length guard, × R_C
    int maxSteps = 400;
    // Beyond the paper (docs/maths.md, "tear"): hidden partners do not bend the trajectory, so a
    // small blob inside C's support that never reaches the surface cannot tear C's texture.
    bool ignoreHiddenPartners = false;
    // Beyond the paper: where a lattice block's paths show eq. 7's end point to be smooth, it is
    // interpolated from them instead of integrated (attrib/end_point_cache.h), where the samples
    // are dense enough for a block's paths to pay: renders and meshes say how dense theirs are
    // (none: probes and queries, which trace every path). Euler never caches: it reproduces the
    // paper's Table 1.
    bool cache = true;
    std::optional<SampleDensity> sampleDensity;
    // The coarse lattice's spacing h, × R_C in S's space (blocks that fail their test there are
    // refined once, to h/2): the interpolant's error goes as h³, about 1e-5 R at this spacing
    // on the default scene and 1e-6 R at half it.
    double cacheSpacingScale = 0.05;
    // A block's accepted error at its two test points, × R_C; they do not see all of it: the
    // worst error measured inside accepted blocks on the default scene is 4.1e-5 R_C.
    double cacheToleranceScale = 3e-5;
};

// Traces p (world space) to C's L = 0 surface. Never loops unbounded, never returns NaN.
// If `path` is given, it receives the accepted points of the path in S's space, from the start
// to the end (for plots).
TrajectoryResult TraceToSkeletonSurface(const PrimitiveContext& ctx, const Vec3& pWorld,
                                        const TrajectorySettings& settings = {},
                                        std::vector<Vec3>* path = nullptr);

// The same from pS in S's space.
TrajectoryResult TraceFromBlend(const PrimitiveContext& ctx, const Vec3& pS,
                                const TrajectorySettings& settings = {},
                                std::vector<Vec3>* path = nullptr);
// The test TraceFromBlend makes before it integrates (one direction evaluation and the §4.2
// cull): whether the path from pS (S's space) is straight, so that C's closed form is exact.
bool StartsStraight(const PrimitiveContext& ctx, const Vec3& pS,
                    const TrajectorySettings& settings = {});

// A world point in S's space, and a point of S's space in C's.
Vec3 BlendFromWorld(const PrimitiveContext& ctx, const Vec3& pWorld);
Vec3 PrimitiveFromBlend(const PrimitiveContext& ctx, const Vec3& pS);

}  // namespace blobtex
