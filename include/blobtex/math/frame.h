// Local frames of primitives: the seam rule of the parametrization contract.
#pragma once

#include "blobtex/math/vec.h"

namespace blobtex {

// The unit vector along `seam` made perpendicular to the unit `axis`. If `seam` is within
// 1e-3 (in the sine of the angle) of parallel to the axis, world +z is used instead, and if
// that is parallel too, world +x.
Vec3 SeamPerpendicular(const Vec3& axis, const Vec3& seam = Vec3(1, 0, 0));

}  // namespace blobtex
