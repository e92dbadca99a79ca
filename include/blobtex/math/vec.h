// Vector and matrix types: glm in double precision, plus the few helpers we need everywhere.
#pragma once

#include <cmath>
#include <glm/glm.hpp>
#include <ostream>
#include <string>

namespace blobtex {

using Vec3 = glm::dvec3;
using Mat3 = glm::dmat3;
using Vec2 = glm::dvec2;

inline constexpr double Pi = 3.14159265358979323846;

inline double LengthSquared(const Vec3& v) { return glm::dot(v, v); }
// √(x² + y²): glibc's hypot guards against overflow at many times the cost of a square root
// (a fifth of a render of circles was spent in it), and these are scene coordinates (at most
// 1e150, whose squares do not overflow).
inline double Norm2(double x, double y) { return std::sqrt(x * x + y * y); }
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
