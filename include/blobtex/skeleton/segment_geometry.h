// Shared geometry of segment skeletons (line, cone, poly-line).
#pragma once

#include <string>

#include "blobtex/math/vec.h"

namespace blobtex {
class TypeArgs;
}

namespace blobtex::detail {

// The parameter t in [0, 1] of the point of [a, b] nearest to p (a != b).
double ClosestSegmentParameter(const Vec3& p, const Vec3& a, const Vec3& b) noexcept;

// Exact test: does the segment [p0, p1] meet the open support of a segment [a, b] whose
// support radius varies linearly from ra (at a) to rb (at b), with distances measured to the
// clamped projection? The support is a frustum over the slab 0 ≤ t ≤ 1 and balls at the ends;
// on each piece of [p0, p1] the test "r² - R² < 0" is a quadratic, minimised exactly.
bool SegmentMeetsSegmentSupport(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b,
                                double ra, double rb) noexcept;

// The distance between the segments [p0, p1] and [q0, q1] (either may be a point).
double SegmentSegmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                              const Vec3& q1) noexcept;

// Scene input: a segment skeleton's `to` must be away from its `from`, relative to their size.
void RequireSegmentEndsApart(const TypeArgs& args, const std::string& type);

}  // namespace blobtex::detail
