// The ground plane and soft shadows in rendered images, against closed forms: the hard shadow
// of a sphere on the plane, soft shadows tending to it as the light shrinks, and their
// convergence with samples.
#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/io/scene.h"
#include "blobtex/render/camera.h"
#include "blobtex/render/renderer.h"

namespace blobtex {
namespace {

// A point of support radius 2 (its surface the sphere of radius 1 about (0, 2, 0)) over a
// white ground at y = 0, one point light, seen from straight above.
std::string ShadowScene(const std::string& lightExtra) {
    return "camera: {eye: [0, 30, 0], target: [0, 0, 0], up: [0, 0, -1], fov: 20}\n"
           "ground: {height: 0, color: {linear: [1, 1, 1]}}\n"
           "lights: [{position: [1.5, 6, 0.5]" +
           lightExtra +
           "}]\n"
           "model: {point: {center: [0, 2, 0], radius: 2}}\n";
}

const Vec3 SphereCentre(0, 2, 0), LightPosition(1.5, 6, 0.5);

// Whether the segment from ground point g to the light passes through the unit sphere.
bool InShadow(const Vec3& g) {
    const Vec3 d = LightPosition - g;
    const double t = std::clamp(glm::dot(SphereCentre - g, d) / glm::dot(d, d), 0.0, 1.0);
    return glm::length(g + t * d - SphereCentre) < 1;
}

TEST(Ground, TheShadowOfALoneSphereIsTheClosedFormConic) {
    const Scene scene = ParseScene(ShadowScene(""), "<t>", ".");
    RenderSettings s;
    s.width = s.height = 120;
    s.spp = 1;
    const RenderResult r = Render(scene, s);
    const PinholeCamera camera(scene.camera, s.width, s.height);
    int shadowed = 0, lit = 0, wrong = 0;
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            // Only pixels whose four corners agree, and that do not see the sphere itself.
            int inShadow = 0;
            bool seesSphere = false;
            for (int c = 0; c < 4; ++c) {
                const Ray ray = camera.Generate(x + (c & 1), y + (c >> 1));
                const double t = -ray.origin.y / ray.direction.y;
                const Vec3 g = ray.origin + t * ray.direction;
                inShadow += InShadow(g);
                const Vec3 toC = SphereCentre - ray.origin;
                seesSphere |=
                    glm::length(toC - glm::dot(toC, ray.direction) * ray.direction) < 1.01;
            }
            if (seesSphere || (inShadow % 4) != 0) continue;
            const float value = r.rgb[3 * (y * s.width + x)];
            // Shadowed: the ambient term alone (0.15 of white); lit: at least half the light more.
            const bool dark = value < 0.3f;
            (inShadow ? shadowed : lit)++;
            wrong += dark != (inShadow == 4);
            if (inShadow) {
                EXPECT_NEAR(value, 0.15, 1e-6) << x << "," << y;
            }
        }
    EXPECT_GT(shadowed, 300);
    EXPECT_GT(lit, 5000);
    EXPECT_EQ(wrong, 0);
}

// Mean absolute difference of two renders, in 8-bit steps of the linear value.
double MeanDifference(const RenderResult& a, const RenderResult& b) {
    double sum = 0;
    for (size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(a.rgb[i] - b.rgb[i]);
    return 255 * sum / static_cast<double>(a.rgb.size());
}

TEST(Ground, SoftShadowsTendToTheHardOneAsTheLightShrinks) {
    RenderSettings s;
    s.width = s.height = 48;
    s.spp = 16;
    const RenderResult hard = Render(ParseScene(ShadowScene(""), "<t>", "."), s);
    double previous = 1e9;
    for (double radius : {0.8, 0.2, 0.05, 1e-5}) {
        const RenderResult soft =
            Render(ParseScene(ShadowScene(", radius: " + std::to_string(radius)), "<t>", "."), s);
        const double d = MeanDifference(soft, hard);
        EXPECT_LT(d, previous) << radius;
        previous = d;
    }
    EXPECT_LT(previous, 0.01);
}

TEST(Ground, APenumbraAt64SamplesIsWithinTwoLevelsOf1024) {
    // Averaged over the penumbra only (where all the noise is): the pixels where the
    // 1024-sample image differs from the hard shadow's by more than one level.
    RenderSettings s;
    s.width = s.height = 64;
    s.spp = 1024;
    const RenderResult hard = Render(ParseScene(ShadowScene(""), "<t>", "."), s);
    const Scene scene = ParseScene(ShadowScene(", radius: 0.8"), "<t>", ".");
    const RenderResult at1024 = Render(scene, s);
    s.spp = 64;
    const RenderResult at64 = Render(scene, s);
    double sum = 0;
    int penumbra = 0;
    for (size_t i = 0; i < hard.rgb.size(); ++i) {
        if (255 * std::abs(at1024.rgb[i] - hard.rgb[i]) <= 1) continue;
        ++penumbra;
        sum += 255 * std::abs(at64.rgb[i] - at1024.rgb[i]);
    }
    ASSERT_GT(penumbra, 100);
    EXPECT_LE(sum / penumbra, 2.0);
    RecordProperty("penumbra_values", penumbra);
    RecordProperty("mean_difference_255", std::to_string(sum / penumbra));
}

TEST(Ground, ShadowsAndImagesAreIdenticalWhateverTheThreadCount) {
    const Scene scene = ParseScene(
        ShadowScene(", radius: 0.5") + "sky: {zenith: [0.2, 0.4, 0.9], horizon: [0.9, 0.9, 1]}\n",
        "<t>", ".");
    RenderSettings s;
    s.width = s.height = 40;
    s.spp = 9;
    s.threads = 1;
    const RenderResult one = Render(scene, s);
    s.threads = 4;
    const RenderResult four = Render(scene, s);
    EXPECT_EQ(one.rgb, four.rgb);
}

}  // namespace
}  // namespace blobtex
