#include "blobtex/math/affine.h"

#include <cmath>

namespace blobtex {

Affine Affine::Inverse() const {
    const Mat3 inv = glm::inverse(linear);
    return {inv, -(inv * offset)};
}

Box TransformBox(const Box& box, const Affine& outerFromLocal) {
    if (box.IsEmpty()) return box;
    Box b;
    for (int i = 0; i < 8; ++i) b.Extend(outerFromLocal.Apply(box.Corner(i)));
    return b;
}

Mat3 RotationAbout(const Vec3& axis, double radians) {
    const double c = std::cos(radians), s = std::sin(radians);
    Mat3 rot;
    for (int col = 0; col < 3; ++col) {
        Vec3 e(0);
        e[col] = 1;
        rot[col] = c * e + s * glm::cross(axis, e) + (1 - c) * glm::dot(axis, e) * axis;
    }
    return rot;
}

}  // namespace blobtex
