// A primitive's parametrization (§4.1, eqs. 4-6): its skeleton type's own mapping
// (Skeleton::MakeParametrization), given the primitive's mapping options. Points are in the
// primitive's own space.
//
// Conventions (public contract, docs/scene-format.md):
// - Line and cone: local y = (to - from)/l; x = the primitive's seam made perpendicular to y
//   (world +z when the seam is within 1e-3 of parallel to the axis); z = x × y.
//   u = atan2(z, x)/2π in [0, 1); v by eq. 5 (line) or eq. 6 (cone) from 0 at the `from` pole
//   to 1 at the `to` pole.
// - Point: y = world y, x = the seam made perpendicular to y, z = x × y (world axes for the
//   default seam); u = atan2(z, x)/2π, v = acos(-y/|d|)/π (0 at the -y pole).
// - Circle: y = normal, x from the seam likewise, z = x × y; u = in-plane angle from x / 2π,
//   v = cross-section angle / 2π, 0 on the outer equator, increasing towards +y.
// - Poly-line: v by arc length of the closest point with eq.-5 caps at the ends; u around the
//   local tangent from a rotation-minimising (parallel-transported) frame, interpolated across
//   the wedge at each joint so that u is continuous there.
#pragma once

#include <memory>

#include "blobtex/blobtree/primitive.h"
#include "blobtex/skeleton/parametrization.h"

namespace blobtex {

// The parametrization of a primitive; `iso` sets the surface radii r of eqs. 5-6.
std::unique_ptr<Parametrization> MakeParametrization(const Primitive& primitive, double iso);

}  // namespace blobtex
