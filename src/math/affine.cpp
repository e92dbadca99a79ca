#include "blobtex/math/affine.h"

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

}  // namespace blobtex
