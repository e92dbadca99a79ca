// Moving a mesh vertex from its lattice estimate onto the exact iso-surface F = T, and giving
// it the analytic normal. Newton's method along the gradient, each step capped at one cell;
// where it does not converge within a cell and a half of the start (a crease of a CSG
// model, a feature thinner than a cell), bisection on the start's gradient line over ±1.5
// cells, on the half against the sign of F − T first; where that line misses the surface too
// (a vertex the lattice put beside a thin feature, or outside every support), the nearest
// crossing along 26 directions around the start, then bisection.
#pragma once

#include <vector>

#include "blobtex/blobtree/compiled_field.h"

namespace blobtex {

struct VertexProjection {
    Vec3 point{0};
    Vec3 normal{0};  // unit, outward (-∇F), or 0 where ∇F vanishes
    // |F − T| / |∇F| at `point`: its distance from the surface to first order.
    double residual = 0;
    bool converged = false;  // residual ≤ tolerance
    bool bisected = false;   // Newton failed and bisection was used
};

// How far from its start a vertex may move (in cells): every sample lies within this of it.
inline constexpr double ProjectionReachCells = 1.5;

// `tolerance` is the residual to reach (a small fraction of `cell`). `active`, when given, are
// the items that can be non-zero within ProjectionReachCells · cell of `start` (the compiled
// field's ActiveOver a box that holds that ball): evaluated without a BVH query per sample.
VertexProjection ProjectVertex(const CompiledField& field, const Vec3& start, double cell,
                               double tolerance, const std::vector<uint32_t>* active = nullptr);

}  // namespace blobtex
