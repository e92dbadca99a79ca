// The compiled field against the tree it was compiled from: value, gradient and every eq.-3
// weight agree to 1e-12 on random trees of every node type, and its segment bounds hold.
#include "blobtex/blobtree/compiled_field.h"

#include <gtest/gtest.h>

#include <sstream>

#include "blobtex/attrib/attribute.h"
#include "blobtex/io/scene.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

// A random BlobTree as scene YAML (flow style): every primitive, kernel and node type, and
// transforms that are rigid, uniformly scaled or not similarities at all.
class RandomTree {
  public:
    explicit RandomTree(uint64_t seed) : rng_(seed) {}

    std::string Model(int depth) { return "model: " + Node(depth, true) + "\n"; }

  private:
    std::string N(double lo, double hi) {
        std::ostringstream os;
        os.precision(17);
        os << rng_.Uniform(lo, hi);
        return os.str();
    }
    std::string V(double lo, double hi) {
        return "[" + N(lo, hi) + ", " + N(lo, hi) + ", " + N(lo, hi) + "]";
    }
    int Pick(int n) { return std::min(n - 1, static_cast<int>(rng_.Uniform(0, n))); }

    std::string Primitive() {
        const std::string kernels[] = {"soft", "soft", "cubic", "blinn"};
        const std::string common = ", kernel: " + kernels[Pick(4)] +
                                   ", strength: " + (Pick(5) == 0 ? "-0.6" : N(0.7, 1.6)) +
                                   ", color: " + V(0, 1) + "}}";
        switch (Pick(6)) {
            case 0:
            case 1:
                return "{point: {center: " + V(-1, 1) + ", radius: " + N(0.8, 1.6) + common;
            case 2:
                return "{line: {from: " + V(-1, 0) + ", to: " + V(0.1, 1) +
                       ", radius: " + N(0.8, 1.4) + common;
            case 3:
                return "{cone: {from: " + V(-1, 0) + ", to: " + V(0.1, 1) +
                       ", radius_from: " + N(0.8, 1.4) + ", radius_to: " + N(0.5, 1) + common;
            case 4:
                return "{circle: {center: " + V(-0.5, 0.5) + ", normal: " + V(0.2, 1) +
                       ", circle_radius: " + N(0.6, 1.2) + ", radius: " + N(0.5, 0.9) + common;
            default:
                return "{polyline: {points: [" + V(-1, -0.5) + ", " + V(-0.3, 0.3) + ", " +
                       V(0.5, 1) + "], radius: " + N(0.6, 1.1) + common;
        }
    }
    std::string Children(int depth, int count) {
        std::string out = "[";
        for (int i = 0; i < count; ++i) out += (i ? ", " : "") + Node(depth - 1, false);
        return out + "]";
    }
    std::string Node(int depth, bool root) {
        if (depth <= 0) return Primitive();
        const int n = 2 + Pick(3);
        switch (Pick(root ? 8 : 11)) {
            case 0:
            case 1:
                return "{blend: " + Children(depth, n) + "}";
            case 2:
                return "{ricci: {n: " + N(1, 4) + ", children: " + Children(depth, n) + "}}";
            case 3: {
                const std::string ops[] = {"union", "intersection", "difference"};
                const int op = Pick(3);
                return "{" + ops[op] + ": " + Children(depth, op == 2 ? 2 : n) + "}";
            }
            case 4:
            case 5: {
                const int scale = Pick(3);  // none, uniform, non-uniform
                return "{transform: {translate: " + V(-0.5, 0.5) + ", rotate: {axis: " + V(0.1, 1) +
                       ", degrees: " + N(-90, 90) + "}" +
                       (scale == 1 ? ", scale: " + N(0.6, 1.5) : "") +
                       (scale == 2 ? ", scale: " + V(0.6, 1.5) : "") +
                       ", child: " + Node(depth - 1, false) + "}}";
            }
            case 6: {
                const int w = Pick(3);
                const std::string warp =
                    w == 0   ? "twist: {rate: " + N(-40, 40)
                    : w == 1 ? "bend: {rate: " + N(10, 30)
                             : "taper: {from: -1, to: 1.5, scale_from: " + N(0.8, 1.3) +
                                   ", scale_to: " + N(0.5, 1.0);
                return "{" + warp + ", child: " + Node(depth - 1, false) + "}}";
            }
            case 7:
                return "{controlled: {edges: [[0, 1]], children: " + Children(depth, n) + "}}";
            case 10:  // a blend large enough to become a compiled group below a subtree
                return "{blend: " + Children(1, 8 + Pick(6)) + "}";
            default:
                return Primitive();
        }
    }

    test::Rng rng_;
};

double Tolerance(double x) { return 1e-12 * (1 + std::abs(x)); }

void ExpectSameSample(const FieldSample& a, const FieldSample& b, const std::string& where) {
    EXPECT_NEAR(a.value, b.value, Tolerance(b.value)) << where;
    const double g = glm::length(b.gradient);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.gradient[k], b.gradient[k], Tolerance(g)) << where;
}

TEST(CompiledField, AgreesWithTheTreeOnRandomTrees) {
    int weighted = 0, withGroups = 0;
    for (uint64_t seed = 1; seed <= 60; ++seed) {
        const std::string yaml = RandomTree(seed).Model(3);
        Scene scene;
        try {
            scene = ParseScene(yaml, "<random>", ".");
        } catch (const std::exception& e) {
            FAIL() << "seed " << seed << ": " << e.what() << "\n" << yaml;
        }
        const CompiledField field(*scene.model, scene.iso);
        withGroups += field.CompiledSubtreeCount() > 0;
        const Box box = scene.model->SupportBox().Expanded(0.2);
        test::Rng rng(seed * 7919);
        std::vector<PrimitiveWeight> weights;
        for (int trial = 0; trial < 300; ++trial) {
            const Vec3 p = rng.InBox(box);
            const std::string where =
                "seed " + std::to_string(seed) + " trial " + std::to_string(trial) + "\n" + yaml;
            ExpectSameSample(field.Sample(p), scene.model->Sample(p), where);
            EXPECT_NEAR(field.Value(p), scene.model->Value(p), Tolerance(field.Value(p))) << where;
            const FieldSample shaded = field.SampleWithShares(p, weights);
            ExpectSameSample(shaded, scene.model->Sample(p), where);
            const std::vector<PrimitiveWeight> expected = AttributeWeights(*scene.model, p);
            ASSERT_EQ(weights.size(), expected.size()) << where;
            for (const PrimitiveWeight& e : expected) {
                const auto it = std::find_if(weights.begin(), weights.end(), [&](const auto& w) {
                    return w.primitive == e.primitive;
                });
                ASSERT_NE(it, weights.end()) << where;
                EXPECT_NEAR(it->weight, e.weight, 1e-12) << where;
                for (int k = 0; k < 3; ++k)
                    EXPECT_NEAR(it->localPoint[k], e.localPoint[k], Tolerance(e.localPoint[k]))
                        << where;
            }
            weighted += !expected.empty();
        }
    }
    EXPECT_GT(weighted, 1500);  // the points do land where primitives contribute
    EXPECT_GE(withGroups, 5);   // subtrees over compiled groups were compared too
}

TEST(CompiledField, SegmentBoundsHoldOnRandomTrees) {
    for (uint64_t seed = 100; seed < 130; ++seed) {
        const std::string yaml = RandomTree(seed).Model(3);
        const Scene scene = ParseScene(yaml, "<random>", ".");
        const CompiledField field(*scene.model, scene.iso);
        std::vector<uint32_t> all(field.ItemCount());
        for (uint32_t i = 0; i < all.size(); ++i) all[i] = i;
        test::Rng rng(seed);
        const Box box = field.Bounds();
        for (int trial = 0; trial < 100; ++trial) {
            const Vec3 a = rng.InBox(box), b = a + 0.3 * rng.UnitVector();
            const RegionBound bound = field.BoundAlong(a, b, all);
            double previous = field.Value(a, all);
            for (int k = 1; k <= 64; ++k) {
                const Vec3 p = a + (k / 64.0) * (b - a);
                const double v = field.Value(p, all);
                EXPECT_GE(v, bound.value.lo - 1e-12) << "seed " << seed << "\n" << yaml;
                EXPECT_LE(v, bound.value.hi + 1e-12) << "seed " << seed << "\n" << yaml;
                EXPECT_LE(std::abs(v - previous), bound.lipschitz * glm::length(b - a) / 64 + 1e-12)
                    << "seed " << seed << "\n"
                    << yaml;
                previous = v;
            }
        }
    }
}

TEST(CompiledField, FoldsRigidAndUniformTransformsIntoCapsules) {
    const Scene scene = ParseScene(R"(model:
  blend:
    - point: {center: [0, 0, 0], radius: 1}
    - transform:
        translate: [1, 0, 0]
        rotate: {axis: [0, 0, 1], degrees: 30}
        scale: 2
        child: {line: {from: [0, 0, 0], to: [0, 1, 0], radius: 0.5}}
    - transform:
        scale: [1, 2, 1]
        child: {point: {center: [0, 0, 0], radius: 1}}
    - union:
        - point: {center: [3, 0, 0], radius: 1}
        - point: {center: [3, 1, 0], radius: 1}
)",
                                   "<test>", ".");
    const CompiledField field(*scene.model, scene.iso);
    ASSERT_EQ(field.ItemCount(), 4u);
    // Items are in spatial order: tell them by the node each stands for.
    int points = 0, scaledPoints = 0, lines = 0, subtrees = 0;
    uint32_t line = 0;
    for (uint32_t i = 0; i < field.ItemCount(); ++i) {
        const std::string kind = field.ItemNode(i).Kind();
        if (kind == "point" && field.Kind(i) == CompiledField::ItemKind::Capsule) ++points;
        if (kind == "point" && field.Kind(i) == CompiledField::ItemKind::Primitive)
            ++scaledPoints;  // [1, 2, 1] is not a similarity
        if (kind == "line" && field.Kind(i) == CompiledField::ItemKind::Capsule) ++lines, line = i;
        if (kind == "union" && field.Kind(i) == CompiledField::ItemKind::Subtree) ++subtrees;
    }
    EXPECT_EQ(points, 1);
    EXPECT_EQ(scaledPoints, 1);
    EXPECT_EQ(lines, 1);
    EXPECT_EQ(subtrees, 1);
    EXPECT_EQ(field.CapsuleCount(), 2u);
    // The line, scaled by 2: from (1, 0, 0), length 2 along (−sin 30°, cos 30°), radius 1.
    const CompiledField::CapsuleTerm& c = *field.Capsule(line);
    EXPECT_NEAR(c.a.x, 1, 1e-15);
    EXPECT_NEAR(c.ab.x, -1, 1e-12);
    EXPECT_NEAR(c.ab.y, std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(c.radius, 1, 1e-12);
    // The tree mode folds nothing.
    const CompiledField tree(*scene.model, scene.iso, FieldEvaluator::Tree);
    EXPECT_EQ(tree.ItemCount(), 4u);
    EXPECT_EQ(tree.CapsuleCount(), 0u);
}

TEST(CompiledField, SubtreesOverLargeBlendsEvaluateOnlyNearbyTerms) {
    // union(blend of 40 points, blend of 40 points): the union stays a node, its blends become
    // compiled groups. Same field and weights as the tree, and a point evaluates the few
    // terms near it, not all 80.
    std::string yaml = "model:\n  union:\n";
    for (int b = 0; b < 2; ++b) {
        yaml += "    - blend:\n";
        for (int i = 0; i < 40; ++i)
            yaml += "        - point: {center: [" + std::to_string(0.5 * i) + ", " +
                    std::to_string(2.0 * b) + ", 0], radius: 1}\n";
    }
    const Scene scene = ParseScene(yaml, "<test>", ".");
    const CompiledField field(*scene.model, scene.iso);
    ASSERT_EQ(field.ItemCount(), 1u);
    EXPECT_EQ(field.CompiledSubtreeCount(), 1u);
    EXPECT_EQ(field.ItemNode(0).Kind(), "union");
    test::Rng rng(11);
    std::vector<PrimitiveWeight> weights;
    uint64_t compiledEvaluations = 0, treeEvaluations = 0;
    for (int trial = 0; trial < 500; ++trial) {
        const Vec3 p = rng.InBox(field.Bounds());
        const uint64_t before = ThreadEvaluationCounters().fields;
        const FieldSample c = field.SampleWithShares(p, weights);
        const uint64_t between = ThreadEvaluationCounters().fields;
        const FieldSample t = scene.model->Sample(p);
        const auto expected = AttributeWeights(*scene.model, p);
        treeEvaluations += ThreadEvaluationCounters().fields - between;
        compiledEvaluations += between - before;
        ExpectSameSample(c, t, "trial " + std::to_string(trial));
        ASSERT_EQ(weights.size(), expected.size());
        for (const PrimitiveWeight& e : expected) {
            const auto it = std::find_if(weights.begin(), weights.end(),
                                         [&](const auto& w) { return w.primitive == e.primitive; });
            ASSERT_NE(it, weights.end());
            EXPECT_NEAR(it->weight, e.weight, 1e-12);
        }
        // Bounds over a ball and along a segment hold.
        const Ball ball{p, 0.3};
        const RegionBound b = field.ItemNode(0).Bound(ball);
        for (int k = 0; k < 10; ++k) {
            const double v = scene.model->Value(rng.InBall(p, 0.3));
            EXPECT_GE(v, b.value.lo - 1e-12);
            EXPECT_LE(v, b.value.hi + 1e-12);
        }
    }
    EXPECT_LT(compiledEvaluations * 4, treeEvaluations);
}

TEST(CompiledField, LargeBlendsDeepBelowSmallOnesAreCompiledToo) {
    // union(blend(union(blend of 20 points), point), point): the outer blend has two terms,
    // too few to group, but the 20-point blend two levels down is still compiled.
    std::string yaml = "model:\n  union:\n    - blend:\n        - union:\n            - blend:\n";
    for (int i = 0; i < 20; ++i)
        yaml += "                - point: {center: [" + std::to_string(0.5 * i) +
                ", 0, 0], radius: 1}\n";
    yaml += "            - point: {center: [0, 3, 0], radius: 1}\n";
    yaml += "        - point: {center: [0, -3, 0], radius: 1}\n";
    yaml += "    - point: {center: [5, 5, 0], radius: 1}\n";
    const Scene scene = ParseScene(yaml, "<test>", ".");
    const CompiledField field(*scene.model, scene.iso);
    EXPECT_EQ(field.CompiledSubtreeCount(), 1u);
    test::Rng rng(5);
    uint64_t compiledEvaluations = 0, treeEvaluations = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const Vec3 p = rng.InBox(field.Bounds());
        const uint64_t before = ThreadEvaluationCounters().fields;
        const FieldSample c = field.Sample(p);
        const uint64_t between = ThreadEvaluationCounters().fields;
        ExpectSameSample(c, scene.model->Sample(p), "trial " + std::to_string(trial));
        compiledEvaluations += between - before;
        treeEvaluations += ThreadEvaluationCounters().fields - between;
    }
    EXPECT_LT(compiledEvaluations * 2, treeEvaluations);
}

}  // namespace
}  // namespace blobtex
