// Affine maps p ↦ A p + b, for transforms of subtrees and the spaces they put primitives in.
#pragma once

#include "blobtex/math/box.h"

namespace blobtex {

struct Affine {
    Mat3 linear{1.0};
    Vec3 offset{0};
    Vec3 Apply(const Vec3& p) const { return linear * p + offset; }
    Affine Inverse() const;
};

// a ∘ b: first b, then a.
inline Affine Compose(const Affine& a, const Affine& b) {
    return {a.linear * b.linear, a.linear * b.offset + a.offset};
}

// The rotation by `radians` about the unit vector `axis` (Rodrigues:
// R = cos a I + sin a [axis]× + (1 - cos a) axis axisᵀ).
Mat3 RotationAbout(const Vec3& axis, double radians);

// The box around `box` after the map `outerFromLocal` (the hull of its eight corners' images).
Box TransformBox(const Box& box, const Affine& outerFromLocal);

}  // namespace blobtex
