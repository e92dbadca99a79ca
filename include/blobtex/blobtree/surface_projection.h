// Moving a point onto the iso-surface F = iso along the field's gradient (Newton's method in
// the gradient direction, with a step cap and backtracking so it never diverges).
#pragma once

#include <optional>
#include <string>

#include "blobtex/blobtree/node.h"

namespace blobtex {

struct SurfaceProjection {
    std::optional<Vec3> point;  // on the surface (|F - iso| ≤ 1e-10), or empty on failure
    std::string error;          // why it failed
    int iterations = 0;
};

// maxStep caps each move (a fraction of the smallest primitive's radius is a good choice).
SurfaceProjection ProjectOntoSurface(const Node& root, double iso, const Vec3& start,
                                     double maxStep);

}  // namespace blobtex
