#include "blobtex/math/frame.h"

namespace blobtex {

Vec3 SeamPerpendicular(const Vec3& axis, const Vec3& seam) {
    for (const Vec3& candidate : {seam, Vec3(0, 0, 1), Vec3(1, 0, 0)}) {
        const double len = glm::length(candidate);
        if (len == 0) continue;
        const Vec3 s = candidate / len;
        const Vec3 perp = s - glm::dot(s, axis) * axis;
        if (glm::length(perp) > 1e-3) return glm::normalize(perp);
    }
    return AnyPerpendicular(axis);
}

}  // namespace blobtex
