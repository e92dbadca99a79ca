// Texture placement moves the closed-form (u, v) exactly: `probe` reports each primitive's
// (u, v) before placement and the colour after it, and the `uv` texture's colour is its (u, v).
#include "blobtex/skeleton/texture_placement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "testutil/testutil.h"

namespace blobtex {
namespace {

TEST(TexturePlacement, AppliesMirrorScaleRotateOffsetInThatOrder) {
    TexturePlacement p;
    EXPECT_TRUE(p.IsIdentity());
    p.mirrorU = true;
    p.scaleU = 2;
    p.scaleV = 0.5;
    p.rotateDegrees = 90;
    p.offsetU = 0.25;
    p.offsetV = -0.5;
    // (0.2, 0.6) → mirror (0.8, 0.6) → scale (1.6, 0.3) → rotate 90° (−0.3, 1.6) → offset.
    const Uv uv = p.Apply({0.2, 0.6});
    EXPECT_NEAR(uv.u, -0.05, 1e-15);
    EXPECT_NEAR(uv.v, 1.1, 1e-15);
}

TEST(TexturePlacement, MovesTheClosedFormUvOfEveryPointProbed) {
    const std::string dir = test::TempDir();
    const std::string scene = test::WriteFile(
        dir, "placed.yaml",
        "textures: {dbg: {procedural: uv}}\n"
        "model: {point: {center: [0.5, 0, 0], radius: 2, texture: {name: dbg, offset: [0.1, 0.2], "
        "scale: [0.5, 0.4], rotate: 30, mirror_u: true}}}\n");
    std::string points;
    test::Rng rng(7);
    for (int i = 0; i < 40; ++i) {
        const Vec3 p = Vec3(0.5, 0, 0) + rng.Uniform(0.2, 0.9) * rng.UnitVector();
        points +=
            std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
    }
    const test::CommandResult r =
        test::RunBlobtex("probe '" + scene + "' --mapping direct", points);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::istringstream lines(r.out);
    std::string line;
    int checked = 0;
    const double a = 30 * Pi / 180;
    while (std::getline(lines, line)) {
        const auto j = nlohmann::json::parse(line);
        const double u = j["primitives"][0]["uv"][0], v = j["primitives"][0]["uv"][1];
        const double su = 0.5 * (1 - u), sv = 0.4 * v;
        double pu = std::cos(a) * su - std::sin(a) * sv + 0.1;
        const double pv = std::clamp(std::sin(a) * su + std::cos(a) * sv + 0.2, 0.0, 1.0);
        pu -= std::floor(pu);
        EXPECT_NEAR(j["color"][0].get<double>(), pu, 1e-12) << line;
        EXPECT_NEAR(j["color"][1].get<double>(), pv, 1e-12) << line;
        ++checked;
    }
    EXPECT_EQ(checked, 40);
}

}  // namespace
}  // namespace blobtex

namespace blobtex {
namespace {

TEST(TexturePlacement, APointsSeamTurnsItsUAboutTheVerticalAxis) {
    // A seam along +z puts u = 0 where +x was a quarter turn: u(p) = u_default(p) − 1/4 (wrapped)
    // and v unchanged.
    const std::string dir = test::TempDir();
    const auto probe = [&](const std::string& extra) {
        const std::string scene = test::WriteFile(
            dir, "seam.yaml",
            "textures: {dbg: {procedural: uv}}\nmodel: {point: {center: [0, 0, 0], radius: 2, "
            "texture: dbg" +
                extra + "}}\n");
        const test::CommandResult r =
            test::RunBlobtex("probe '" + scene + "' --mapping direct", "0.3 0.2 0.4\n");
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return nlohmann::json::parse(r.out)["primitives"][0]["uv"];
    };
    const auto plain = probe(""), turned = probe(", seam: [0, 0, 1]");
    const double expected = plain[0].get<double>() - 0.25;
    EXPECT_NEAR(turned[0].get<double>(), expected - std::floor(expected), 1e-12);
    EXPECT_NEAR(turned[1].get<double>(), plain[1].get<double>(), 1e-12);
    EXPECT_NEAR(plain[0].get<double>(), std::atan2(0.4, 0.3) / (2 * Pi), 1e-12);
}

}  // namespace
}  // namespace blobtex
