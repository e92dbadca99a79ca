// Per-primitive parametrizations (§4.1, eqs. 4-6, corrected in docs/maths.md): every skeleton
// type maps a point near it to texture coordinates (u, v) in [0, 1)×[0, 1]. The mapping depends
// only on the direction from the skeleton (θ, φ, y), so a point maps like its radial projection
// onto the primitive's own L = 0 surface. Points are given in the primitive's own space.
//
// Conventions (public contract, docs/scene-format.md):
// - Line and cone: local y = (to - from)/l; x = the primitive's seam made perpendicular to y
//   (world +z when the seam is within 1e-3 of parallel to the axis); z = x × y.
//   u = atan2(z, x)/2π in [0, 1); v by eq. 5 (line) or eq. 6 (cone) from 0 at the `from` pole
//   to 1 at the `to` pole.
// - Point: world axes; u = atan2(z, x)/2π, v = acos(-y/|d|)/π (0 at the -y pole).
// - Circle: y = normal, x from the seam likewise, z = x × y; u = in-plane angle from x / 2π,
//   v = cross-section angle / 2π, 0 on the outer equator, increasing towards +y.
// - Poly-line: v by arc length of the closest point with eq.-5 caps at the ends; u around the
//   local tangent from a rotation-minimising (parallel-transported) frame, interpolated across
//   the wedge at each joint so that u is continuous there.
#pragma once

#include <memory>
#include <vector>

#include "blobtex/blobtree/primitive.h"

namespace blobtex {

struct Uv {
    double u = 0;
    double v = 0;
};

class Parametrization {
  public:
    virtual ~Parametrization() = default;
    virtual Uv Map(const Vec3& pLocal) const noexcept = 0;
};

// The parametrization of a primitive (its skeleton type and mapping options); `iso` sets the
// surface radii r of eqs. 5-6.
std::unique_ptr<Parametrization> MakeParametrization(const Primitive& primitive, double iso);

namespace detail {
// x - floor(x), in [0, 1).
double WrapUnit(double x) noexcept;
// u = atan2(z, x)/2π in [0, 1).
double AngleU(double x, double z) noexcept;
// The frame of the contract above for an axis: y along it, x the seam made perpendicular.
struct Frame {
    Vec3 x, y, z;
};
Frame AxisFrame(const Vec3& axis, const Vec3& seam);
// Eq. 5/6's v from the axial coordinate y on [0, l] and the cap angles: φ1 from the bottom pole
// (0) to the rim (π/2), φ2 from the top rim (0) to the pole (π/2).
double CapsuleV(double y, double rho, double l, double d1, double d2) noexcept;
}  // namespace detail

}  // namespace blobtex
