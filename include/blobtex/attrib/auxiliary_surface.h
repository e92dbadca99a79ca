// The auxiliary parametric surfaces of Zonenschein et al.'s method (docs/maths.md, baselines, the
// baseline of Figure 7 (a) and (b)): a closed cylinder or a sphere that encloses the surface,
// with its own (u, v). Shading points flow out to it (auxiliary_trajectory.h) and take the
// (u, v) where they cross it.
//
// Conventions (docs/scene-format.md):
// - Cylinder from `from` to `to`: local y = (to - from)/l, x = `seam` made perpendicular to y
//   (as for lines), z = x × y. u = atan2(z, x)/2π in [0, 1); v = y/l clamped to [0, 1] (0 at
//   `from`). The caps are part of it (a point leaves through the side or a cap).
// - Sphere: world axes; u = atan2(z, x)/2π, v = acos(-y/|d|)/π, as for points.
#pragma once

#include <vector>

#include "blobtex/attrib/mapping.h"
#include "blobtex/blobtree/node.h"

namespace blobtex {

class CompiledField;

struct AuxiliarySurface {
    enum class Kind { Cylinder, Sphere };
    Kind kind = Kind::Sphere;
    Vec3 from{0}, to{0, 1, 0};  // the cylinder's axis
    Vec3 center{0};             // the sphere's centre
    double radius = 1;
    Vec3 seam{1, 0, 0};  // the cylinder's u = 0 direction

    static AuxiliarySurface Cylinder(const Vec3& from, const Vec3& to, double radius,
                                     const Vec3& seam = Vec3(1, 0, 0));
    static AuxiliarySurface Sphere(const Vec3& center, double radius);

    // Signed: < 0 inside, 0 on the surface, > 0 outside (for the cylinder, the largest of the
    // side's and the caps' signed distances, so not a true distance near the rims).
    double Event(const Vec3& p) const noexcept;
    // n_G: the unit outward direction of the face that sets Event(p) (radial from the axis or
    // along it at the caps; radial from the centre), or zero on the axis / at the centre.
    Vec3 Outward(const Vec3& p) const noexcept;
    Uv Map(const Vec3& p) const noexcept;
    // The length scale of the integration (its radius) and an upper bound on the distance
    // from an inside point to the surface (for the path-length guard).
    double Scale() const noexcept { return radius; }
    double Reach() const noexcept;
};

// Zonenschein (a): a cylinder around the model's support — the region where its field is
// non-zero — along its principal axis (the main axis of the points inside the surface). Both
// from samples on a 24³ grid over the support box; the extent is padded by half a cell.
// `field` is the model compiled (its iso is the surface's).
AuxiliarySurface FitAuxiliaryCylinder(const Node& model, const CompiledField& field);

// Zonenschein (b): the tight auxiliary surface of one primitive (docs/maths.md, baselines; in the
// primitive's own space): its skeleton's enclosing shape (Skeleton::Enclosure), with the
// primitive's seam.
AuxiliarySurface TightAuxiliarySurface(const Primitive& primitive);

}  // namespace blobtex
