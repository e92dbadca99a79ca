#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/field/soft_object_kernel.h"
#include "blobtex/io/examples.h"
#include "blobtex/io/scene.h"
#include "blobtex/render/camera.h"
#include "blobtex/render/polynomial_span.h"
#include "blobtex/render/ray_tracer.h"
#include "blobtex/render/renderer.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

Scene SceneFromYaml(const std::string& yaml) { return ParseScene(yaml, "<test>", "."); }

RenderSettings Small(int w, int h, int spp) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    s.spp = spp;
    return s;
}

// Pixels whose colour differs from black (every AOV image is black where nothing is hit).
int CoveredPixels(const RenderResult& r) {
    int n = 0;
    for (size_t i = 0; i < r.rgb.size(); i += 3) n += (r.rgb[i] + r.rgb[i + 1] + r.rgb[i + 2]) > 0;
    return n;
}

TEST(Renderer, LoneSphereSilhouetteMatchesTheProjectedDisc) {
    // A point of support radius 2 has its surface at r = 1; from distance D the silhouette is
    // a circle of radius tan(asin(r/D)) on the image plane at unit distance.
    for (Intersector mode : {Intersector::Segment, Intersector::Sphere}) {
        const Scene scene = SceneFromYaml(
            "camera: {eye: [0, 0, 6], target: [0, 0, 0], fov: 40}\nmodel: {point: {center: [0, 0, "
            "0], radius: 2}}");
        RenderSettings s = Small(400, 400, 1);
        s.aov = Aov::Primitive;
        s.intersector = mode;
        const RenderResult r = Render(scene, s);
        const double rho = std::tan(std::asin(1.0 / 6)) / std::tan(20 * Pi / 180) * 200;  // pixels
        const double expected = Pi * rho * rho;
        EXPECT_NEAR(CoveredPixels(r) / expected, 1.0, 0.01) << static_cast<int>(mode);
    }
}

std::string ThinLineScene(double supportRadius) {
    std::string yaml = "camera: {eye: [0, 0, 10], target: [0, 0, 0], fov: 40}\n";
    yaml += "model: {line: {from: [-3, 0.013, 0], to: [3, -0.021, 0], radius: ";
    yaml += std::to_string(supportRadius);
    yaml += "}}";
    return yaml;
}

TEST(RayTracer, ThinLineIsNotSkippedAlongItsLength) {
    // Surface radius 0.6 pixel widths: in every image column the line spans, some pixel
    // centre's ray passes within the surface radius, and must hit.
    const double pixel = 2 * 10 * std::tan(20 * Pi / 180) / 300;
    const Scene scene = SceneFromYaml(ThinLineScene(2 * 0.6 * pixel));
    const CompiledField field(*scene.model, scene.iso);
    const PinholeCamera camera(scene.camera, 300, 300);
    RayTracer tracer(field, Intersector::Segment);
    const int first = static_cast<int>(150 - 3 / pixel) + 2,
              last = static_cast<int>(150 + 3 / pixel) - 2;
    for (int x = first; x <= last; ++x) {
        int hits = 0;
        for (int y = 0; y < 300; ++y)
            hits += tracer.Intersect(camera.Generate(x + 0.5, y + 0.5), 0, 100).has_value();
        EXPECT_GE(hits, 1) << "column " << x;
    }
}

TEST(Renderer, ThinLineIsNotSkippedWithJitteredSamples) {
    // Surface diameter 2.1 pixels: each column has a whole pixel inside the line, so even a
    // jittered single sample per pixel finds it.
    const double pixel = 2 * 10 * std::tan(20 * Pi / 180) / 300;
    const Scene scene = SceneFromYaml(ThinLineScene(2 * 1.05 * pixel));
    RenderSettings s = Small(300, 300, 1);
    s.aov = Aov::Primitive;
    const RenderResult r = Render(scene, s);
    const int first = static_cast<int>(150 - 3 / pixel) + 2,
              last = static_cast<int>(150 + 3 / pixel) - 2;
    for (int x = first; x <= last; ++x) {
        int hits = 0;
        for (int y = 0; y < 300; ++y)
            hits += r.rgb[3 * (y * 300 + x)] + r.rgb[3 * (y * 300 + x) + 1] > 0;
        EXPECT_GE(hits, 1) << "column " << x;
    }
}

TEST(RayTracer, GrazingRaysAtTheRimAgreeWithTheClosedForm) {
    const Scene scene = SceneFromYaml("model: {point: {center: [0, 0, 0], radius: 2}}");
    const CompiledField field(*scene.model, scene.iso);
    for (Intersector mode : {Intersector::Segment, Intersector::Sphere}) {
        RayTracer tracer(field, mode);
        for (double rel : {1e-2, 1e-3, 1e-4}) {
            for (double sign : {-1.0, 1.0}) {
                const double b = 1 + sign * rel;  // offset of the ray from the centre
                const auto hit = tracer.Intersect({{b, 0, 5}, {0, 0, -1}}, 0, 100);
                EXPECT_EQ(hit.has_value(), sign < 0) << "offset " << b;
                if (hit) {
                    const double tExact = 5 - std::sqrt(1 - b * b);
                    EXPECT_NEAR(hit->t, tExact, 1e-5) << b;
                    EXPECT_NEAR(scene.model->Value(hit->point), 0.5, 1e-6) << b;
                }
            }
        }
    }
}

class TracerAgreement : public ::testing::TestWithParam<std::string> {};

TEST_P(TracerAgreement, SegmentAndSphereTracingFindTheSameFirstHit) {
    const Scene scene = SceneFromYaml(GetParam());
    const CompiledField field(*scene.model, scene.iso);
    RayTracer segment(field, Intersector::Segment), sphere(field, Intersector::Sphere);
    const uint64_t seed = 77;
    test::Rng rng(seed);
    int hits = 0;
    for (int i = 0; i < 400; ++i) {
        const Vec3 origin = 6.0 * rng.UnitVector();
        const Vec3 dir = glm::normalize(rng.InBall(Vec3(0), 1.2) - origin);
        const auto a = segment.Intersect({origin, dir}, 0, 50),
                   b = sphere.Intersect({origin, dir}, 0, 50);
        ASSERT_EQ(a.has_value(), b.has_value()) << "seed " << seed << " ray " << i;
        if (a) {
            ++hits;
            EXPECT_NEAR(a->t, b->t, 1e-5) << "seed " << seed << " ray " << i;
        }
    }
    EXPECT_GT(hits, 100);
}

// A blend (items in the BVH) and general trees whose root is one always-active item.
INSTANTIATE_TEST_SUITE_P(
    Scenes, TracerAgreement,
    ::testing::Values(
        "model:\n  blend:\n    - line: {from: [-1, -1, 0], to: [1, 1, 0.3], radius: 1}\n"
        "    - point: {center: [0.6, -0.5, 0.2], radius: 1.5}\n"
        "    - circle: {center: [0, 0, 0], normal: [0, 1, 0.3], circle_radius: 1.3, radius: 0.7}",
        "model:\n  difference:\n    - point: {center: [0, 0, 0], radius: 2.6}\n"
        "    - line: {from: [-2, 0.3, 0], to: [2, 0.5, 0.4], radius: 1}",
        "model:\n  twist:\n    rate: 40\n    child:\n      union:\n"
        "        - line: {from: [0.6, -1.2, 0], to: [-0.4, 1.2, 0.3], radius: 1}\n"
        "        - point: {center: [0.5, 0, 0.5], radius: 1.4}"));

TEST(RayTracer, PolynomialFastPathAgreesWithSegmentTracing) {
    // Points and lines take the exact polynomial path; the circle's spans fall back.
    for (const char* extra : {"",
                              "    - circle: {center: [0, 0.5, 0], normal: [1, 0, 0], "
                              "circle_radius: 1, radius: 0.6}\n"}) {
        const Scene scene = SceneFromYaml(
            std::string("model:\n  blend:\n    - line: {from: [-1.5, -1, 0], to: [1, 1.2, 0.3], "
                        "radius: 1.1}\n"
                        "    - point: {center: [0.6, -0.5, 0.2], radius: 1.5, strength: 0.8}\n"
                        "    - line: {from: [0.2, -1.5, -0.8], to: [0.4, 1.5, 0.9], radius: 0.7, "
                        "kernel: cubic}\n"
                        "    - point: {center: [-0.8, 0.9, -0.4], radius: 1.2}\n") +
            extra);
        const CompiledField field(*scene.model, scene.iso);
        const PolynomialSpans polynomial(field);
        RayTracer segment(field, Intersector::Segment),
            exact(field, Intersector::Polynomial, &polynomial);
        const uint64_t seed = 91;
        test::Rng rng(seed);
        int hits = 0;
        for (int i = 0; i < 2000; ++i) {
            const Vec3 origin = 7.0 * rng.UnitVector();
            const Vec3 dir = glm::normalize(rng.InBall(Vec3(0), 1.8) - origin);
            const auto a = segment.Intersect({origin, dir}, 0, 50),
                       b = exact.Intersect({origin, dir}, 0, 50);
            ASSERT_EQ(a.has_value(), b.has_value()) << "seed " << seed << " ray " << i;
            if (!a) continue;
            ++hits;
            EXPECT_NEAR(a->t, b->t, 1e-5) << "seed " << seed << " ray " << i;
            // Exact spans polish to 1e-9; spans that fall back meet the segment contract.
            EXPECT_NEAR(scene.model->Value(b->point), 0.5, *extra ? 1e-4 : 1e-7)
                << "seed " << seed << " ray " << i;
        }
        EXPECT_GT(hits, 500);
    }
}

TEST(Renderer, ImageIsIdenticalWhateverTheThreadCount) {
    const Scene scene = SceneFromYaml(
        "model:\n  blend:\n    - point: {center: [-0.6, 0, 0], radius: 2, color: [1, 0.5, 0]}\n"
        "    - line: {from: [0, -1.5, 0], to: [1, 1, 0], radius: 1.2, color: [0, 0.5, 1]}");
    RenderSettings s = Small(96, 72, 4);
    s.threads = 1;
    const RenderResult one = Render(scene, s);
    s.threads = 2;
    const RenderResult two = Render(scene, s);
    const RenderResult again = Render(scene, s);
    EXPECT_EQ(one.rgb, two.rgb);
    EXPECT_EQ(two.rgb, again.rgb);
    EXPECT_EQ(one.stats.fieldEvaluations, two.stats.fieldEvaluations);
    s.filter = Filter::Gaussian;
    s.threads = 1;
    const RenderResult g1 = Render(scene, s);
    s.threads = 2;
    EXPECT_EQ(g1.rgb, Render(scene, s).rgb);
}

// RenderSettings::stepBudget reaches every ray query: with one step each, rays are marched
// (counted), and the surface they find is the same (marching refines each sign change).
TEST(Renderer, TheStepBudgetBoundsEveryRayAndIsCounted) {
    const Scene scene = SceneFromYaml(
        "model: {twist: {rate: 40, child: {blend: [{line: {from: [-1.2, -0.5, 0], to: [1.2, 0.5, "
        "0], radius: 1}}, {point: {center: [0, 0.6, 0], radius: 1.4}}]}}}");
    RenderSettings s = Small(48, 36, 1);
    const RenderResult full = Render(scene, s);
    EXPECT_EQ(full.stats.budgetFallbacks, 0u);
    s.stepBudget = 1;
    const RenderResult marched = Render(scene, s);
    EXPECT_GT(marched.stats.budgetFallbacks, 100u);  // most of the rays that reach the model
    ASSERT_EQ(marched.rgb.size(), full.rgb.size());
    size_t differ = 0;
    for (size_t i = 0; i < full.rgb.size(); ++i) {
        ASSERT_TRUE(std::isfinite(marched.rgb[i]));
        differ += std::abs(marched.rgb[i] - full.rgb[i]) > 2.0f / 255;
    }
    EXPECT_LE(differ, full.rgb.size() / 100);
}

TEST(Renderer, EndPointCacheKeepsTheImageAndIsTheSameOnAnyThreadCount) {
    // Zoomed onto the default scene's neck, where every sample's eq.-7 path bends: samples a
    // thirtieth of a coarse cache block apart, so the cache interpolates most of them. Its end
    // points are within 1e-4 R of the traced ones: the image stays within 1/255 (linear) of the
    // traced render, and is the same whoever filled the blocks.
    Scene scene = LoadExample("fig7c");
    scene.camera.fov = 3;
    scene.camera.target = {0.4, -0.3, 0};
    RenderSettings s = Small(48, 48, 4);
    s.threads = 1;
    const RenderResult one = Render(scene, s);
    s.threads = 2;
    const RenderResult two = Render(scene, s);
    s.trajectory.cache = false;
    const RenderResult traced = Render(scene, s);
    EXPECT_EQ(one.rgb, two.rgb);
    EXPECT_GT(one.stats.mapping.interpolated, one.stats.mapping.pathMappings / 2);
    EXPECT_LT(one.stats.mapping.trajectories, traced.stats.mapping.trajectories / 2);
    EXPECT_EQ(traced.stats.mapping.interpolated, 0u);
    EXPECT_EQ(one.stats.mapping.pathMappings, traced.stats.mapping.pathMappings);
    ASSERT_EQ(one.rgb.size(), traced.rgb.size());
    for (size_t i = 0; i < one.rgb.size(); ++i)
        ASSERT_NEAR(one.rgb[i], traced.rgb[i], 1.0 / 255) << i;
}

TEST(Renderer, RandomScenesNeverProduceNonFiniteValues) {
    const char* types[] = {"point", "line", "cone", "circle", "polyline"};
    for (uint64_t seed = 1; seed <= 6; ++seed) {
        test::Rng rng(seed);
        std::string yaml = "model:\n  blend:\n";
        auto v = [&](double s) {  // appends: g++ 12 warns falsely on "[" + std::string chains
            std::string out = "[";
            for (int k = 0; k < 3; ++k) {
                out += std::to_string(rng.Uniform(-s, s));
                out += k < 2 ? ", " : "]";
            }
            return out;
        };
        for (int i = 0; i < 8; ++i) {
            const std::string type = types[static_cast<int>(rng.Uniform(0, 5))];
            const std::string R = std::to_string(rng.Uniform(0.3, 2));
            const std::string c = ", strength: " + std::to_string(rng.Uniform(0.2, 1.5));
            if (type == "point")
                yaml += "    - point: {center: " + v(2) + ", radius: " + R + c + "}\n";
            if (type == "line")
                yaml +=
                    "    - line: {from: " + v(2) + ", to: " + v(2) + ", radius: " + R + c + "}\n";
            if (type == "cone")
                yaml += "    - cone: {from: " + v(2) + ", to: " + v(2) + ", radius_from: " + R +
                        ", radius_to: 0.4" + c + "}\n";
            if (type == "circle")
                yaml += "    - circle: {center: " + v(2) + ", normal: " + v(1) +
                        ", circle_radius: 1, radius: " + R + c + "}\n";
            if (type == "polyline")
                yaml += "    - polyline: {points: [" + v(2) + ", " + v(2) + ", " + v(2) +
                        "], radius: " + R + c + "}\n";
        }
        const Scene scene = SceneFromYaml(yaml);
        for (Aov aov : {Aov::None, Aov::Normal, Aov::Steps}) {
            RenderSettings s = Small(40, 30, 2);
            s.aov = aov;
            const RenderResult r = Render(scene, s);
            for (float x : r.rgb) ASSERT_TRUE(std::isfinite(x)) << "seed " << seed;
            EXPECT_TRUE(std::isfinite(r.stats.FieldEvaluationsPerRay())) << "seed " << seed;
            EXPECT_GT(r.stats.fieldEvaluations, 0u) << "seed " << seed;
        }
    }
}

TEST(Renderer, StatisticsCountRays) {
    const Scene scene = SceneFromYaml("model: {point: {center: [0, 0, 0], radius: 2}}");
    RenderSettings s = Small(32, 24, 2);
    s.intersector = Intersector::Segment;
    const RenderResult r = Render(scene, s);
    EXPECT_EQ(r.stats.cameraRays, 32u * 24u * 2u);
    EXPECT_GT(r.stats.shadowRays, 0u);
    EXPECT_EQ(r.stats.Rays(), r.stats.cameraRays + r.stats.shadowRays);
    EXPECT_GT(r.stats.FieldEvaluationsPerRay(), 1.0);  // tracing steps plus refinement
    // The clocks ran: the whole render took time, set-up is part of it, and the tiles' time
    // summed over threads is at least the shading part of it.
    EXPECT_GT(r.stats.secondsTotal, 0.0);
    EXPECT_GT(r.stats.secondsSetup, 0.0);
    EXPECT_LT(r.stats.secondsSetup, r.stats.secondsTotal);
    EXPECT_GT(r.stats.secondsThreads, 0.0);
    EXPECT_EQ(r.stats.secondsTexturing, 0.0);  // nothing is textured
    // The default, polynomial, evaluates each active term once per span (rays that miss the
    // support evaluate nothing), far fewer than segment tracing.
    const RenderResult p = Render(scene, Small(32, 24, 2));
    EXPECT_GT(p.stats.FieldEvaluationsPerRay(), 0.0);
    EXPECT_LT(p.stats.FieldEvaluationsPerRay(), r.stats.FieldEvaluationsPerRay());
}

TEST(Renderer, TimesTexturingOnlyWhenAsked) {
    // The texturing clock is read only for renders that report its time; the image and the
    // counts do not depend on it.
    const Scene scene = SceneFromYaml(
        "textures: {t: {procedural: uv}}\n"
        "model:\n  blend:\n"
        "    - point: {center: [0, 0, 0], radius: 2, texture: t}\n"
        "    - point: {center: [1.4, 0, 0], radius: 1.6}\n");
    RenderSettings s = Small(32, 24, 1);
    const RenderResult plain = Render(scene, s);
    s.timeTexturing = true;
    const RenderResult timed = Render(scene, s);
    EXPECT_GT(plain.stats.mapping.trajectories, 0u);
    EXPECT_EQ(plain.stats.mapping.trajectories, timed.stats.mapping.trajectories);
    EXPECT_EQ(plain.stats.secondsTexturing, 0.0);
    EXPECT_GT(timed.stats.secondsTexturing, 0.0);
    EXPECT_LT(timed.stats.secondsTexturing, timed.stats.secondsThreads);
    EXPECT_EQ(plain.rgb, timed.rgb);
}

TEST(PinholeCamera, CentreRayLooksAtTheTarget) {
    Camera c;
    c.eye = {1, 2, 3};
    c.target = {0, 0, 0};
    const PinholeCamera cam(c, 64, 48);
    const Ray r = cam.Generate(32, 24);
    EXPECT_NEAR(glm::length(r.direction - glm::normalize(c.target - c.eye)), 0, 1e-12);
}

}  // namespace
}  // namespace blobtex

namespace blobtex {
namespace {

TEST(Renderer, CompiledFieldAndTreeRenderTheSameImage) {
    // Transforms folded into capsules, nested sums flattened, a subtree kept: the image through
    // the compiled field is the tree's (hit points agree to the refinement tolerance, so colours
    // agree far below one 8-bit step).
    const Scene scene = SceneFromYaml(R"(camera: {eye: [0, 0, 7], target: [0, 0, 0], fov: 40}
model:
  blend:
    - point: {center: [-1, 0, 0], radius: 1.6, color: [0.9, 0.2, 0.1]}
    - transform:
        rotate: {axis: [0, 0, 1], degrees: 35}
        scale: 1.2
        child: {blend: [{line: {from: [0, -1, 0], to: [0, 1, 0], radius: 1.1, color: [0.1, 0.3, 0.9]}}]}
    - transform:
        scale: [1.5, 0.7, 1]
        child: {point: {center: [1, 1, 0], radius: 1.2, kernel: cubic}}
    - union:
        - point: {center: [1.5, -1, 0], radius: 1.2, color: [0.2, 0.8, 0.2]}
        - line: {from: [1, -1.5, 0], to: [2, -1.5, 0.5], radius: 0.8}
)");
    for (Intersector mode : {Intersector::Segment, Intersector::Polynomial}) {
        RenderSettings s = Small(64, 64, 1);
        s.intersector = mode;
        const RenderResult compiled = Render(scene, s);
        s.evaluator = FieldEvaluator::Tree;
        const RenderResult tree = Render(scene, s);
        ASSERT_EQ(compiled.rgb.size(), tree.rgb.size());
        double worst = 0;
        int covered = 0;
        for (size_t i = 0; i < tree.rgb.size(); ++i) {
            worst = std::max(worst, static_cast<double>(std::abs(compiled.rgb[i] - tree.rgb[i])));
            covered += tree.rgb[i] != static_cast<float>(scene.background[i % 3]);
        }
        EXPECT_LT(worst, 1e-4) << static_cast<int>(mode);
        EXPECT_GT(covered, 1000);
        // The compiled field evaluates no more primitives per ray than the tree.
        EXPECT_LE(compiled.stats.fieldEvaluations, tree.stats.fieldEvaluations);
    }
}

}  // namespace
}  // namespace blobtex

namespace blobtex {
namespace {

TEST(Renderer, ProgressMovesRowByRowAndEndsAtOne) {
    // 32×32 is four 16×16 tiles: progress per tile would report four times.
    const Scene scene = ParseScene("model: {point: {center: [0, 0, 0], radius: 2}}", "<test>", ".");
    RenderSettings s;
    s.width = s.height = 32;
    s.spp = 1;
    s.threads = 1;  // no lock contention: every row reports
    std::vector<double> reports;
    s.progress = [&](double f) { reports.push_back(f); };
    Render(scene, s);
    ASSERT_EQ(reports.size(), 64u);
    for (size_t i = 1; i < reports.size(); ++i) EXPECT_GT(reports[i], reports[i - 1]);
    EXPECT_DOUBLE_EQ(reports.back(), 1.0);
}

}  // namespace
}  // namespace blobtex
