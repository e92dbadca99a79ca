// Conformance suite for every BlobTree node type (fidget-style: one set of properties, every
// implementation), plus closed-form checks per node.
#include "blobtex/blobtree/node.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/attrib/attribute.h"
#include "blobtex/blobtree/compiled_sum.h"
#include "blobtex/field/soft_object_kernel.h"
#include "blobtex/io/examples.h"
#include "blobtex/io/scene.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

Scene ModelScene(const std::string& model) { return ParseScene("model:\n" + model, "<test>", "."); }

struct NodeCase {
    std::string label;
    std::string model;      // YAML under `model:`, indented by two spaces
    bool compiled = false;  // run the suite over the case compiled (CompiledSum) instead
};
void PrintTo(const NodeCase& c, std::ostream* os) { *os << c.label; }

std::vector<NodeCase> Cases() {
    return {
        {"point", "  point: {center: [0.1, 0.2, 0.3], radius: 1.5}"},
        {"line", "  line: {from: [-1, 0, 0], to: [1, 0.5, 0.2], radius: 1.2}"},
        {"cone", "  cone: {from: [0, -1, 0], to: [0.3, 1.5, 0], radius_from: 1.6, radius_to: 0.6}"},
        {"circle",
         "  circle: {center: [0, 0, 0], normal: [0.2, 1, 0.1], circle_radius: 1.2, radius: 0.9}"},
        {"polyline", "  polyline: {points: [[-1, 0, 0], [0, 1, 0], [1, 0, 0.5]], radius: 0.9}"},
        {"cubic_kernel", "  point: {center: [0, 0, 0], radius: 1.5, kernel: cubic, strength: 2}"},
        {"blinn_kernel", "  point: {center: [0, 0, 0], radius: 1.5, kernel: blinn, blobbiness: 3}"},
        {"blend",
         "  blend:\n    - line: {from: [0, -2, 0], to: [0, 0, 0], radius: 1.2}\n"
         "    - point: {center: [0, 0.9, 0], radius: 1.4}"},
        {"negative_blend",
         "  blend:\n    - point: {center: [0, 0, 0], radius: 2}\n"
         "    - point: {center: [0.8, 0, 0], radius: 1, strength: -0.7}"},
        {"ricci",
         "  ricci:\n    n: 3\n    children:\n      - point: {center: [-0.6, 0, 0], radius: 1.5}\n"
         "      - point: {center: [0.6, 0, 0], radius: 1.5}"},
        {"union",
         "  union:\n    - point: {center: [-0.6, 0, 0], radius: 1.5}\n"
         "    - line: {from: [0, -1, 0], to: [1, 1, 0], radius: 1}"},
        {"intersection",
         "  intersection:\n    - point: {center: [-0.4, 0, 0], radius: 2}\n"
         "    - point: {center: [0.4, 0, 0], radius: 2}"},
        {"difference",
         "  difference:\n    - point: {center: [0, 0, 0], radius: 2}\n"
         "    - point: {center: [0.8, 0.3, 0], radius: 1.2}"},
        {"transform",
         "  transform:\n    translate: [1, -0.5, 0.3]\n    rotate: {axis: [1, 1, 0], degrees: 35}\n"
         "    scale: [1.5, 0.7, 1.1]\n    child: {line: {from: [-1, 0, 0], to: [1, 0, 0], radius: "
         "1}}"},
        {"twist",
         "  twist:\n    rate: 40\n    child: {line: {from: [0.5, -1.5, 0], to: [-0.3, 1.5, 0.4], "
         "radius: 0.9}}"},
        {"taper",
         "  taper:\n    from: -1\n    to: 1.5\n    scale_from: 1.4\n    scale_to: 0.6\n"
         "    child: {cone: {from: [0.3, -2, 0], to: [0, 2, 0.2], radius_from: 1.2, radius_to: "
         "0.8}}"},
        {"bend",
         "  bend:\n    rate: 20\n    child: {line: {from: [0, -1, 0], to: [0, 2, 0], radius: 1}}"},
        {"bend_negative",
         "  bend:\n    rate: -25\n    child: {point: {center: [0.3, 1, 0], radius: 1.4}}"},
        {"controlled",
         "  controlled:\n    children:\n      - point: {name: a, center: [-1, 0, 0], radius: 1.4}\n"
         "      - point: {name: b, center: [0, 0.2, 0], radius: 1.4}\n"
         "      - point: {name: c, center: [1, 0, 0], radius: 1.4}\n    edges: [[a, b], [b, c]]"},
    };
}

// Every case again, compiled: the compiled field (capsule terms, folded transforms, subtrees
// over compiled groups) must meet the same properties as the tree. Plus blends large enough
// to become compiled groups, alone and below a union.
std::vector<NodeCase> CompiledCases() {
    std::vector<NodeCase> cases = Cases();
    std::string big = "  blend:\n", underUnion = "  union:\n    - blend:\n";
    for (int i = 0; i < 12; ++i) {
        const std::string point = "point: {center: [" + std::to_string(0.4 * i - 2) + ", " +
                                  std::to_string(0.3 * (i % 3)) + ", 0], radius: 1.1}";
        big += "    - " + point + "\n";
        underUnion += "        - " + point + "\n";
    }
    underUnion += "    - line: {from: [0, -1, 0], to: [0, 1.5, 0.5], radius: 0.9}";
    cases.push_back({"large_blend", big});
    cases.push_back({"union_of_large_blend", underUnion});
    for (NodeCase& c : cases) c.compiled = true;
    return cases;
}

class AnyNode : public ::testing::TestWithParam<NodeCase> {
  protected:
    void SetUp() override {
        scene = ModelScene(GetParam().model);
        if (GetParam().compiled) compiled = std::make_unique<CompiledSum>(*scene.model, scene.iso);
        box = model().SupportBox();
    }
    const Node& model() const { return compiled ? *compiled : *scene.model; }
    Scene scene;
    std::unique_ptr<Node> compiled;
    Box box;
};

TEST_P(AnyNode, GradientMatchesCentralDifferences) {
    const uint64_t seed = 101;
    test::Rng rng(seed);
    const auto f = [&](const Vec3& p) { return model().Value(p); };
    int checked = 0;
    for (int trial = 0; trial < 3000 && checked < 500; ++trial) {
        const Vec3 p = rng.InBox(box);
        const FieldSample s = model().Sample(p);
        ASSERT_DOUBLE_EQ(s.value, model().Value(p));
        if (s.value == 0) continue;
        const Vec3 fd = test::CentralDifference(f, p, 1e-5);
        const Vec3 fd2 = test::CentralDifference(f, p, 2e-5);
        // Two step sizes that disagree mean a kink (CSG switch, cone end plane) in the stencil.
        if (glm::length(fd - fd2) > 1e-8 * std::max(1.0, glm::length(fd))) continue;
        ++checked;
        EXPECT_LT(glm::length(fd - s.gradient), 1e-6 * std::max(glm::length(s.gradient), 1e-3))
            << "seed " << seed << " trial " << trial << " p " << p << " fd " << fd << " analytic "
            << s.gradient;
    }
    EXPECT_GE(checked, 200);
}

TEST_P(AnyNode, IntervalBoundContainsSamples) {
    const uint64_t seed = 202;
    test::Rng rng(seed);
    for (int trial = 0; trial < 300; ++trial) {
        const Ball ball{rng.InBox(box.Expanded(0.5)), rng.Uniform(0.01, 1.5)};
        const Interval bound = model().ValueBound(ball);
        for (int i = 0; i < 50; ++i) {
            const double v = model().Value(rng.InBall(ball.center, ball.radius));
            ASSERT_TRUE(bound.lo - 1e-12 <= v && v <= bound.hi + 1e-12)
                << "seed " << seed << " trial " << trial << " value " << v << " bound " << bound;
        }
    }
}

TEST_P(AnyNode, LipschitzBoundNeverExceeded) {
    const uint64_t seed = 303;
    test::Rng rng(seed);
    for (int trial = 0; trial < 300; ++trial) {
        const Ball ball{rng.InBox(box.Expanded(0.5)), rng.Uniform(0.01, 1.5)};
        const double L = model().LipschitzBound(ball);
        for (int i = 0; i < 50; ++i) {
            const Vec3 x = rng.InBall(ball.center, ball.radius);
            const Vec3 y = rng.InBall(ball.center, ball.radius);
            ASSERT_LE(std::abs(model().Value(x) - model().Value(y)),
                      L * glm::length(x - y) * (1 + 1e-9) + 1e-12)
                << "seed " << seed << " trial " << trial;
            ASSERT_LE(glm::length(model().Sample(x).gradient), L * (1 + 1e-9) + 1e-12)
                << "seed " << seed << " trial " << trial;
        }
    }
    // The segment form bounds the same field along the segment.
    const Vec3 a = box.lo, b = box.hi;
    const double L = model().LipschitzBound(a, b);
    for (int i = 0; i < 200; ++i) {
        const Vec3 x = a + (i / 200.0) * (b - a), y = a + ((i + 1) / 200.0) * (b - a);
        EXPECT_LE(std::abs(model().Value(x) - model().Value(y)),
                  L * glm::length(x - y) * (1 + 1e-9) + 1e-12);
    }
}

TEST_P(AnyNode, SegmentBoundsHoldAlongTheSegment) {
    const uint64_t seed = 606;
    test::Rng rng(seed);
    for (int trial = 0; trial < 300; ++trial) {
        const Vec3 a = rng.InBox(box.Expanded(0.5));
        const Vec3 b = a + rng.Uniform(0.01, 2.0) * rng.UnitVector();
        const RegionBound bound = model().BoundAlong(a, b);
        double previous = model().Value(a);
        for (int i = 1; i <= 100; ++i) {
            const Vec3 x = a + (i / 100.0) * (b - a);
            const double v = model().Value(x);
            ASSERT_TRUE(bound.value.lo - 1e-12 <= v && v <= bound.value.hi + 1e-12)
                << "seed " << seed << " trial " << trial << " value " << v << " bound "
                << bound.value;
            ASSERT_LE(std::abs(v - previous),
                      bound.lipschitz * glm::length(b - a) / 100 * (1 + 1e-9) + 1e-12)
                << "seed " << seed << " trial " << trial;
            previous = v;
        }
    }
}

TEST_P(AnyNode, FieldVanishesOutsideSupportBox) {
    const uint64_t seed = 404;
    test::Rng rng(seed);
    const Box outer{box.lo - box.Extent(), box.hi + box.Extent()};
    int outside = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const Vec3 p = rng.InBox(outer);
        if (box.Contains(p)) continue;
        ++outside;
        ASSERT_LE(model().Value(p), 0) << "seed " << seed << " trial " << trial << " p " << p;
    }
    EXPECT_GT(outside, 1000);
}

TEST_P(AnyNode, AttributeWeightsSumToOne) {
    const uint64_t seed = 505;
    test::Rng rng(seed);
    int contributing = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const Vec3 p = rng.InBox(box);
        const auto weights = AttributeWeights(model(), p);
        if (weights.empty()) continue;
        ++contributing;
        double sum = 0;
        for (const auto& w : weights) {
            EXPECT_GT(w.weight, 0);
            EXPECT_LE(w.weight, 1 + 1e-15);
            sum += w.weight;
        }
        EXPECT_NEAR(sum, 1, 1e-12) << "seed " << seed << " trial " << trial;
    }
    EXPECT_GT(contributing, 50);
}

INSTANTIATE_TEST_SUITE_P(Nodes, AnyNode, ::testing::ValuesIn(Cases()),
                         [](const auto& testInfo) { return testInfo.param.label; });
INSTANTIATE_TEST_SUITE_P(Compiled, AnyNode, ::testing::ValuesIn(CompiledCases()),
                         [](const auto& testInfo) { return testInfo.param.label; });

// --- closed forms --------------------------------------------------------------------------

const SoftObjectKernel soft;

TEST(SumBlend, IsTheSumOfSoftObjectFields) {  // eq. 1 with eq. 2
    const Scene s = ModelScene(
        "  blend:\n    - point: {center: [-1, 0, 0], radius: 2}\n    - point: {center: [1, 0, 0], "
        "radius: 3}");
    const Vec3 p(0.2, 0.5, -0.3);
    const double f1 = soft.Value(glm::length(p - Vec3(-1, 0, 0)), 2);
    const double f2 = soft.Value(glm::length(p - Vec3(1, 0, 0)), 3);
    EXPECT_NEAR(s.model->Value(p), f1 + f2, 1e-15);
    // eq. 3 (corrected): w_i = c_i f_i / Σ c_j f_j.
    const auto w = AttributeWeights(*s.model, p);
    ASSERT_EQ(w.size(), 2u);
    EXPECT_NEAR(w[0].weight, f1 / (f1 + f2), 1e-15);
    EXPECT_NEAR(w[1].weight, f2 / (f1 + f2), 1e-15);
}

TEST(SumBlend, ColourInterpolatesByFieldWeight) {  // Figure 2
    const Scene s = LoadExample("fig2");
    const auto w = AttributeWeights(*s.model, Vec3(0, 0, 0));
    const Attributes a = InterpolateAttributes(w);
    // The midpoint of two equal points: the mean of yellow and blue.
    EXPECT_NEAR(a.color.x, 0.5, 1e-12);
    EXPECT_NEAR(a.color.y, 0.5, 1e-12);
    EXPECT_NEAR(a.color.z, 0.5, 1e-12);
}

TEST(Primitive, LoneSurfaceAtHalfTheSupportRadius) {
    const Scene s = ModelScene("  line: {from: [0, 0, 0], to: [0, 3, 0], radius: 2}");
    EXPECT_NEAR(s.model->Value({1, 1.5, 0}), 0.5, 1e-15);
    EXPECT_NEAR(s.model->Value({0, 4, 0}), 0.5, 1e-15);
    EXPECT_NEAR(s.primitives[0]->SurfaceDistance(0.5, 2), 1.0, 1e-12);
}

TEST(ConePrimitive, FieldUsesTheLocalRadius) {
    const Scene s =
        ModelScene("  cone: {from: [0, 0, 0], to: [0, 2, 0], radius_from: 2, radius_to: 1}");
    // At t = 0.5, R = 1.5: the surface is at r = 0.75.
    EXPECT_NEAR(s.model->Value({0.75, 1, 0}), 0.5, 1e-15);
    EXPECT_NEAR(s.model->Value({0, 2.5, 0}), 0.5, 1e-15);  // the R = 1 end ball
    EXPECT_NEAR(s.model->Value({0, -1, 0}), 0.5, 1e-15);   // the R = 2 end ball
}

TEST(RicciBlend, ExponentOneIsTheSumAndLargeTendsToMax) {
    const std::string kids =
        "    children:\n      - point: {center: [-0.5, 0, 0], radius: 2}\n"
        "      - point: {center: [0.5, 0, 0], radius: 2}";
    const Scene one = ModelScene("  ricci:\n    n: 1\n" + kids);
    const Scene big = ModelScene("  ricci:\n    n: 200\n" + kids);
    const Vec3 p(0.3, 0.2, 0);
    const double f1 = soft.Value(glm::length(p - Vec3(-0.5, 0, 0)), 2);
    const double f2 = soft.Value(glm::length(p - Vec3(0.5, 0, 0)), 2);
    EXPECT_NEAR(one.model->Value(p), f1 + f2, 1e-14);
    EXPECT_NEAR(big.model->Value(p), std::max(f1, f2), 1e-2);
    EXPECT_GE(big.model->Value(p), std::max(f1, f2));
}

TEST(CsgNode, MaxMinAndDifference) {
    const std::string kids =
        "    - point: {center: [-0.5, 0, 0], radius: 2}\n    - point: {center: [0.5, 0, 0], "
        "radius: 1.5}";
    const Scene u = ModelScene("  union:\n" + kids), i = ModelScene("  intersection:\n" + kids),
                d = ModelScene("  difference:\n" + kids);
    for (const Vec3 p : {Vec3(0.1, 0.2, 0), Vec3(-1, 0.3, 0.2), Vec3(0.9, -0.2, 0)}) {
        const double f1 = soft.Value(glm::length(p - Vec3(-0.5, 0, 0)), 2);
        const double f2 = soft.Value(glm::length(p - Vec3(0.5, 0, 0)), 1.5);
        EXPECT_NEAR(u.model->Value(p), std::max(f1, f2), 1e-15);
        EXPECT_NEAR(i.model->Value(p), std::min(f1, f2), 1e-15);
        EXPECT_NEAR(d.model->Value(p), std::min(f1, 1 - f2), 1e-15);
    }
}

TEST(TransformNode, MovesScalesAndRotatesExactly) {
    const Scene moved = ModelScene(
        "  transform:\n    translate: [1, 2, 3]\n    scale: 2\n    child: {point: {center: [0, 0, "
        "0], radius: 1}}");
    const Vec3 p(1.4, 2.5, 2.9);
    EXPECT_NEAR(moved.model->Value(p), soft.Value(glm::length(p - Vec3(1, 2, 3)), 2), 1e-15);
    const Scene rotated = ModelScene(
        "  transform:\n    rotate: {axis: [0, 0, 1], degrees: 90}\n    child: {line: {from: [0, 0, "
        "0], to: [2, 0, 0], radius: 1}}");
    const Scene expected = ModelScene("  line: {from: [0, 0, 0], to: [0, 2, 0], radius: 1}");
    for (const Vec3 q : {Vec3(0.3, 1.0, 0.2), Vec3(-0.4, 2.2, 0.1)})
        EXPECT_NEAR(rotated.model->Value(q), expected.model->Value(q), 1e-14);
}

TEST(WarpNode, IdentityWarpsLeaveTheFieldAlone) {
    const std::string child =
        "    child: {line: {from: [0.3, -1, 0], to: [-0.2, 1, 0.5], radius: 1}}";
    const Scene plain = ModelScene("  line: {from: [0.3, -1, 0], to: [-0.2, 1, 0.5], radius: 1}");
    const Scene twist = ModelScene("  twist:\n    rate: 0\n" + child);
    const Scene taper = ModelScene(
        "  taper:\n    from: -1\n    to: 1\n    scale_from: 1\n    scale_to: 1\n" + child);
    for (const Vec3 p : {Vec3(0.1, 0.2, 0.3), Vec3(-0.5, 0.7, 0.1)}) {
        EXPECT_NEAR(twist.model->Value(p), plain.model->Value(p), 1e-15);
        EXPECT_NEAR(taper.model->Value(p), plain.model->Value(p), 1e-15);
    }
}

TEST(WarpNode, TwistOfAnAxialLineIsTheLine) {
    const Scene plain = ModelScene("  line: {from: [0, -1, 0], to: [0, 1, 0], radius: 1}");
    const Scene twist = ModelScene(
        "  twist:\n    rate: 90\n    child: {line: {from: [0, -1, 0], to: [0, 1, 0], radius: 1}}");
    for (const Vec3 p : {Vec3(0.3, 0.2, 0.1), Vec3(-0.2, 0.9, 0.4)})
        EXPECT_NEAR(twist.model->Value(p), plain.model->Value(p), 1e-15);
}

TEST(WarpNode, TaperScalesCrossSections) {
    // A line along y tapered by s: the cross-section at y has surface radius 0.5·s(y).
    const Scene s = ModelScene(
        "  taper:\n    from: 0\n    to: 2\n    scale_from: 1\n    scale_to: 0.5\n"
        "    child: {line: {from: [0, -3, 0], to: [0, 3, 0], radius: 1}}");
    EXPECT_NEAR(s.model->Value({0.375, 1, 0}), 0.5, 1e-15);  // s(1) = 0.75
    EXPECT_NEAR(s.model->Value({0, 2, 0.25}), 0.5, 1e-15);   // s(2) = 0.5, and constant beyond
    EXPECT_NEAR(s.model->Value({0.25, 2.5, 0}), 0.5, 1e-15);
}

TEST(WarpNode, BendOfALineIsAnArcOfATorus) {
    // A line along y bent with curvature k lies on the circle of radius 1/k around (1/k, 0).
    const double k = 20 * Pi / 180;
    const Scene bent = ModelScene(
        "  bend:\n    rate: 20\n    child: {line: {from: [0, 0, 0], to: [0, 4, 0], radius: 1}}");
    for (double theta : {0.1, 0.4, 0.7}) {
        for (double rho : {1 / k - 0.3, 1 / k + 0.2}) {
            const Vec3 p(1 / k - rho * std::cos(theta), rho * std::sin(theta), 0.1);
            const double r = std::hypot(rho - 1 / k, 0.1);
            EXPECT_NEAR(bent.model->Value(p), soft.Value(r, 1), 1e-12) << theta << " " << rho;
        }
    }
}

TEST(ControlledBlend, CompleteGraphSumsAndNoEdgesIsAUnion) {
    const std::string kids =
        "    children:\n      - point: {name: a, center: [-0.5, 0, 0], radius: 2}\n"
        "      - point: {name: b, center: [0.5, 0, 0], radius: 2}\n";
    const Scene sum = ModelScene("  controlled:\n" + kids + "    edges: [[a, b]]");
    const Scene uni = ModelScene("  controlled:\n" + kids);
    const Vec3 p(0.1, 0.3, 0);
    const double f1 = soft.Value(glm::length(p - Vec3(-0.5, 0, 0)), 2);
    const double f2 = soft.Value(glm::length(p - Vec3(0.5, 0, 0)), 2);
    EXPECT_NEAR(sum.model->Value(p), f1 + f2, 1e-15);
    EXPECT_NEAR(uni.model->Value(p), std::max(f1, f2), 1e-15);
}

TEST(ControlledBlend, ChainEndsDoNotBlendThroughTheMiddle) {
    // a–b–c: where a and c overlap far from b, F is the larger of them, not their sum.
    const Scene s = ModelScene(
        "  controlled:\n    children:\n      - point: {name: a, center: [-1, 0, 0], radius: 2}\n"
        "      - point: {name: b, center: [0, 5, 0], radius: 2}\n"
        "      - point: {name: c, center: [1, 0, 0], radius: 2}\n    edges: [[a, b], [b, c]]");
    const Vec3 p(0.2, -0.5, 0);
    const double fa = soft.Value(glm::length(p - Vec3(-1, 0, 0)), 2);
    const double fc = soft.Value(glm::length(p - Vec3(1, 0, 0)), 2);
    EXPECT_NEAR(s.model->Value(p), std::max(fa, fc), 1e-15);
}

TEST(AttributeWeights, DifferencePassesTheActiveChild) {
    const Scene s = ModelScene(
        "  difference:\n    - point: {name: body, center: [0, 0, 0], radius: 2}\n"
        "    - point: {name: bite, center: [1, 0, 0], radius: 1}");
    const auto outer = AttributeWeights(*s.model, {-0.5, 0, 0});
    ASSERT_EQ(outer.size(), 1u);
    EXPECT_EQ(outer[0].primitive->Name(), "body");
    const auto cut = AttributeWeights(*s.model, {0.7, 0, 0});
    ASSERT_EQ(cut.size(), 1u);
    EXPECT_EQ(cut[0].primitive->Name(), "bite");
}

}  // namespace
}  // namespace blobtex
