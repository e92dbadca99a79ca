// A primitive's natural 2D parametrization (§4.1, eqs. 4-6, corrected in docs/maths.md): every
// skeleton type maps a point near it to texture coordinates (u, v) in [0, 1)×[0, 1]. The
// mapping depends only on the direction from the skeleton (θ, φ, y), so a point maps like its
// radial projection onto the primitive's own L = 0 surface. Points are in the skeleton's space.
// Each skeleton builds its own (Skeleton::MakeParametrization); the conventions of every type
// are documented with it and in docs/scene-format.md.
#pragma once

#include <functional>
#include <memory>

#include "blobtex/math/vec.h"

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

// How a primitive's texture is laid on it (the parametrization contract, docs/scene-format.md):
// the scene's per-primitive options, turned into ParametrizationInputs by attrib/mapping.h.
enum class CapRadius { Surface, Support };

struct UvOptions {
    Vec3 seam{1, 0, 0};  // the u = 0 direction, made perpendicular to the axis
    CapRadius capRadius = CapRadius::Surface;  // r in eqs. 5-6: the lone surface radius, or R
};

// What a skeleton's parametrization needs from its primitive.
struct ParametrizationInputs {
    Vec3 seam{1, 0, 0};  // the u = 0 direction, made perpendicular to the axis
    // r in eqs. 5-6 for a support radius R: the lone primitive's surface radius there, or R.
    std::function<double(double)> capRadius = [](double R) { return R; };
};

namespace detail {
// x - floor(x), in [0, 1).
double WrapUnit(double x) noexcept;
// u = atan2(z, x)/2π in [0, 1).
double AngleU(double x, double z) noexcept;
// The frame of the contract for an axis: y along it, x the seam made perpendicular, z = x × y.
struct Frame {
    Vec3 x, y, z;
};
Frame AxisFrame(const Vec3& axis, const Vec3& seam);
// Eq. 5/6's v from the axial coordinate y on [0, l] and the cap angles: φ1 from the bottom pole
// (0) to the rim (π/2), φ2 from the top rim (0) to the pole (π/2).
double CapsuleV(double y, double rho, double l, double d1, double d2) noexcept;
// Eq. 5's cap fraction d = (π/2 r)/(l + π r) (corrected: the meridian has length l + π r).
double CapFraction(double r, double meridian) noexcept;
// The point's mapping about a centre: u = atan2(z, x)/2π, v = acos(-y/|d|)/π (0 at the -y pole).
Uv SphericalUv(const Vec3& d) noexcept;
// Lines and cones (eqs. 4-6): a capsule along from → to with cap fractions d1, d2.
std::unique_ptr<Parametrization> MakeCapsuleMapping(const Vec3& from, const Vec3& to,
                                                    const Vec3& seam, double d1, double d2);
}  // namespace detail

}  // namespace blobtex
