#include "blobtex/render/camera.h"

#include <gtest/gtest.h>

#include <random>

namespace blobtex {
namespace {

// Project is Generate's inverse: a point on the ray through (x, y) projects back to (x, y),
// at any distance along it, for any view; a point behind the eye projects nowhere.
TEST(PinholeCamera, ProjectInvertsGenerate) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int view = 0; view < 20; ++view) {
        Camera c;
        c.eye = Vec3(u(rng), u(rng), u(rng)) * 10.0;
        c.target = Vec3(u(rng), u(rng), u(rng));
        c.up = glm::normalize(Vec3(u(rng), 1, u(rng)));
        c.fov = 20 + 60 * (u(rng) + 1);
        const int width = 320 + view * 7, height = 240 - view * 3;
        const PinholeCamera camera(c, width, height);
        for (int i = 0; i < 50; ++i) {
            const double x = (u(rng) + 1) * 0.5 * width, y = (u(rng) + 1) * 0.5 * height;
            const Ray ray = camera.Generate(x, y);
            const double t = 0.1 + 20 * (u(rng) + 1);
            const auto xy = camera.Project(ray.origin + t * ray.direction);
            ASSERT_TRUE(xy);
            EXPECT_NEAR(xy->x, x, 1e-9 * width);
            EXPECT_NEAR(xy->y, y, 1e-9 * height);
            EXPECT_FALSE(camera.Project(ray.origin - t * ray.direction));
        }
    }
}

}  // namespace
}  // namespace blobtex
