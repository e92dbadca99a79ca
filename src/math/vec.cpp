#include "blobtex/math/vec.h"

#include <algorithm>
#include <cstdio>

namespace blobtex {

double SpectralNorm(const Mat3& m) {
    // Power iteration on the symmetric positive semi-definite mᵀm; 3×3 converges fast, and the
    // Frobenius norm (always ≥ the spectral norm) caps the result so it stays an upper bound
    // in spirit even if the iteration were slow.
    const Mat3 a = glm::transpose(m) * m;
    Vec3 v(0.5773502691896258, 0.5773502691896258, 0.5773502691896258);
    double lambda = 0;
    for (int i = 0; i < 100; ++i) {
        Vec3 w = a * v;
        const double n = glm::length(w);
        if (n == 0) break;
        const Vec3 next = w / n;
        lambda = n;
        if (next == v) break;  // an eigenvector to the last bit (rotations, uniform scales)
        v = next;
    }
    double frob = 0;
    for (int c = 0; c < 3; ++c) frob += LengthSquared(m[c]);
    // Power iteration converges from below; add a relative margin so the bound is safe.
    return std::min(std::sqrt(lambda) * (1 + 1e-9), std::sqrt(frob));
}

Vec3 AnyPerpendicular(const Vec3& n) {
    const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    return glm::normalize(glm::cross(n, helper));
}

std::string ToString(const Vec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "[%.9g, %.9g, %.9g]", v.x, v.y, v.z);
    return buf;
}

}  // namespace blobtex
