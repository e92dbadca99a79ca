#include "blobtex/skeleton/skeleton.h"

#include <algorithm>

namespace blobtex {

Interval Skeleton::DistanceRange(const Vec3& a, const Vec3& b) const noexcept {
    // Distance is 1-Lipschitz: within half the length of the midpoint's.
    const double d = Distance(0.5 * (a + b)), h = 0.5 * glm::length(b - a);
    return {std::max(0.0, d - h), d + h};
}

}  // namespace blobtex
