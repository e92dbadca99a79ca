// Vector and matrix types: glm in double precision, plus the few helpers we need everywhere.
#pragma once

#include <cmath>
#include <glm/glm.hpp>
#include <ostream>
#include <string>

namespace blobtex {

using Vec3 = glm::dvec3;
using Mat3 = glm::dmat3;

inline constexpr double Pi = 3.14159265358979323846;

inline double LengthSquared(const Vec3& v) { return glm::dot(v, v); }
inline bool IsFinite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The largest singular value of m (its operator 2-norm), from the eigenvalues of mᵀm.
double SpectralNorm(const Mat3& m);

// Any unit vector perpendicular to the unit vector n.
Vec3 AnyPerpendicular(const Vec3& n);

std::string ToString(const Vec3& v);

}  // namespace blobtex

namespace glm {
// Lets gtest print vectors readably.
inline std::ostream& operator<<(std::ostream& os, const dvec3& v) {
    return os << blobtex::ToString(v);
}
}  // namespace glm
