// The sky as a light against its integrals: a uniform sky lights every surface to its radiance
// (the white furnace), a gradient to its cosine-weighted mean, a sun-like texel gets the
// samples, and the density integrates to one.
#include "blobtex/render/environment_light.h"

#include <gtest/gtest.h>

#include <cmath>

namespace blobtex {
namespace {

// The mean of radiance · max(0, n·l) over an n × n grid of sample positions (red channel).
double MeanLight(const EnvironmentLight& env, const Vec3& normal, int n = 256) {
    double sum = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const LightSample s = env.Sample((i + 0.5) / n, (j + 0.5) / n);
            sum += s.radiance.x * std::max(0.0, glm::dot(normal, s.direction));
        }
    return sum / (n * n);
}

TEST(EnvironmentLight, AUniformSkyLightsEverySurfaceToItsRadiance) {
    Sky sky;
    sky.zenith = sky.horizon = Vec3(0.7);
    sky.strength = 2;
    const EnvironmentLight env(sky, false);
    for (const Vec3& n : {Vec3(0, 1, 0), Vec3(0, -1, 0), glm::normalize(Vec3(1, 0.3, -0.4))})
        EXPECT_NEAR(MeanLight(env, n), 1.4, 1.4 * 3e-3) << n.x << " " << n.y << " " << n.z;
}

TEST(EnvironmentLight, AGradientSkyLightsToItsCosineWeightedMean) {
    Sky sky;
    sky.zenith = Vec3(1, 1, 1);
    sky.horizon = Vec3(0.2);
    const EnvironmentLight env(sky, false);
    // (1/π) ∫ L(θ) cos θ dω over the upper hemisphere, L linear in elevation, by quadrature.
    double expected = 0;
    const int k = 20000;
    for (int i = 0; i < k; ++i) {
        const double theta = (i + 0.5) / k * Pi / 2;
        const double L = sky.Radiance(Vec3(std::sin(theta), std::cos(theta), 0)).x;
        expected += L * std::cos(theta) * std::sin(theta) * 2 * Pi * (Pi / 2 / k);
    }
    expected /= Pi;
    EXPECT_NEAR(MeanLight(env, Vec3(0, 1, 0)), expected, 5e-3 * expected);
}

TEST(EnvironmentLight, TheDensityIntegratesToOneAndFindsTheSun) {
    // A dark sky with one texel 10^4 times brighter: most samples land there, and the estimate
    // for a surface facing it is its radiance × solid angle × cos / π.
    Image img;
    img.width = 64;
    img.height = 32;
    img.rgb.assign(64 * 32 * 3, 0.01f);
    const int sx = 40, sy = 10;
    for (int c = 0; c < 3; ++c) img.rgb[3 * (sy * 64 + sx) + c] = 100.0f;
    Sky sky;
    sky.image = std::make_shared<const Image>(img);
    const EnvironmentLight env(sky, false);
    double integral = 0;
    const int n = 400;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < 2 * n; ++i) {
            const Vec3 d = EquirectangularDirection((i + 0.5) / (2 * n), (j + 0.5) / n);
            const double sinTheta = std::sin(Pi * (j + 0.5) / n);
            integral += env.Pdf(d) * 2 * Pi * Pi * sinTheta / (2.0 * n * n);
        }
    EXPECT_NEAR(integral, 1, 2e-3);
    int inSun = 0;
    for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 32; ++i) {
            const LightSample s = env.Sample((i + 0.5) / 32, (j + 0.5) / 32);
            double u, v;
            EquirectangularUv(s.direction, u, v);
            inSun += static_cast<int>(u * 64) == sx && static_cast<int>(v * 32) == sy;
        }
    // Its share of the weight (radiance × sin θ) is 100·0.83 / (100·0.83 + 0.01·1300) ≈ 0.86.
    EXPECT_GT(inSun, 1024 * 8 / 10);
    const Vec3 sunDirection = EquirectangularDirection((sx + 0.5) / 64, (sy + 0.5) / 32);
    const double solidAngle = (2 * Pi / 64) * (Pi / 32) * std::sin(Pi * (sy + 0.5) / 32);
    // Everything else contributes 0.01 × (1/π) ∫ cos dω = 0.01 more.
    EXPECT_NEAR(MeanLight(env, sunDirection, 512), 100 * solidAngle / Pi + 0.01,
                0.02 * (100 * solidAngle / Pi));
}

TEST(EnvironmentLight, OverAGroundOnlyTheUpperHalfIsSampledAndItLightsTheSame) {
    Sky sky;
    sky.zenith = Vec3(0.9);
    sky.horizon = Vec3(0.3);
    const EnvironmentLight all(sky, false), upper(sky, true);
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i)
            EXPECT_GE(upper.Sample((i + 0.5) / 16, (j + 0.5) / 16).direction.y, 0);
    // An upward surface sees only the upper half either way.
    EXPECT_NEAR(MeanLight(upper, Vec3(0, 1, 0)), MeanLight(all, Vec3(0, 1, 0)), 1e-2);
}

TEST(EnvironmentLight, EquirectangularMapsAreInverse) {
    for (double u : {0.1, 0.5, 0.77})
        for (double v : {0.05, 0.5, 0.9}) {
            double u2, v2;
            EquirectangularUv(EquirectangularDirection(u, v), u2, v2);
            EXPECT_NEAR(u2, u, 1e-12);
            EXPECT_NEAR(v2, v, 1e-12);
        }
    double u, v;
    EquirectangularUv(Vec3(0, 0, -1), u, v);  // the image's centre looks along −z
    EXPECT_NEAR(u, 0.5, 1e-15);
    EXPECT_NEAR(v, 0.5, 1e-15);
}

}  // namespace
}  // namespace blobtex
