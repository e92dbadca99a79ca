#include "blobtex/math/box.h"

namespace blobtex {

Box Intersection(const Box& a, const Box& b) {
    Box r{glm::max(a.lo, b.lo), glm::min(a.hi, b.hi)};
    return r.IsEmpty() ? Box::Empty() : r;
}

std::ostream& operator<<(std::ostream& os, const Box& b) {
    if (b.IsEmpty()) return os << "(empty)";
    return os << ToString(b.lo) << " .. " << ToString(b.hi);
}

}  // namespace blobtex
