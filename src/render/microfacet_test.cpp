// The GGX lobe against its defining integrals: D is normalised over projected solid angle, the
// BRDF is reciprocal, no lobe reflects more than it receives, and it narrows with roughness.
#include "blobtex/render/microfacet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace blobtex {
namespace {

// ∫ over the upper hemisphere of f(direction) dω, by the midpoint rule in (cos θ, φ).
double OverHemisphere(const std::function<double(const Vec3&)>& f, int n = 1000) {
    double sum = 0;
    for (int i = 0; i < n; ++i) {
        // cos θ = 1 − u², so the samples crowd towards the pole where narrow lobes live.
        const double u = (i + 0.5) / n, cosTheta = 1 - u * u, jacobian = 2 * u;
        const double sinTheta = std::sqrt(std::max(0.0, 1 - cosTheta * cosTheta));
        for (int j = 0; j < 64; ++j) {
            const double phi = 2 * Pi * (j + 0.5) / 64;
            sum += jacobian * f(Vec3(sinTheta * std::cos(phi), cosTheta, sinTheta * std::sin(phi)));
        }
    }
    return sum * (1.0 / n) * (2 * Pi / 64);
}

TEST(Microfacet, TheDistributionIsNormalisedOverProjectedSolidAngle) {
    for (double alpha : {0.05, 0.2, 0.5, 1.0})
        EXPECT_NEAR(
            OverHemisphere([&](const Vec3& h) { return GgxDistribution(h.y, alpha) * h.y; }), 1,
            2e-3)
            << alpha;
}

TEST(Microfacet, TheLobeIsReciprocal) {
    const Vec3 n(0, 1, 0);
    const Vec3 a = glm::normalize(Vec3(0.3, 0.8, -0.2)), b = glm::normalize(Vec3(-0.6, 0.5, 0.4));
    for (double alpha : {0.1, 0.4, 0.9}) {
        // GgxSpecular is π f (n·l): divide out the cosine of each light direction.
        const double ab = GgxSpecular(n, a, b, alpha, Vec3(0.04)).x / glm::dot(n, b);
        const double ba = GgxSpecular(n, b, a, alpha, Vec3(0.04)).x / glm::dot(n, a);
        EXPECT_NEAR(ab, ba, 1e-12 * std::abs(ab)) << alpha;
    }
}

TEST(Microfacet, NoLobeReflectsMoreThanItReceives) {
    // The directional albedo ∫ f (n·l) dω_l = (1/π) ∫ GgxSpecular dω_l ≤ 1 for a perfect
    // reflector (F0 = 1), and near 1 when smooth (single scattering loses little).
    const Vec3 n(0, 1, 0);
    for (double alpha : {0.05, 0.3, 0.8})
        for (double view : {0.0, 45.0, 75.0}) {
            const Vec3 v(std::sin(view * Pi / 180), std::cos(view * Pi / 180), 0);
            const double albedo = OverHemisphere([&](const Vec3& l) {
                                      return GgxSpecular(n, v, l, alpha, Vec3(1)).x;
                                  }) /
                                  Pi;
            EXPECT_LE(albedo, 1.0 + 2e-3) << alpha << " " << view;
            if (alpha <= 0.05 && view < 60) {
                EXPECT_GT(albedo, 0.97) << alpha << " " << view;
            }
        }
}

TEST(Microfacet, TheHighlightNarrowsWithRoughnessAndPeaksAtTheMirrorDirection) {
    const Vec3 n(0, 1, 0), v = glm::normalize(Vec3(0.5, 1, 0));
    const Vec3 mirror(-v.x, v.y, 0);
    const auto at = [&](double alpha, double degreesOff) {
        const double a = degreesOff * Pi / 180;
        const Vec3 l(mirror.x * std::cos(a) - mirror.y * std::sin(a),
                     mirror.x * std::sin(a) + mirror.y * std::cos(a), 0);
        return GgxSpecular(n, v, l, alpha, Vec3(0.04)).x;
    };
    // (A wide lobe's peak drifts off the mirror direction, as real ones do: not tested.)
    for (double alpha : {0.05, 0.2}) {
        EXPECT_GT(at(alpha, 0), at(alpha, 5)) << alpha;
        EXPECT_GT(at(alpha, 0), at(alpha, -5)) << alpha;
    }
    // Five degrees off the mirror direction keeps more of the peak as the lobe widens.
    EXPECT_LT(at(0.05, 5) / at(0.05, 0), at(0.2, 5) / at(0.2, 0));
    EXPECT_LT(at(0.2, 5) / at(0.2, 0), at(0.6, 5) / at(0.6, 0));
    EXPECT_EQ(GgxSpecular(n, v, Vec3(0, -1, 0), 0.3, Vec3(1)), Vec3(0));  // below the horizon
}

}  // namespace
}  // namespace blobtex
