// Rays: p(t) = origin + t·direction, direction of unit length.
#pragma once

#include <algorithm>
#include <utility>

#include "blobtex/math/box.h"

namespace blobtex {

struct Ray {
    Vec3 origin{0};
    Vec3 direction{0, 0, 1};
    Vec3 At(double t) const { return origin + t * direction; }
};

// The parameter interval where the ray is inside the box, clipped to [tMin, tMax]; false if
// empty. Slab test with the reciprocal direction (infinities handle axis-parallel rays). Inline:
// it is the inner loop of every BVH query.
inline bool IntersectBox(const Box& box, const Vec3& origin, const Vec3& invDirection, double tMin,
                         double tMax, double* t0, double* t1) noexcept {
    for (int a = 0; a < 3; ++a) {
        double tNear = (box.lo[a] - origin[a]) * invDirection[a];
        double tFar = (box.hi[a] - origin[a]) * invDirection[a];
        if (tNear > tFar) std::swap(tNear, tFar);
        // 0·∞ = NaN when the origin lies on a slab plane of an axis-parallel ray: such a slab
        // does not constrain, and std::max/min return their first argument when the second
        // is NaN.
        tMin = std::max(tMin, tNear);
        tMax = std::min(tMax, tFar);
    }
    *t0 = tMin;
    *t1 = tMax;
    return tMin <= tMax;
}

}  // namespace blobtex
