// Each light type against its closed-form irradiance (render/light_sampler.h), averaged over
// a fine grid of sample positions, as a pixel's stratified samples average it.
#include "blobtex/render/light_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace blobtex {
namespace {

// The mean over an n × n grid of (u1, u2) midpoints of max(0, n·l) · radiance (grey lights:
// the red channel), zero where the light gives no sample.
double MeanIrradiance(const Light& light, const Vec3& p, const Vec3& normal, int n = 256) {
    double sum = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const auto s = SampleLight(light, p, (i + 0.5) / n, (j + 0.5) / n);
            if (s) sum += std::max(0.0, glm::dot(normal, s->direction)) * s->radiance.x;
        }
    return sum / (n * n);
}

TEST(LightSampler, APointLightGivesIntensityTimesCosine) {
    Light light;
    light.position = Vec3(3, 4, 0);
    light.intensity = 2.5;
    const Vec3 normal = glm::normalize(Vec3(1, 1, 0));
    const auto s = SampleLight(light, Vec3(0), 0.3, 0.7);
    ASSERT_TRUE(s);
    EXPECT_NEAR(glm::length(s->direction - Vec3(0.6, 0.8, 0)), 0, 1e-15);
    EXPECT_NEAR(s->distance, 5, 1e-14);
    EXPECT_NEAR(MeanIrradiance(light, Vec3(0), normal, 8), 2.5 * glm::dot(normal, s->direction),
                1e-14);
}

TEST(LightSampler, ASphereLightAveragesToItsCapAndTendsToThePoint) {
    // A sphere of radius ρ at distance d subtends a cap of cos θmax = √(1 − ρ²/d²); uniform in
    // that solid angle, the mean of n·l is (n·a)(1 + cos θmax)/2.
    Light light;
    light.position = Vec3(0, 10, 0);
    const Vec3 normal = glm::normalize(Vec3(0.3, 1, 0));
    const double cosA = glm::dot(normal, Vec3(0, 1, 0));
    for (double radius : {3.0, 1.0, 0.1, 1e-4}) {
        light.radius = radius;
        const double cosMax = std::sqrt(1 - radius * radius / 100);
        EXPECT_NEAR(MeanIrradiance(light, Vec3(0), normal), cosA * (1 + cosMax) / 2, 2e-5)
            << radius;
        // Every sample's distance reaches the sphere's surface along its direction.
        const auto s = SampleLight(light, Vec3(0), 0.9, 0.2);
        EXPECT_NEAR(glm::length(s->distance * s->direction - light.position), radius, 1e-9);
    }
    EXPECT_NEAR(MeanIrradiance(light, Vec3(0), normal), cosA, 1e-8);  // radius 1e-4: a point
}

TEST(LightSampler, ASunOfAngularSizeAveragesToItsConeClosedForm) {
    Light light;
    light.type = LightType::Directional;
    light.direction = Vec3(-1, -2, 0.5);
    const Vec3 towards = -glm::normalize(light.direction);
    const Vec3 normal(0, 1, 0);
    for (double angle : {0.0, 0.53, 10.0, 40.0}) {
        light.angle = angle;
        const double half = 0.5 * angle * Pi / 180;
        EXPECT_NEAR(MeanIrradiance(light, Vec3(1, 2, 3), normal),
                    glm::dot(normal, towards) * (1 + std::cos(half)) / 2, 2e-5)
            << angle;
        EXPECT_TRUE(std::isinf(SampleLight(light, Vec3(0), 0.5, 0.5)->distance));
    }
}

TEST(LightSampler, ASpotLightsItsConeOnlyWithASoftRim) {
    Light light;
    light.type = LightType::Spot;
    light.position = Vec3(0, 5, 0);
    light.direction = Vec3(0, -1, 0);
    light.coneAngle = 60;  // a half-angle of 30°
    const auto at = [&](double degrees) {
        const Vec3 p = light.position +
                       5.0 * Vec3(std::sin(degrees * Pi / 180), -std::cos(degrees * Pi / 180), 0);
        const auto s = SampleLight(light, p, 0.5, 0.5);
        return s ? s->radiance.x : 0.0;
    };
    EXPECT_EQ(at(0), 1);
    EXPECT_EQ(at(26.9), 1);  // inside nine tenths of the half-angle: full
    EXPECT_GT(at(28.5), 0);
    EXPECT_LT(at(28.5), 1);
    EXPECT_EQ(at(30.01), 0);
    EXPECT_EQ(at(90), 0);
    for (double d = 26; d < 31; d += 0.1) EXPECT_LE(at(d + 0.1), at(d)) << d;
}

// ∫∫ over [−a, a]² of f by Gauss–Legendre (8 points) on a 64 × 64 grid of cells.
double Integrate2D(double a, const std::function<double(double, double)>& f) {
    const double x8[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                          0.9602898564975363};
    const double w8[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                          0.1012285362903763};
    const int cells = 64;
    const double h = 2 * a / cells;
    double sum = 0;
    for (int cj = 0; cj < cells; ++cj)
        for (int ci = 0; ci < cells; ++ci)
            for (int j = 0; j < 8; ++j)
                for (int i = 0; i < 8; ++i) {
                    const double xi = (i < 4 ? -x8[3 - i] : x8[i - 4]),
                                 yj = (j < 4 ? -x8[3 - j] : x8[j - 4]);
                    const double wi = i < 4 ? w8[3 - i] : w8[i - 4],
                                 wj = j < 4 ? w8[3 - j] : w8[j - 4];
                    sum +=
                        wi * wj * f(-a + (ci + 0.5 * (1 + xi)) * h, -a + (cj + 0.5 * (1 + yj)) * h);
                }
    return sum * (h / 2) * (h / 2);
}

TEST(LightSampler, AnAreaLightAveragesBothCosinesOverItsRectangle) {
    // A 2 × 2 square at height 1.5 facing down onto a floor point offset by (0.7, 0.4): the mean
    // over the square of cos θ_floor · cos θ_light = h² / (h² + x² + y²), by quadrature.
    Light light;
    light.type = LightType::Area;
    light.position = Vec3(0, 1.5, 0);
    light.direction = Vec3(0, -1, 0);
    light.width = light.height = 2;
    const Vec3 p(0.7, 0, 0.4);
    const double expected = Integrate2D(1,
                                        [&](double x, double z) {
                                            const double dx = x - p.x, dz = z - p.z, h = 1.5;
                                            return h * h / (h * h + dx * dx + dz * dz);
                                        }) /
                            4;
    EXPECT_NEAR(MeanIrradiance(light, p, Vec3(0, 1, 0), 512), expected, 1e-5);
    // Behind the rectangle nothing is lit.
    EXPECT_FALSE(SampleLight(light, Vec3(0, 3, 0), 0.5, 0.5));
}

TEST(LightSampler, AnAmbientLightBlendsSkyAndGroundColoursByTheNormal) {
    Light light;
    light.type = LightType::Ambient;
    light.color = Vec3(0.8);
    light.groundColor = Vec3(0.2);
    light.intensity = 0.5;
    EXPECT_NEAR(AmbientIrradiance(light, Vec3(0, 1, 0)).x, 0.4, 1e-15);
    EXPECT_NEAR(AmbientIrradiance(light, Vec3(0, -1, 0)).x, 0.1, 1e-15);
    EXPECT_NEAR(AmbientIrradiance(light, Vec3(1, 0, 0)).x, 0.25, 1e-15);
    light.groundColor = Vec3(-1);  // none: uniform
    EXPECT_NEAR(AmbientIrradiance(light, Vec3(0, -1, 0)).x, 0.4, 1e-15);
}

TEST(LightSampler, CosineWeightedDirectionsAverageTwoThirds) {
    // E[cos θ] under the density cos θ / π over the hemisphere is 2/3.
    const Vec3 n = glm::normalize(Vec3(0.2, -0.5, 0.8));
    double sum = 0;
    const int k = 200;
    for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) {
            const Vec3 d = CosineWeightedDirection(n, (i + 0.5) / k, (j + 0.5) / k);
            ASSERT_NEAR(glm::length(d), 1, 1e-12);
            ASSERT_GE(glm::dot(d, n), 0);
            sum += glm::dot(d, n);
        }
    EXPECT_NEAR(sum / (k * k), 2.0 / 3, 5e-5);  // the midpoint rule converges as k^-1.5 here
}

}  // namespace
}  // namespace blobtex
