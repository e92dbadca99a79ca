#include "blobtex/attrib/texture_mapper.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/io/scene.h"

namespace blobtex {
namespace {

TEST(BumpMap, NormalTiltsByTheClosedFormHeightGradient) {
    // A lone point (surface radius r = 1) with the uv texture as height H = s·lum(u, v, 0) =
    // s(0.2126 u + 0.7152 v). At p = (0, 0, 1): du/dx = -1/(2π r), dv/dy = 1/(π r).
    const double s = 0.05;
    const Scene scene = ParseScene(
        "textures: {ramp: {procedural: uv}}\n"
        "model: {point: {center: [0, 0, 0], radius: 2, bump: ramp, bump_scale: 0.05}}",
        "<test>", ".");
    for (MappingMode mode : {MappingMode::Direct, MappingMode::Field}) {
        const TextureMapper mapper(*scene.model, scene.primitives, scene.textures, scene.iso, mode);
        ASSERT_TRUE(mapper.HasBump());
        const Vec3 p(0, 0, 1), n(0, 0, 1);
        const Vec3 grad(s * 0.2126 * (-1 / (2 * Pi)), s * 0.7152 / Pi, 0);
        const Vec3 expected = glm::normalize(n - grad);
        const Vec3 bumped = mapper.BumpNormal(*scene.model, p, n, 1e-5);
        EXPECT_NEAR(glm::length(bumped - expected), 0, 1e-6) << bumped;
        EXPECT_NEAR(glm::length(bumped), 1, 1e-12);
    }
}

TEST(BumpMap, NoBumpLeavesTheNormal) {
    const Scene scene = ParseScene("model: {point: {center: [0, 0, 0], radius: 2}}", "<test>", ".");
    const TextureMapper mapper(*scene.model, scene.primitives, scene.textures, scene.iso,
                               MappingMode::Field);
    EXPECT_FALSE(mapper.HasBump());
    EXPECT_EQ(mapper.BumpNormal(*scene.model, {0, 0, 1}, {0, 0, 1}, 1e-5), Vec3(0, 0, 1));
}

}  // namespace
}  // namespace blobtex
