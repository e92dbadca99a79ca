// Conformance suite for every BlobTree node type (fidget-style: one set of properties, every
// implementation), plus closed-form checks per node. Trees are built in code (testutil/trees.h):
// the blobtree sits below the scene parser.
#include "blobtex/blobtree/node.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "blobtex/blobtree/compiled_sum.h"
#include "blobtex/field/soft_object_kernel.h"
#include "blobtex/skeleton/segment_geometry.h"
#include "testutil/testutil.h"
#include "testutil/trees.h"

namespace blobtex {
namespace {

using namespace test;  // the tree builders

struct NodeCase {
    std::string label;
    std::function<std::unique_ptr<Node>()> build;
    bool compiled = false;  // run the suite over the case compiled (CompiledSum) instead
};
void PrintTo(const NodeCase& c, std::ostream* os) { *os << c.label; }

std::vector<NodeCase> Cases() {
    return {
        {"point",
         [] {
             return Point({0.1, 0.2, 0.3}, 1.5);
         }},
        {"line",
         [] {
             return Line({-1, 0, 0}, {1, 0.5, 0.2}, 1.2);
         }},
        {"cone",
         [] {
             return Cone({0, -1, 0}, {0.3, 1.5, 0}, 1.6, 0.6);
         }},
        // A cone whose radius changes 17 times faster than along its length (a fuzzer's
        // spike): bounds over regions near either end use the radii there.
        {"steep_cone",
         [] {
             return Cone({0, -0.05, 0}, {0.1, 0.05, 0}, 2.5, 0.08);
         }},
        {"circle",
         [] {
             return Circle({0, 0, 0}, {0.2, 1, 0.1}, 1.2, 0.9);
         }},
        {"polyline",
         [] {
             return Polyline({{-1, 0, 0}, {0, 1, 0}, {1, 0, 0.5}}, 0.9);
         }},
        {"cubic_kernel",
         [] {
             return Point({0, 0, 0}, 1.5, {.strength = 2, .kernel = "cubic"});
         }},
        {"blinn_kernel",
         [] {
             return Point({0, 0, 0}, 1.5, {.kernel = "blinn", .blobbiness = 3});
         }},
        {"blend",
         [] {
             return Blend(Line({0, -2, 0}, {0, 0, 0}, 1.2), Point({0, 0.9, 0}, 1.4));
         }},
        {"negative_blend",
         [] {
             return Blend(Point({0, 0, 0}, 2), Point({0.8, 0, 0}, 1, {.strength = -0.7}));
         }},
        {"ricci",
         [] {
             return Ricci(3, Point({-0.6, 0, 0}, 1.5), Point({0.6, 0, 0}, 1.5));
         }},
        {"union",
         [] {
             return Union(Point({-0.6, 0, 0}, 1.5), Line({0, -1, 0}, {1, 1, 0}, 1));
         }},
        {"intersection",
         [] {
             return Intersection(Point({-0.4, 0, 0}, 2), Point({0.4, 0, 0}, 2));
         }},
        {"difference",
         [] {
             return Difference(Point({0, 0, 0}, 2), Point({0.8, 0.3, 0}, 1.2));
         }},
        {"transform",
         [] {
             return Transform({.translate = {1, -0.5, 0.3},
                               .axis = {1, 1, 0},
                               .degrees = 35,
                               .scale = {1.5, 0.7, 1.1}},
                              Line({-1, 0, 0}, {1, 0, 0}, 1));
         }},
        {"twist",
         [] {
             return Twist(40, Line({0.5, -1.5, 0}, {-0.3, 1.5, 0.4}, 0.9));
         }},
        {"taper",
         [] {
             return Taper(-1, 1.5, 1.4, 0.6, Cone({0.3, -2, 0}, {0, 2, 0.2}, 1.2, 0.8));
         }},
        {"bend",
         [] {
             return Bend(20, Line({0, -1, 0}, {0, 2, 0}, 1));
         }},
        {"bend_negative",
         [] {
             return Bend(-25, Point({0.3, 1, 0}, 1.4));
         }},
        {"controlled",
         [] {
             return Controlled({{0, 1}, {1, 2}}, Point({-1, 0, 0}, 1.4), Point({0, 0.2, 0}, 1.4),
                               Point({1, 0, 0}, 1.4));
         }},
    };
}

// Every case again, compiled: the compiled field (capsule terms, folded transforms, subtrees
// over compiled groups) must meet the same properties as the tree. Plus blends large enough
// to become compiled groups, alone and below a union.
std::vector<std::unique_ptr<Node>> TwelvePoints() {
    std::vector<std::unique_ptr<Node>> points;
    for (int i = 0; i < 12; ++i) points.push_back(Point({0.4 * i - 2, 0.3 * (i % 3), 0}, 1.1));
    return points;
}
std::vector<NodeCase> CompiledCases() {
    std::vector<NodeCase> cases = Cases();
    cases.push_back({"large_blend", [] { return std::make_unique<SumBlend>(TwelvePoints()); }});
    cases.push_back({"union_of_large_blend", [] {
                         return Union(std::make_unique<SumBlend>(TwelvePoints()),
                                      Line({0, -1, 0}, {0, 1.5, 0.5}, 0.9));
                     }});
    for (NodeCase& c : cases) c.compiled = true;
    return cases;
}

class AnyNode : public ::testing::TestWithParam<NodeCase> {
  protected:
    void SetUp() override {
        tree = GetParam().build();
        if (GetParam().compiled) compiled = std::make_unique<CompiledSum>(*tree, 0.5);
        box = model().SupportBox();
    }
    const Node& model() const { return compiled ? *compiled : *tree; }
    std::unique_ptr<Node> tree;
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

// Over the points within ρ of a segment (the tube a warp's image of a segment lies in): the
// value within the range, |∇F| and |ΔF|/|Δp| within the bound, at random points of the tube.
TEST_P(AnyNode, TubeBoundsHoldNearTheSegment) {
    const uint64_t seed = 607;
    test::Rng rng(seed);
    for (int trial = 0; trial < 300; ++trial) {
        const Vec3 a = rng.InBox(box.Expanded(0.5));
        const Vec3 b = a + rng.Uniform(0.01, 2.0) * rng.UnitVector();
        const double radius = rng.Uniform(0, 0.6);
        const RegionBound bound = model().BoundNear(a, b, radius);
        const auto inTube = [&] {
            return a + rng.Uniform(0, 1) * (b - a) + rng.InBall(Vec3(0), radius);
        };
        for (int i = 0; i < 60; ++i) {
            const Vec3 x = inTube(), y = inTube();
            const FieldSample s = model().Sample(x);
            ASSERT_TRUE(bound.value.lo - 1e-12 <= s.value && s.value <= bound.value.hi + 1e-12)
                << "seed " << seed << " trial " << trial << " value " << s.value << " bound "
                << bound.value;
            ASSERT_LE(glm::length(s.gradient), bound.lipschitz * (1 + 1e-9) + 1e-12)
                << "seed " << seed << " trial " << trial;
            ASSERT_LE(std::abs(s.value - model().Value(y)),
                      bound.lipschitz * glm::length(x - y) * (1 + 1e-9) + 1e-12)
                << "seed " << seed << " trial " << trial;
        }
    }
}

// The same under warps that stretch tubes far more than 1 (a fast twist far from its axis, a
// tight bend): the tube's image is the tube about the chord widened by the stretch.
TEST(WarpNode, TubeBoundsHoldWhereTheWarpStretches) {
    const std::unique_ptr<Node> warps[] = {
        Twist(120, Line({2.2, -1.5, 0}, {1.8, 1.5, 0.4}, 0.9)),
        Bend(70, Line({0.2, -1, 0}, {0, 1.5, 0}, 0.8)),
        Taper(-1, 1, 2.5, 0.3, Line({0.9, -1, 0}, {0.6, 1, 0.2}, 0.7))};
    test::Rng rng(608);
    for (const auto& warp : warps) {
        const Box box = warp->SupportBox();
        for (int trial = 0; trial < 400; ++trial) {
            const Vec3 a = rng.InBox(box);
            const Vec3 b = a + rng.Uniform(0.01, 0.5) * rng.UnitVector();
            const double radius = rng.Uniform(0.05, 0.4);
            const RegionBound bound = warp->BoundNear(a, b, radius);
            for (int i = 0; i < 60; ++i) {
                const Vec3 x = a + rng.Uniform(0, 1) * (b - a) + rng.InBall(Vec3(0), radius);
                const FieldSample s = warp->Sample(x);
                ASSERT_TRUE(bound.value.lo - 1e-12 <= s.value && s.value <= bound.value.hi + 1e-12)
                    << warp->Kind() << " trial " << trial << " value " << s.value << " bound "
                    << bound.value;
                ASSERT_LE(glm::length(s.gradient), bound.lipschitz * (1 + 1e-9) + 1e-12)
                    << warp->Kind() << " trial " << trial;
            }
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
        const auto weights = Eq3Weights(model(), p);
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
    const auto blend = Blend(Point({-1, 0, 0}, 2), Point({1, 0, 0}, 3));
    const Vec3 p(0.2, 0.5, -0.3);
    const double f1 = soft.Value(glm::length(p - Vec3(-1, 0, 0)), 2);
    const double f2 = soft.Value(glm::length(p - Vec3(1, 0, 0)), 3);
    EXPECT_NEAR(blend->Value(p), f1 + f2, 1e-15);
    // eq. 3 (corrected): w_i = c_i f_i / Σ c_j f_j.
    const auto w = Eq3Weights(*blend, p);
    ASSERT_EQ(w.size(), 2u);
    EXPECT_NEAR(w[0].weight, f1 / (f1 + f2), 1e-15);
    EXPECT_NEAR(w[1].weight, f2 / (f1 + f2), 1e-15);
}

TEST(SumBlend, EqualPointsShareTheMidpointEqually) {  // Figure 2's blend
    const auto blend = Blend(Point({-0.6, 0, 0}, 2), Point({0.6, 0, 0}, 2));
    const auto w = Eq3Weights(*blend, Vec3(0, 0.3, -0.2));
    ASSERT_EQ(w.size(), 2u);
    EXPECT_NEAR(w[0].weight, 0.5, 1e-15);
    EXPECT_NEAR(w[1].weight, 0.5, 1e-15);
}

TEST(Primitive, LoneSurfaceAtHalfTheSupportRadius) {
    const Model m(Line({0, 0, 0}, {0, 3, 0}, 2));
    EXPECT_NEAR(m.model->Value({1, 1.5, 0}), 0.5, 1e-15);
    EXPECT_NEAR(m.model->Value({0, 4, 0}), 0.5, 1e-15);
    EXPECT_NEAR(m.primitives[0]->SurfaceDistance(0.5, 2), 1.0, 1e-12);
}

// Far from a steep cone's thin end its field is as steep as a ball of the radii there: the
// bounds over a region use the support radii of the parameters t it projects to, not the
// thinnest end's everywhere (which made segment tracing take ~10^5 steps a ray).
TEST(ConePrimitive, BoundsFarFromTheThinEndUseTheRadiiThere) {
    const double rFat = 5.0, rThin = 0.007, length = 0.14;
    const auto cone = Cone({0, 0, 0}, {length, 0, 0}, rFat, rThin);
    const Primitive& p = *cone->AsPrimitive();
    const Kernel& k = p.GetKernel();
    const double slopeR = (rFat - rThin) / length;
    // Behind the fat end (t clamped to 0, R = 5 for every point of the segment).
    const RegionBound behind = p.BoundAlong({-3, -1, 0.5}, {-3, 1, -0.5});
    EXPECT_LE(behind.lipschitz, k.Lipschitz(rFat) + k.UnitRadiusSensitivity() / rFat * slopeR);
    EXPECT_LT(behind.lipschitz, 0.01 * k.Lipschitz(rThin));
    // The radii along a segment are R(t) between its ends' parameters, widened by a margin.
    const Interval mid = p.GetSkeleton().SupportRadiiNear({0.035, 1, 0}, {0.07, -1, 0}, 0).range;
    EXPECT_NEAR(mid.lo, rFat + (rThin - rFat) * 0.5, 1e-12);
    EXPECT_NEAR(mid.hi, rFat + (rThin - rFat) * 0.25, 1e-12);
    const Interval wide = p.GetSkeleton().SupportRadiiNear({0.035, 1, 0}, {0.07, -1, 0}, 1).range;
    EXPECT_NEAR(wide.lo, rThin, 1e-12);
    EXPECT_NEAR(wide.hi, rFat, 1e-12);
    // And the bound still holds there: sampled gradients within it.
    test::Rng rng(11);
    for (int i = 0; i < 2000; ++i) {
        const Vec3 a = rng.InBox(Box{{-6, -6, -6}, {6, 6, 6}});
        const Vec3 b = a + rng.Uniform(0.001, 1.0) * rng.UnitVector();
        const RegionBound bound = p.BoundAlong(a, b);
        for (int j = 0; j <= 10; ++j) {
            const FieldSample f = p.Sample(a + (j / 10.0) * (b - a));
            ASSERT_LE(glm::length(f.gradient), bound.lipschitz * (1 + 1e-9) + 1e-12) << i;
            ASSERT_TRUE(bound.value.lo - 1e-12 <= f.value && f.value <= bound.value.hi + 1e-12);
        }
    }
    // A segment across the axis inside the slab: R is the same all along it, but ∇R is not 0
    // there, so the bound of |∇f| keeps the radius term.
    for (double x : {0.02, 0.07, 0.12}) {
        const Vec3 a(x, -3, 0.4), b(x, 3, 0.4);
        const RegionBound bound = p.BoundAlong(a, b);
        for (int j = 0; j <= 600; ++j) {
            const FieldSample f = p.Sample(a + (j / 600.0) * (b - a));
            ASSERT_LE(glm::length(f.gradient), bound.lipschitz * (1 + 1e-9) + 1e-12)
                << "x " << x << " j " << j;
        }
    }
}

TEST(ConePrimitive, FieldUsesTheLocalRadius) {
    const auto cone = Cone({0, 0, 0}, {0, 2, 0}, 2, 1);
    // At t = 0.5, R = 1.5: the surface is at r = 0.75.
    EXPECT_NEAR(cone->Value({0.75, 1, 0}), 0.5, 1e-15);
    EXPECT_NEAR(cone->Value({0, 2.5, 0}), 0.5, 1e-15);  // the R = 1 end ball
    EXPECT_NEAR(cone->Value({0, -1, 0}), 0.5, 1e-15);   // the R = 2 end ball
}

TEST(RicciBlend, ExponentOneIsTheSumAndLargeTendsToMax) {
    const auto one = Ricci(1, Point({-0.5, 0, 0}, 2), Point({0.5, 0, 0}, 2));
    const auto big = Ricci(200, Point({-0.5, 0, 0}, 2), Point({0.5, 0, 0}, 2));
    const Vec3 p(0.3, 0.2, 0);
    const double f1 = soft.Value(glm::length(p - Vec3(-0.5, 0, 0)), 2);
    const double f2 = soft.Value(glm::length(p - Vec3(0.5, 0, 0)), 2);
    EXPECT_NEAR(one->Value(p), f1 + f2, 1e-14);
    EXPECT_NEAR(big->Value(p), std::max(f1, f2), 1e-2);
    EXPECT_GE(big->Value(p), std::max(f1, f2));
}

TEST(CsgNode, MaxMinAndDifference) {
    const auto a = [] { return Point({-0.5, 0, 0}, 2); };
    const auto b = [] { return Point({0.5, 0, 0}, 1.5); };
    const auto u = Union(a(), b()), i = Intersection(a(), b()), d = Difference(a(), b());
    for (const Vec3 p : {Vec3(0.1, 0.2, 0), Vec3(-1, 0.3, 0.2), Vec3(0.9, -0.2, 0)}) {
        const double f1 = soft.Value(glm::length(p - Vec3(-0.5, 0, 0)), 2);
        const double f2 = soft.Value(glm::length(p - Vec3(0.5, 0, 0)), 1.5);
        EXPECT_NEAR(u->Value(p), std::max(f1, f2), 1e-15);
        EXPECT_NEAR(i->Value(p), std::min(f1, f2), 1e-15);
        EXPECT_NEAR(d->Value(p), std::min(f1, 1 - f2), 1e-15);
    }
}

TEST(TransformNode, MovesScalesAndRotatesExactly) {
    const auto moved = Transform({.translate = {1, 2, 3}, .scale = Vec3(2)}, Point({0, 0, 0}, 1));
    const Vec3 p(1.4, 2.5, 2.9);
    EXPECT_NEAR(moved->Value(p), soft.Value(glm::length(p - Vec3(1, 2, 3)), 2), 1e-15);
    const auto rotated =
        Transform({.axis = {0, 0, 1}, .degrees = 90}, Line({0, 0, 0}, {2, 0, 0}, 1));
    const auto expected = Line({0, 0, 0}, {0, 2, 0}, 1);
    for (const Vec3 q : {Vec3(0.3, 1.0, 0.2), Vec3(-0.4, 2.2, 0.1)})
        EXPECT_NEAR(rotated->Value(q), expected->Value(q), 1e-14);
}

TEST(WarpNode, IdentityWarpsLeaveTheFieldAlone) {
    const auto line = [] { return Line({0.3, -1, 0}, {-0.2, 1, 0.5}, 1); };
    const auto plain = line(), twist = Twist(0, line()), taper = Taper(-1, 1, 1, 1, line());
    for (const Vec3 p : {Vec3(0.1, 0.2, 0.3), Vec3(-0.5, 0.7, 0.1)}) {
        EXPECT_NEAR(twist->Value(p), plain->Value(p), 1e-15);
        EXPECT_NEAR(taper->Value(p), plain->Value(p), 1e-15);
    }
}

TEST(WarpNode, TwistOfAnAxialLineIsTheLine) {
    const auto plain = Line({0, -1, 0}, {0, 1, 0}, 1);
    const auto twist = Twist(90, Line({0, -1, 0}, {0, 1, 0}, 1));
    for (const Vec3 p : {Vec3(0.3, 0.2, 0.1), Vec3(-0.2, 0.9, 0.4)})
        EXPECT_NEAR(twist->Value(p), plain->Value(p), 1e-15);
}

TEST(WarpNode, TaperScalesCrossSections) {
    // A line along y tapered by s: the cross-section at y has surface radius 0.5·s(y).
    const auto s = Taper(0, 2, 1, 0.5, Line({0, -3, 0}, {0, 3, 0}, 1));
    EXPECT_NEAR(s->Value({0.375, 1, 0}), 0.5, 1e-15);  // s(1) = 0.75
    EXPECT_NEAR(s->Value({0, 2, 0.25}), 0.5, 1e-15);   // s(2) = 0.5, and constant beyond
    EXPECT_NEAR(s->Value({0.25, 2.5, 0}), 0.5, 1e-15);
}

TEST(WarpNode, BendOfALineIsAnArcOfATorus) {
    // A line along y bent with curvature k lies on the circle of radius 1/k around (1/k, 0).
    const double k = 20 * Pi / 180;
    const auto bent = Bend(20, Line({0, 0, 0}, {0, 4, 0}, 1));
    for (double theta : {0.1, 0.4, 0.7}) {
        for (double rho : {1 / k - 0.3, 1 / k + 0.2}) {
            const Vec3 p(1 / k - rho * std::cos(theta), rho * std::sin(theta), 0.1);
            const double r = std::hypot(rho - 1 / k, 0.1);
            EXPECT_NEAR(bent->Value(p), soft.Value(r, 1), 1e-12) << theta << " " << rho;
        }
    }
}

// The warps the Warp tests sample: a twist, a taper with both kinks inside the sampled box, and
// a bend each way.
struct SampledWarps {
    const TwistWarp twist{50 * Pi / 180};
    const TaperWarp taper{-0.5, 1, 1.4, 0.5};
    const BendWarp bend{40 * Pi / 180}, bendBack{-30 * Pi / 180};
    const Warp* all[4] = {&twist, &taper, &bend, &bendBack};  // point into this object
    SampledWarps() = default;
    SampledWarps(const SampledWarps&) = delete;
    SampledWarps& operator=(const SampledWarps&) = delete;
};

// A warp's inverse along a segment stays within ChordDeviation δ of the chord between its ends'
// images, at equal parameters — within 4δ·u(1 - u) at parameter u: dense sampling over random
// segments, including tapers across their kinks and bends near their centre line.
TEST(Warp, InverseStaysWithinTheChordDeviation) {
    const SampledWarps sampled;
    test::Rng rng(71);
    for (const Warp* w : sampled.all) {
        int bounded = 0;
        for (int trial = 0; trial < 2000; ++trial) {
            const Vec3 a = rng.InBox(Box{Vec3(-2), Vec3(2)});
            const Vec3 b = a + rng.Uniform(0.01, 2.0) * rng.UnitVector();
            const double deviation = w->ChordDeviation(a, b);
            if (!std::isfinite(deviation)) continue;
            ++bounded;
            const Vec3 la = w->Inverse(a), lb = w->Inverse(b);
            for (int k = 0; k <= 200; ++k) {
                const double t = k / 200.0;
                const double off = glm::length(w->Inverse(a + t * (b - a)) - (la + t * (lb - la)));
                ASSERT_LE(off, 4 * deviation * t * (1 - t) * (1 + 1e-9) + 1e-12)
                    << w->Kind() << " trial " << trial << " a " << a << " b " << b << " t " << t;
            }
        }
        EXPECT_GT(bounded, 1000) << w->Kind();
    }
    // Linear along a segment: a taper beyond its range, a twist of rate 0, a level segment under
    // a twist or a taper (one rotation, one scale all along), one along a bend's axis.
    EXPECT_EQ(sampled.taper.ChordDeviation({0.3, 1.2, 0}, {0.5, 3, 1}), 0);
    EXPECT_EQ(TwistWarp(0).ChordDeviation({0.3, -1, 0}, {1, 2, 0.5}), 0);
    EXPECT_EQ(sampled.twist.ChordDeviation({0.3, 0.4, -1}, {1.5, 0.4, 2}), 0);
    EXPECT_EQ(sampled.taper.ChordDeviation({0.3, 0.4, -1}, {1.5, 0.4, 2}), 0);
    EXPECT_EQ(sampled.bend.ChordDeviation({0.3, 0.4, -1}, {0.3, 0.4, 2}), 0);
}

// How fast W⁻¹ carries a point moving along a segment: |J_{W⁻¹}(p) u| ≤ InverseStretchAlong at
// every sampled p, and that is no more than the stretch over the segment's ball.
TEST(Warp, InverseStretchAlongBoundsTheJacobianAlongTheSegment) {
    const SampledWarps sampled;
    test::Rng rng(72);
    for (const Warp* w : sampled.all) {
        for (int trial = 0; trial < 2000; ++trial) {
            const Vec3 a = rng.InBox(Box{Vec3(-2), Vec3(2)});
            const Vec3 b = a + rng.Uniform(0.01, 2.0) * rng.UnitVector();
            const Vec3 u = glm::normalize(b - a);
            const double along = w->InverseStretchAlong(a, b);
            ASSERT_LE(along, w->InverseStretchBound(Ball::Bounding(a, b)) * (1 + 1e-12))
                << w->Kind() << " trial " << trial;
            for (int k = 0; k <= 50; ++k) {
                const Vec3 p = a + (k / 50.0) * (b - a);
                ASSERT_LE(glm::length(w->InverseJacobian(p) * u), along * (1 + 1e-12))
                    << w->Kind() << " trial " << trial << " a " << a << " b " << b;
            }
        }
    }
    // Across a twist's axis the bound stays near 1, far below the ball's stretch at that range.
    EXPECT_LT(sampled.twist.InverseStretchAlong({-2, 0.1, 0}, {2, 0.1, 0}), 1.0 + 1e-12);
}

// The box of a warped capsule holds every point whose inverse image is in the capsule (dense
// sampling around it), and for a twist and a taper it is no wider than the box of the capsule's
// own box warped (the bend takes that one).
TEST(Warp, ForwardBoxOfCapsuleHoldsItsImage) {
    const SampledWarps sampled;
    test::Rng rng(73);
    for (const Warp* w : sampled.all) {
        for (int trial = 0; trial < 40; ++trial) {
            const Vec3 a = rng.InBox(Box{Vec3(-1.5), Vec3(1.5)});
            const Vec3 b = a + rng.Uniform(0.05, 1.5) * rng.UnitVector();  // a segment, not a point
            const double radius = rng.Uniform(0.2, 1);
            const Box box = w->ForwardBoxOfCapsule(a, b, radius);
            Box local;
            local.Extend(a);
            local.Extend(b);
            const Box loose = w->ForwardBox(local.Expanded(radius));
            for (int k = 0; k < 3; ++k) {
                ASSERT_GE(box.lo[k], loose.lo[k] - 1e-12) << w->Kind() << " trial " << trial;
                ASSERT_LE(box.hi[k], loose.hi[k] + 1e-12) << w->Kind() << " trial " << trial;
            }
            const Box around = box.Expanded(0.5);
            int inside = 0;
            for (int k = 0; k < 4000; ++k) {
                const Vec3 p = rng.InBox(around);
                const Vec3 q = w->Inverse(p);
                const double s = detail::ClosestSegmentParameter(q, a, b);
                if (glm::length(q - (a + s * (b - a))) >= radius) continue;
                ++inside;
                ASSERT_TRUE(box.Contains(p)) << w->Kind() << " trial " << trial << " p " << p;
            }
            EXPECT_GT(inside, 0) << w->Kind() << " trial " << trial;
        }
    }
}

// A bend's box of a box is the box of its image, an annular sector: it holds the images of
// dense samples of the box (the forward map written out here: θ = k y, ρ = 1/k - x,
// world = (1/k - ρ cos θ, ρ sin θ, z)) and exceeds them by no more than the sampling's spacing.
TEST(BendWarp, ForwardBoxIsTheBoxOfTheSector) {
    test::Rng rng(79);
    for (const double rate : {0.3, 0.7, -0.5}) {
        const BendWarp bend(rate);
        const double k = std::abs(rate), sign = rate < 0 ? -1 : 1;
        for (int trial = 0; trial < 30; ++trial) {
            // Boxes where every point is reached (ρ > 0, |θ| < π), some across θ = 0 or ±π/2.
            const Vec3 lo(sign * rng.Uniform(-2, 0.5 / k), rng.Uniform(-2.5, 2) / k,
                          rng.Uniform(-1, 1));
            const Vec3 size(rng.Uniform(0.05, 0.4 / k), rng.Uniform(0.1, 0.5) / k,
                            rng.Uniform(0.1, 1));
            Box local;
            local.Extend(lo);
            local.Extend(lo + Vec3(sign * size.x, size.y, size.z));
            if (!(std::abs(local.lo.y) * k < Pi && std::abs(local.hi.y) * k < Pi)) continue;
            const Box box = bend.ForwardBox(local);
            Box image;
            constexpr int N = 60;
            for (int i = 0; i <= N; ++i)
                for (int j = 0; j <= N; ++j)
                    for (int m = 0; m <= 1; ++m) {
                        const Vec3 q = local.lo + Vec3(i, j, m) / Vec3(N, N, 1) * local.Extent();
                        const double rho = 1 / k - sign * q.x, theta = k * q.y;
                        const Vec3 p(sign * (1 / k - rho * std::cos(theta)), rho * std::sin(theta),
                                     q.z);
                        image.Extend(p);
                        ASSERT_TRUE(box.Expanded(1e-9).Contains(p)) << "trial " << trial;
                    }
            // The samples' spacing along the outer arc bounds how far inside the true box the
            // sampled one can be.
            const double spacing = (1 / k + 2) * k * local.Extent().y / N + local.Extent().x / N;
            for (int c = 0; c < 3; ++c) {
                EXPECT_LE(image.lo[c] - box.lo[c], spacing) << "trial " << trial << " axis " << c;
                EXPECT_LE(box.hi[c] - image.hi[c], spacing) << "trial " << trial << " axis " << c;
            }
        }
    }
}

TEST(ControlledBlend, CompleteGraphSumsAndNoEdgesIsAUnion) {
    const auto sum = Controlled({{0, 1}}, Point({-0.5, 0, 0}, 2), Point({0.5, 0, 0}, 2));
    const auto uni = Controlled({}, Point({-0.5, 0, 0}, 2), Point({0.5, 0, 0}, 2));
    const Vec3 p(0.1, 0.3, 0);
    const double f1 = soft.Value(glm::length(p - Vec3(-0.5, 0, 0)), 2);
    const double f2 = soft.Value(glm::length(p - Vec3(0.5, 0, 0)), 2);
    EXPECT_NEAR(sum->Value(p), f1 + f2, 1e-15);
    EXPECT_NEAR(uni->Value(p), std::max(f1, f2), 1e-15);
}

TEST(ControlledBlend, ChainEndsDoNotBlendThroughTheMiddle) {
    // a–b–c: where a and c overlap far from b, F is the larger of them, not their sum.
    const auto chain = Controlled({{0, 1}, {1, 2}}, Point({-1, 0, 0}, 2), Point({0, 5, 0}, 2),
                                  Point({1, 0, 0}, 2));
    const Vec3 p(0.2, -0.5, 0);
    const double fa = soft.Value(glm::length(p - Vec3(-1, 0, 0)), 2);
    const double fc = soft.Value(glm::length(p - Vec3(1, 0, 0)), 2);
    EXPECT_NEAR(chain->Value(p), std::max(fa, fc), 1e-15);
}

TEST(AttributeWeights, DifferencePassesTheActiveChild) {
    const auto d =
        Difference(Point({0, 0, 0}, 2, {.name = "body"}), Point({1, 0, 0}, 1, {.name = "bite"}));
    const auto outer = Eq3Weights(*d, {-0.5, 0, 0});
    ASSERT_EQ(outer.size(), 1u);
    EXPECT_EQ(outer[0].primitive->Name(), "body");
    const auto cut = Eq3Weights(*d, {0.7, 0, 0});
    ASSERT_EQ(cut.size(), 1u);
    EXPECT_EQ(cut[0].primitive->Name(), "bite");
}

}  // namespace
}  // namespace blobtex
