#include "blobtex/render/microfacet.h"

#include <algorithm>
#include <cmath>

namespace blobtex {

double GgxDistribution(double cosine, double alpha) noexcept {
    if (cosine <= 0) return 0;
    const double a2 = alpha * alpha;
    const double d = cosine * cosine * (a2 - 1) + 1;
    return a2 / (Pi * d * d);
}

double SmithVisibility(double nDotL, double nDotV, double alpha) noexcept {
    const double a2 = alpha * alpha;
    const double gv = nDotL * std::sqrt(nDotV * nDotV * (1 - a2) + a2);
    const double gl = nDotV * std::sqrt(nDotL * nDotL * (1 - a2) + a2);
    const double sum = gv + gl;
    return sum > 0 ? 0.5 / sum : 0;
}

Vec3 GgxSpecular(const Vec3& n, const Vec3& v, const Vec3& l, double alpha,
                 const Vec3& f0) noexcept {
    const double nDotL = glm::dot(n, l), nDotV = glm::dot(n, v);
    if (nDotL <= 0 || nDotV <= 0) return Vec3(0);
    const Vec3 half = v + l;
    const double len = glm::length(half);
    if (!(len > 0)) return Vec3(0);
    const Vec3 h = half / len;
    const double vDotH = std::clamp(glm::dot(v, h), 0.0, 1.0);
    const double schlick = std::pow(1 - vDotH, 5);
    const Vec3 fresnel = f0 + (Vec3(1) - f0) * schlick;
    return Pi * GgxDistribution(glm::dot(n, h), alpha) * SmithVisibility(nDotL, nDotV, alpha) *
           nDotL * fresnel;
}

}  // namespace blobtex
