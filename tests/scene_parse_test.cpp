// Valid scenes: defaults, JSON, the issue's reference scene, textures and transforms.
#include <gtest/gtest.h>
#include <stb_image_write.h>

#include <cmath>

#include "blobtex/blobtree/transform.h"
#include "blobtex/io/examples.h"
#include "blobtex/io/image_output.h"
#include "blobtex/io/scene.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

TEST(SceneParser, DefaultsForAMinimalScene) {
    const Scene s = ParseScene("model: {point: {center: [0, 0, 0], radius: 1}}", "<t>", ".");
    EXPECT_EQ(s.iso, 0.5);
    EXPECT_EQ(s.camera.eye, Vec3(0, 0, 8));
    EXPECT_EQ(s.camera.fov, 40);
    EXPECT_EQ(s.image.width, 640);
    EXPECT_EQ(s.image.height, 480);
    EXPECT_EQ(s.image.spp, 4);
    ASSERT_EQ(s.lights.size(), 1u);
    ASSERT_EQ(s.primitives.size(), 1u);
    const Primitive& p = *s.primitives[0];
    EXPECT_EQ(p.Name(), "point#1");
    EXPECT_EQ(p.Strength(), 1);
    EXPECT_EQ(p.GetKernel().Name(), "soft");
    EXPECT_EQ(p.GetAttributes().color, Vec3(0.8));
}

TEST(SceneParser, JsonIsAccepted) {
    const Scene yaml = ParseScene(
        "iso: 0.4\nmodel:\n  blend:\n    - point: {name: a, center: [0, 0, 0], radius: 1.5}\n"
        "    - line: {name: b, from: [0, 0, 0], to: [1, 0, 0], radius: 1}\n",
        "<y>", ".");
    const Scene json = ParseScene(
        R"({"iso": 0.4, "model": {"blend": [{"point": {"name": "a", "center": [0, 0, 0], "radius": 1.5}},)"
        R"( {"line": {"name": "b", "from": [0, 0, 0], "to": [1, 0, 0], "radius": 1}}]}})",
        "<j>", ".");
    EXPECT_EQ(json.iso, 0.4);
    ASSERT_EQ(json.primitives.size(), 2u);
    for (const Vec3 p : {Vec3(0.2, 0.3, 0), Vec3(1.1, -0.2, 0.4)})
        EXPECT_EQ(json.model->Value(p), yaml.model->Value(p));
}

TEST(SceneParser, ReferenceSceneFromTheFoundationIssue) {
    const std::string dir = test::TempDir();
    const unsigned char pixels[4 * 3] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 128, 128, 128};
    ASSERT_NE(stbi_write_png((dir + "/stars.png").c_str(), 2, 2, 3, pixels, 6), 0);
    const std::string path = test::WriteFile(dir, "scene.yaml", R"(iso: 0.5
camera: {eye: [0, 0, 8], target: [0, 0, 0], up: [0, 1, 0], fov: 40}
image: {width: 640, height: 480, spp: 4}
lights: [{position: [6, 8, 10], color: [1, 1, 1]}]
background: [0.9, 0.9, 1.0]
textures: {stars: {file: stars.png}, grid: {procedural: checker, cells: [8, 4]}, dbg: {procedural: uv}}
model:
  blend:
    - point: {name: ball, center: [0, 0.9, 0], radius: 1.2, color: [0.2, 0.2, 0.8]}
    - line: {name: arm, from: [0, -2, 0], to: [0, 0, 0], radius: 1.2, texture: stars}
    - cone: {name: horn, from: [0, 0, 0], to: [0, 2, 0], radius_from: 1.0, radius_to: 0.4}
    - circle: {name: ring, center: [3, 0, 0], normal: [0, 1, 0], circle_radius: 1.0, radius: 0.6}
    - polyline: {name: worm, points: [[0, 0, 0], [1, 1, 0], [2, 0, 0]], radius: 0.5}
)");
    const Scene s = LoadScene(path);
    ASSERT_EQ(s.primitives.size(), 5u);
    EXPECT_EQ(s.textures.size(), 3u);
    const TextureSpec& stars = s.textures.at("stars");
    ASSERT_EQ(stars.kind, TextureKind::File);
    ASSERT_EQ(stars.image->width, 2);
    // sRGB 255 → linear 1; sRGB 128 → linear 0.2158605.
    EXPECT_FLOAT_EQ(stars.image->rgb[0], 1.0f);
    EXPECT_FLOAT_EQ(stars.image->rgb[1], 0.0f);
    EXPECT_NEAR(stars.image->rgb[9], 0.2158605f, 1e-6);
    EXPECT_EQ(s.textures.at("grid").cellsU, 8);
    EXPECT_EQ(s.primitives[1]->GetAttributes().texture, "stars");
    // The ring's surface: distance R/2 = 0.3 from its circle, away from the other primitives.
    EXPECT_NEAR(s.model->Value({4.3, 0, 0}), 0.5, 1e-12);
}

TEST(SceneParser, TransformIsTranslateRotateScale) {
    // worldFromLocal = T·R·S: scale x by 2, rotate 90° about z (x → y), translate by (1, 0, 0).
    const Scene s = ParseScene(
        "model:\n  transform:\n    translate: [1, 0, 0]\n    rotate: {axis: [0, 0, 1], degrees: "
        "90}\n"
        "    scale: [2, 1, 1]\n    child: {point: {center: [1, 0, 0], radius: 1}}",
        "<t>", ".");
    // The local centre (1, 0, 0) → scaled (2, 0, 0) → rotated (0, 2, 0) → translated (1, 2, 0).
    EXPECT_NEAR(s.model->Value({1, 2, 0}), 1.0, 1e-12);
    const auto* t = dynamic_cast<const TransformNode*>(s.model.get());
    ASSERT_NE(t, nullptr);
    const Vec3 c = t->WorldFromLocal().Apply({1, 0, 0});
    EXPECT_NEAR(glm::length(c - Vec3(1, 2, 0)), 0, 1e-12);
}

TEST(Examples, AllParseWithUniqueNames) {
    ASSERT_NE(FindExample(DefaultExampleName), nullptr);
    for (const Example& e : Examples()) {
        const Scene s = LoadExample(e.name);
        EXPECT_FALSE(s.primitives.empty()) << e.name;
        std::set<std::string> names;
        for (const Primitive* p : s.primitives)
            EXPECT_TRUE(names.insert(p->Name()).second) << e.name;
    }
}

TEST(SceneParser, AuxiliarySurfaceAndDefaultMapping) {
    const Scene s = ParseScene(
        "mapping: zonenschein-global\n"
        "textures: {t: {procedural: uv}}\n"
        "auxiliary:\n  cylinder: {from: [0, -1, 0], to: [0, 2, 0], radius: 1.5, seam: [0, 0, 1]}\n"
        "  texture: t\n"
        "model: {point: {center: [0, 0, 0], radius: 1}}\n",
        "<test>", ".");
    ASSERT_TRUE(s.mapping);
    EXPECT_EQ(*s.mapping, MappingMode::ZonenscheinGlobal);
    ASSERT_TRUE(s.auxiliary.surface);
    EXPECT_EQ(s.auxiliary.surface->kind, AuxiliarySurface::Kind::Cylinder);
    EXPECT_EQ(s.auxiliary.surface->to, Vec3(0, 2, 0));
    EXPECT_DOUBLE_EQ(s.auxiliary.surface->radius, 1.5);
    EXPECT_EQ(s.auxiliary.surface->seam, Vec3(0, 0, 1));
    EXPECT_EQ(s.auxiliary.texture, "t");
    const Scene plain = ParseScene("model: {point: {center: [0, 0, 0], radius: 1}}\n", "<t>", ".");
    EXPECT_FALSE(plain.mapping);
    EXPECT_FALSE(plain.auxiliary.surface);
}

TEST(Examples, Figure7ScenesShareTheModelAndTheBuiltInTexture) {
    const Scene a = LoadExample("fig7a"), b = LoadExample("fig7b"), c = LoadExample("fig7c");
    EXPECT_EQ(*a.mapping, MappingMode::ZonenscheinGlobal);
    EXPECT_EQ(*b.mapping, MappingMode::ZonenscheinPerPrimitive);
    EXPECT_EQ(*c.mapping, MappingMode::Field);
    EXPECT_EQ(a.auxiliary.texture, "fig7");
    for (const Scene* s : {&a, &b, &c}) {
        ASSERT_EQ(s->primitives.size(), 2u);
        const TextureSpec& t = s->textures.at("fig7");
        ASSERT_EQ(t.kind, TextureKind::File);
        EXPECT_EQ(t.image->width, 512);  // examples/textures/fig7.png, built in
        EXPECT_EQ(t.image->height, 256);
        for (const Primitive* p : s->primitives) EXPECT_EQ(p->GetAttributes().texture, "fig7");
    }
}

TEST(Examples, DefaultIsALineBlendedWithAPoint) {  // Figure 7(c)
    const Scene s = LoadExample(DefaultExampleName);
    ASSERT_EQ(s.primitives.size(), 2u);
    EXPECT_EQ(s.model->Kind(), "blend");
    EXPECT_EQ(s.primitives[0]->Kind(), "line");
    EXPECT_EQ(s.primitives[1]->Kind(), "point");
}

}  // namespace
}  // namespace blobtex

namespace blobtex {
namespace {

TEST(SceneParser, LightsOfEveryTypeGroundAndSky) {
    const Scene s = ParseScene(R"(
lights:
  - {position: [1, 2, 3], radius: 0.5, intensity: 2}
  - {type: sun, direction: [0, -1, 0], angle: 0.53, color: "#ff8000"}
  - {type: spot, position: [0, 5, 0], direction: [0, -1, 0], cone_angle: 40}
  - {type: area, position: [0, 4, 0], direction: [0, -1, 0], size: [2, 1]}
  - {type: ambient, color: [0.5, 0.5, 0.5], ground_color: {linear: [0.1, 0.1, 0.1]}, occlusion: true}
sky: {zenith: [0, 0, 1], horizon: [1, 1, 1]}
textures: {tiles: {procedural: checker}}
ground: {height: -1.5, texture: {name: tiles, scale: [0.5, 0.5], rotate: 45}}
model: {point: {center: [0, 0, 0], radius: 1}}
)",
                               "<t>", ".");
    ASSERT_EQ(s.lights.size(), 5u);
    EXPECT_EQ(s.lights[0].type, LightType::Point);
    EXPECT_EQ(s.lights[0].radius, 0.5);
    EXPECT_EQ(s.lights[0].intensity, 2);
    EXPECT_EQ(s.lights[1].type, LightType::Directional);
    EXPECT_EQ(s.lights[1].angle, 0.53);
    EXPECT_EQ(s.lights[1].color, Vec3(1, SrgbToLinear(128 / 255.0f), 0));
    EXPECT_EQ(s.lights[2].coneAngle, 40);
    EXPECT_EQ(s.lights[3].width, 2);
    EXPECT_EQ(s.lights[3].height, 1);
    EXPECT_TRUE(s.lights[4].occlusion);
    EXPECT_NEAR(s.lights[4].groundColor.x, 0.1, 1e-15);
    ASSERT_TRUE(s.sky && s.ground);
    EXPECT_EQ(s.ground->height, -1.5);
    EXPECT_EQ(s.ground->texture, "tiles");
    EXPECT_EQ(s.ground->placement.scaleU, 0.5);
    EXPECT_EQ(s.ground->placement.rotateDegrees, 45);
}

}  // namespace
}  // namespace blobtex

namespace blobtex {
namespace {

TEST(SceneParser, ASkyFromAnOpenExrFileKeepsItsLinearValues) {
    const std::string dir = test::TempDir();
    // 4 × 2, linear values above 1 (EXR is high dynamic range), one NaN that becomes 0.
    std::vector<float> rgb(4 * 2 * 3, 0.25f);
    rgb[0] = 40.0f;
    rgb[4] = std::nanf("");
    WriteImage(dir + "/env.exr", 4, 2, rgb);
    const std::string scene = test::WriteFile(
        dir, "sky.yaml",
        "sky: {file: env.exr, strength: 0.5}\nmodel: {point: {center: [0, 0, 0], radius: 1}}\n");
    const Scene s = LoadScene(scene);
    ASSERT_TRUE(s.sky && s.sky->image);
    EXPECT_EQ(s.sky->image->width, 4);
    EXPECT_EQ(s.sky->image->height, 2);
    EXPECT_EQ(s.sky->strength, 0.5);
    EXPECT_NEAR(s.sky->image->rgb[0], 40.0f, 0.05f);  // half floats
    EXPECT_EQ(s.sky->image->rgb[4], 0.0f);
    EXPECT_NEAR(s.sky->image->rgb[5], 0.25f, 1e-3f);
}

}  // namespace
}  // namespace blobtex
