#include "blobtex/math/ray.h"

#include <algorithm>
#include <cmath>

namespace blobtex {

bool IntersectBox(const Box& box, const Vec3& origin, const Vec3& invDirection, double tMin,
                  double tMax, double* t0, double* t1) noexcept {
    for (int a = 0; a < 3; ++a) {
        double tNear = (box.lo[a] - origin[a]) * invDirection[a];
        double tFar = (box.hi[a] - origin[a]) * invDirection[a];
        if (tNear > tFar) std::swap(tNear, tFar);
        // 0·∞ = NaN when the origin lies on a slab plane of an axis-parallel ray: treat the
        // slab as not constraining (the max/min below ignore a NaN second argument).
        if (!std::isnan(tNear)) tMin = std::max(tMin, tNear);
        if (!std::isnan(tFar)) tMax = std::min(tMax, tFar);
        if (tMin > tMax) return false;
    }
    *t0 = tMin;
    *t1 = tMax;
    return true;
}

}  // namespace blobtex
