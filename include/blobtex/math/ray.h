// Rays: p(t) = origin + t·direction, direction of unit length.
#pragma once

#include "blobtex/math/box.h"

namespace blobtex {

struct Ray {
    Vec3 origin{0};
    Vec3 direction{0, 0, 1};
    Vec3 At(double t) const { return origin + t * direction; }
};

// The parameter interval where the ray is inside the box, clipped to [tMin, tMax]; false if
// empty. Slab test with the reciprocal direction (infinities handle axis-parallel rays).
bool IntersectBox(const Box& box, const Vec3& origin, const Vec3& invDirection, double tMin,
                  double tMax, double* t0, double* t1) noexcept;

}  // namespace blobtex
