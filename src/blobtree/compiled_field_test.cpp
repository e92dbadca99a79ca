// The compiled field against the tree it was compiled from: value, gradient and every eq.-3
// weight agree to 1e-12 on random trees of every node type, and its segment bounds hold.
#include "blobtex/blobtree/compiled_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>

#include "testutil/testutil.h"
#include "testutil/trees.h"

namespace blobtex {
namespace {

using namespace test;  // the tree builders

// A random BlobTree: every primitive, kernel and node type, and transforms that are rigid,
// uniformly scaled or not similarities at all.
class RandomTree {
  public:
    explicit RandomTree(uint64_t seed) : rng_(seed) {}

    Model Make(int depth) { return Model(MakeNode(depth, true)); }

  private:
    double N(double lo, double hi) { return rng_.Uniform(lo, hi); }
    Vec3 V(double lo, double hi) { return {N(lo, hi), N(lo, hi), N(lo, hi)}; }
    int Pick(int n) { return std::min(n - 1, static_cast<int>(rng_.Uniform(0, n))); }

    std::unique_ptr<Node> MakePrimitive() {
        const std::string kernels[] = {"soft", "soft", "cubic", "blinn"};
        Look look{.kernel = kernels[Pick(4)]};
        look.strength = Pick(5) == 0 ? -0.6 : N(0.7, 1.6);
        look.color = V(0, 1);
        switch (Pick(6)) {
            case 0:
            case 1:
                return Point(V(-1, 1), N(0.8, 1.6), look);
            case 2:
                return Line(V(-1, 0), V(0.1, 1), N(0.8, 1.4), look);
            case 3:
                return Cone(V(-1, 0), V(0.1, 1), N(0.8, 1.4), N(0.5, 1), look);
            case 4:
                return Circle(V(-0.5, 0.5), V(0.2, 1), N(0.6, 1.2), N(0.5, 0.9), look);
            default:
                return Polyline({V(-1, -0.5), V(-0.3, 0.3), V(0.5, 1)}, N(0.6, 1.1), look);
        }
    }
    std::vector<std::unique_ptr<Node>> MakeChildren(int depth, int count) {
        std::vector<std::unique_ptr<Node>> out;
        for (int i = 0; i < count; ++i) out.push_back(MakeNode(depth - 1, false));
        return out;
    }
    std::unique_ptr<Node> MakeNode(int depth, bool root) {
        if (depth <= 0) return MakePrimitive();
        const int n = 2 + Pick(3);
        switch (Pick(root ? 8 : 11)) {
            case 0:
            case 1:
                return std::make_unique<SumBlend>(MakeChildren(depth, n));
            case 2:
                return std::make_unique<RicciBlend>(N(1, 4), MakeChildren(depth, n));
            case 3: {
                const CsgOp ops[] = {CsgOp::Union, CsgOp::Intersection, CsgOp::Difference};
                const int op = Pick(3);
                return std::make_unique<CsgNode>(ops[op], MakeChildren(depth, op == 2 ? 2 : n));
            }
            case 4:
            case 5: {
                Placement m{.translate = V(-0.5, 0.5), .axis = V(0.1, 1), .degrees = N(-90, 90)};
                const int scale = Pick(3);  // none, uniform, non-uniform
                if (scale == 1) m.scale = Vec3(N(0.6, 1.5));
                if (scale == 2) m.scale = V(0.6, 1.5);
                return Transform(m, MakeNode(depth - 1, false));
            }
            case 6: {
                const int w = Pick(3);
                if (w == 0) return Twist(N(-40, 40), MakeNode(depth - 1, false));
                if (w == 1) return Bend(N(10, 30), MakeNode(depth - 1, false));
                const double scaleFrom = N(0.8, 1.3), scaleTo = N(0.5, 1.0);
                return Taper(-1, 1.5, scaleFrom, scaleTo, MakeNode(depth - 1, false));
            }
            case 7:
                return std::make_unique<ControlledBlend>(
                    MakeChildren(depth, n), std::vector<std::pair<size_t, size_t>>{{0, 1}});
            case 10:  // a blend large enough to become a compiled group below a subtree
                return std::make_unique<SumBlend>(MakeChildren(1, 8 + Pick(6)));
            default:
                return MakePrimitive();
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
        const Model scene = RandomTree(seed).Make(3);
        const std::string tree = Outline(*scene.model);
        const CompiledField field(*scene.model, scene.iso);
        withGroups += field.CompiledSubtreeCount() > 0;
        const Box box = scene.model->SupportBox().Expanded(0.2);
        test::Rng rng(seed * 7919);
        std::vector<PrimitiveWeight> weights;
        for (int trial = 0; trial < 300; ++trial) {
            const Vec3 p = rng.InBox(box);
            const std::string where =
                "seed " + std::to_string(seed) + " trial " + std::to_string(trial) + ": " + tree;
            ExpectSameSample(field.Sample(p), scene.model->Sample(p), where);
            EXPECT_NEAR(field.Value(p), scene.model->Value(p), Tolerance(field.Value(p))) << where;
            const FieldSample shaded = field.SampleWithShares(p, weights);
            ExpectSameSample(shaded, scene.model->Sample(p), where);
            const std::vector<PrimitiveWeight> expected = Eq3Weights(*scene.model, p);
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

// The batched evaluation (array queries) against the tree point by point: on random trees of
// every node type (small models, all items over every batch), on a model of many points (each
// batch's own items, or point by point where a batch is spread out), over batch ends and
// partial batches, and at points far outside every support (no overflow into NaN).
TEST(CompiledField, BatchedValuesAgreeWithTheTree) {
    const auto check = [](const Model& scene, const std::vector<Vec3>& points,
                          const std::string& what) {
        const CompiledField field(*scene.model, scene.iso);
        std::vector<double> xyz;
        for (const Vec3& p : points) xyz.insert(xyz.end(), {p.x, p.y, p.z});
        std::vector<double> out(points.size(), -1);
        field.Values(xyz.data(), points.size(), out.data());
        for (size_t i = 0; i < points.size(); ++i) {
            const double expected = scene.model->Value(points[i]);
            ASSERT_NEAR(out[i], expected, Tolerance(expected)) << what << " point " << i;
        }
    };
    for (uint64_t seed = 1; seed <= 40; ++seed) {
        const Model scene = RandomTree(seed).Make(3);
        const Box box = scene.model->SupportBox().Expanded(0.2);
        test::Rng rng(seed * 31);
        std::vector<Vec3> points(300 + seed);  // a partial last batch
        for (Vec3& p : points) p = rng.InBox(box);
        points[7] = Vec3(1e150, -1e150, 3);  // s overflows to infinity far away
        check(scene, points, "seed " + std::to_string(seed) + ": " + Outline(*scene.model));
    }
    // 2 000 points on a grid: batches of neighbours meet a few items each; shuffled, they are
    // spread over many and fall back to the points' own look-ups.
    std::vector<std::unique_ptr<Node>> blobs;
    test::Rng rng(5);
    for (int i = 0; i < 2000; ++i) blobs.push_back(Point(rng.InBox(Box{Vec3(-4), Vec3(4)}), 0.5));
    const Model many(std::make_unique<SumBlend>(std::move(blobs)));
    std::vector<Vec3> grid;
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j)
            for (int k = 0; k < 4; ++k)
                grid.push_back(Vec3(-0.2 + 0.01 * i, -0.2 + 0.01 * j, 0.01 * k));
    check(many, grid, "grid");
    std::vector<Vec3> spread;
    for (int i = 0; i < 700; ++i) spread.push_back(rng.InBox(Box{Vec3(-4), Vec3(4)}));
    check(many, spread, "spread");
}

TEST(CompiledField, SegmentBoundsHoldOnRandomTrees) {
    for (uint64_t seed = 100; seed < 130; ++seed) {
        const Model scene = RandomTree(seed).Make(3);
        const std::string tree = Outline(*scene.model);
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
                EXPECT_GE(v, bound.value.lo - 1e-12) << "seed " << seed << ": " << tree;
                EXPECT_LE(v, bound.value.hi + 1e-12) << "seed " << seed << ": " << tree;
                EXPECT_LE(std::abs(v - previous), bound.lipschitz * glm::length(b - a) / 64 + 1e-12)
                    << "seed " << seed << ": " << tree;
                previous = v;
            }
        }
    }
}

TEST(CompiledField, FoldsSimilaritiesIntoCapsulesAndKeepsOtherMapsBeside) {
    const Model scene(Blend(
        Point({0, 0, 0}, 1),
        Transform({.translate = {1, 0, 0}, .axis = {0, 0, 1}, .degrees = 30, .scale = Vec3(2)},
                  Line({0, 0, 0}, {0, 1, 0}, 0.5)),
        Transform({.scale = {1, 2, 1}}, Point({0, 0, 0}, 1)),
        Union(Point({3, 0, 0}, 1), Point({3, 1, 0}, 1))));
    const CompiledField field(*scene.model, scene.iso);
    ASSERT_EQ(field.ItemCount(), 4u);
    // Items are in spatial order: tell them by the node each stands for.
    int points = 0, scaledPoints = 0, lines = 0, subtrees = 0;
    uint32_t line = 0;
    for (uint32_t i = 0; i < field.ItemCount(); ++i) {
        const std::string kind = field.ItemNode(i).Kind();
        if (kind == "point" && field.Kind(i) == CompiledField::ItemKind::Capsule) ++points;
        if (kind == "point" && field.Kind(i) == CompiledField::ItemKind::AffineCapsule)
            ++scaledPoints;  // [1, 2, 1] is not a similarity: the term stays in its own space
        if (kind == "line" && field.Kind(i) == CompiledField::ItemKind::Capsule) ++lines, line = i;
        if (kind == "union" && field.Kind(i) == CompiledField::ItemKind::Subtree) ++subtrees;
    }
    EXPECT_EQ(points, 1);
    EXPECT_EQ(scaledPoints, 1);
    EXPECT_EQ(lines, 1);
    EXPECT_EQ(subtrees, 1);
    EXPECT_EQ(field.CapsuleCount(), 3u);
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

TEST(CompiledField, OpensWarpsIntoItemsSeenThroughThem) {
    // A twist of a blend (under a transform) opens into its terms: the point and the line as
    // warped capsules, the non-uniformly scaled point as a primitive seen through the twist; a
    // twist below the twist stays a term of its own.
    const Model scene(Blend(
        Point({3, 0, 0}, 1),
        Transform({.translate = {0, 1, 0}},
                  Twist(50, Blend(Point({0.6, 0, 0}, 1), Line({0.4, -1, 0}, {0.4, 1, 0.3}, 0.8),
                                  Transform({.scale = {1, 2, 1}}, Point({-0.5, 0, 0}, 0.7))))),
        Twist(30, Twist(30, Point({0.5, -2, 0}, 1)))));
    const CompiledField field(*scene.model, scene.iso);
    int capsules = 0, warped = 0, primitives = 0, twists = 0;
    for (uint32_t i = 0; i < field.ItemCount(); ++i) {
        capsules += field.Kind(i) == CompiledField::ItemKind::Capsule;
        warped += field.Kind(i) == CompiledField::ItemKind::WarpedCapsule;
        primitives += field.Kind(i) == CompiledField::ItemKind::Primitive;
        twists += field.Kind(i) == CompiledField::ItemKind::Subtree &&
                  field.ItemNode(i).Kind() == "twist";
    }
    EXPECT_EQ(capsules, 1);
    EXPECT_EQ(warped, 2);
    EXPECT_EQ(primitives, 1);
    EXPECT_EQ(twists, 1);
    // Each item is zero outside its clipped interval along a ray; and the clip does cut: some
    // rays that cross a warped capsule's box miss its support.
    test::Rng rng(17);
    int missed = 0;
    for (int r = 0; r < 300; ++r) {
        const Vec3 origin = 8.0 * rng.UnitVector();
        const Ray ray{origin, glm::normalize(rng.InBox(field.Bounds()) - origin)};
        for (uint32_t item = 0; item < field.ItemCount(); ++item) {
            double t0 = 0, t1 = 16;
            const bool meets = field.ClipToSupport(item, ray, &t0, &t1);
            missed += !meets && field.Kind(item) == CompiledField::ItemKind::WarpedCapsule;
            const std::vector<uint32_t> one = {item};
            for (int k = 0; k <= 800; ++k) {
                const double t = 16.0 * k / 800;
                if (meets && t >= t0 && t <= t1) continue;
                ASSERT_EQ(field.Value(ray.At(t), one), 0)
                    << "ray " << r << " item " << item << " t " << t << " clip " << t0 << " " << t1;
            }
        }
    }
    EXPECT_GT(missed, 5);
}

// The interval of t where |ray(t) - segment| < R, from its least distance (the squared
// distance is convex in t: ternary search) and bisection on either side of it.
std::optional<std::pair<double, double>> CapsuleIntervalByBisection(const Ray& ray, const Vec3& a,
                                                                    const Vec3& b, double R,
                                                                    double lo, double hi) {
    const auto excess = [&](double t) {
        const Vec3 p = ray.At(t), ab = b - a;
        const double len2 = LengthSquared(ab);
        const double s = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
        return glm::length(p - (a + s * ab)) - R;
    };
    double l = lo, h = hi;
    for (int k = 0; k < 200; ++k) {
        const double m1 = l + (h - l) / 3, m2 = h - (h - l) / 3;
        (excess(m1) < excess(m2) ? h : l) = excess(m1) < excess(m2) ? m2 : m1;
    }
    const double nearest = 0.5 * (l + h);
    if (!(excess(nearest) < 0)) return std::nullopt;
    const auto edge = [&](double inside, double outside) {
        if (excess(outside) < 0) return outside;  // still inside at the search's end
        for (int k = 0; k < 200; ++k) {
            const double m = 0.5 * (inside + outside);
            (excess(m) < 0 ? inside : outside) = m;
        }
        return 0.5 * (inside + outside);
    };
    return std::make_pair(edge(nearest, lo), edge(nearest, hi));
}

// Each point's and line's clip is the exact interval where the ray is within R of its skeleton
// (bisection on the distance), for random rays, rays along a line's axis (through both caps)
// and across its end planes, and lines shorter than their radius.
TEST(CompiledField, CapsuleClipsAreTheirSupportIntervals) {
    struct Capsule {
        Vec3 a, b;
        double R;
    };
    const Capsule capsules[] = {{{0.2, -0.1, 0.3}, {0.2, -0.1, 0.3}, 1.1},
                                {{-1, -1, 0}, {1, 1.5, 0.3}, 0.8},
                                {{0.5, 0.2, -0.4}, {0.9, 0.4, -0.3}, 1.2},
                                {{-2, 0, 0}, {2, 0, 0}, 0.4}};
    test::Rng rng(97);
    int hits = 0;
    for (const Capsule& cap : capsules) {
        const Model scene(cap.a == cap.b ? Point(cap.a, cap.R) : Line(cap.a, cap.b, cap.R));
        const CompiledField field(*scene.model, scene.iso);
        ASSERT_EQ(field.ItemCount(), 1u);
        ASSERT_EQ(field.Kind(0), CompiledField::ItemKind::Capsule);
        for (int r = 0; r < 600; ++r) {
            Ray ray;
            const Vec3 axis = cap.a == cap.b ? Vec3(0, 0, 1) : glm::normalize(cap.b - cap.a);
            if (r % 6 == 0) {  // along the axis, inside or outside the cylinder
                const Vec3 offset = rng.Uniform(0, 1.3 * cap.R) *
                                    glm::normalize(glm::cross(axis, rng.UnitVector()));
                ray = {cap.a - 4.0 * axis + offset, (r % 12 == 0 ? 1.0 : -1.0) * axis};
                if (r % 12 != 0) ray.origin = cap.b + 4.0 * axis + offset;
            } else if (r % 6 == 1) {  // through an end plane, near the rim
                const Vec3 target =
                    (r % 4 < 2 ? cap.a : cap.b) + rng.Uniform(0.8, 1.05) * cap.R * rng.UnitVector();
                const Vec3 origin = target + 5.0 * rng.UnitVector();
                ray = {origin, glm::normalize(target - origin)};
            } else {
                const Vec3 origin = 6.0 * rng.UnitVector();
                ray = {origin,
                       rng.Uniform(0.5, 2) *
                           glm::normalize(rng.InBox(field.Bounds().Expanded(0.5)) - origin)};
            }
            const double lo = 0, hi = 20;
            double t0 = lo, t1 = hi;
            const bool meets = field.ClipToSupport(0, ray, &t0, &t1);
            const auto exact = CapsuleIntervalByBisection(ray, cap.a, cap.b, cap.R, lo, hi);
            ASSERT_EQ(meets, exact.has_value() && exact->second - exact->first > 1e-9)
                << "capsule R " << cap.R << " ray " << r;
            if (!meets) continue;
            ++hits;
            EXPECT_NEAR(t0, exact->first, 1e-7) << "capsule R " << cap.R << " ray " << r;
            EXPECT_NEAR(t1, exact->second, 1e-7) << "capsule R " << cap.R << " ray " << r;
        }
    }
    EXPECT_GT(hits, 1000);
}

TEST(CompiledField, WarpedCapsulesClipShortSpansToTheirSupport) {
    // Short spans, as the tracer's segments mostly are: each warped term must be zero outside
    // its clip, under a twist, a bend and a taper alike, and the clip must cut.
    const Model scene(
        Blend(Twist(40, Blend(Point({0.6, 0, 0}, 1), Line({0.4, -1, 0}, {0.4, 1, 0.3}, 0.8))),
              Bend(25, Line({2.5, -1, 0}, {2.5, 1, 0.2}, 0.7)),
              Taper(-1, 1, 1.0, 0.4, Line({-2.5, -1, 0}, {-2.5, 1, 0}, 0.9))));
    const CompiledField field(*scene.model, scene.iso);
    test::Rng rng(31);
    int warped = 0, missed = 0, cut = 0;
    for (int r = 0; r < 400; ++r) {
        const Vec3 origin = 8.0 * rng.UnitVector();
        const Ray ray{origin, glm::normalize(rng.InBox(field.Bounds()) - origin)};
        const double lo = rng.Uniform(4, 12), hi = lo + rng.Uniform(0.05, 0.6);
        for (uint32_t item = 0; item < field.ItemCount(); ++item) {
            if (field.Kind(item) != CompiledField::ItemKind::WarpedCapsule) continue;
            ++warped;
            double t0 = lo, t1 = hi;
            const bool meets = field.ClipToSupport(item, ray, &t0, &t1);
            missed += !meets;
            cut += meets && (t0 > lo || t1 < hi);
            const std::vector<uint32_t> one = {item};
            for (int k = 0; k <= 400; ++k) {
                const double t = lo + (hi - lo) * k / 400;
                if (meets && t >= t0 && t <= t1) continue;
                ASSERT_EQ(field.Value(ray.At(t), one), 0)
                    << "ray " << r << " item " << item << " t " << t << " clip " << t0 << " " << t1;
            }
        }
    }
    EXPECT_EQ(warped, 4 * 400);               // the twist's two terms, the bend's and the taper's
    EXPECT_GT(missed, 100) << "cut " << cut;  // spans beside a support are cut away whole
    EXPECT_GT(cut, 10);                       // and spans into one are shortened
}

TEST(CompiledField, SpanTermsBoundTheFieldAlongWarpedSpans) {
    // Σ_terms c·f(term ray(t)) + A·u(1 - u) ≥ F(ray(t)) ≥ Σ_terms c·f(term ray(t)) - A·u(1 - u)
    // over the span, equal at its ends (the chords pass through the images of the ends), and
    // close to F on short spans (A shrinks with the square of the length); the span's bound is
    // BoundAlong's, and where it is below T no terms are listed. Under a twist, a bend and a
    // taper, beside plain and non-uniformly scaled terms, with a carving (negative) term.
    const Model scene(
        Blend(Twist(40, Blend(Point({0.6, 0, 0}, 1), Line({0.4, -1, 0}, {0.4, 1, 0.3}, 0.8),
                              Point({0.5, 0.2, 0}, 0.5, {.strength = -0.8}))),
              Bend(25, Line({1.5, -1, 0}, {1.5, 1, 0.2}, 0.9)),
              Taper(-1, 1, 1.2, 0.4, Line({-1.2, -1, 0}, {-1.2, 1, 0}, 0.9)), Point({0, 1.5, 0}, 1),
              Transform({.scale = {1, 2, 1}}, Point({0, -1.2, 0.5}, 0.8))));
    const CompiledField field(*scene.model, scene.iso);
    const std::vector<uint32_t> all = [&] {
        std::vector<uint32_t> v(field.ItemCount());
        for (uint32_t i = 0; i < v.size(); ++i) v[i] = i;
        return v;
    }();
    ASSERT_TRUE(field.HasSpanTerms(all));
    test::Rng rng(43);
    std::vector<CompiledField::SpanTerm> terms;
    int spans = 0, solved = 0, nearlyExact = 0;
    for (int r = 0; r < 400; ++r) {
        // Spans through points where F is near T or above (elsewhere the bound alone answers).
        const Vec3 origin = 8.0 * rng.UnitVector();
        Vec3 aim = rng.InBox(field.Bounds());
        for (int tries = 0; tries < 1000 && field.Value(aim, all) < 0.4; ++tries)
            aim = rng.InBox(field.Bounds());
        const Ray ray{origin, glm::normalize(aim - origin)};
        const double length = r % 2 ? rng.Uniform(0.3, 1.5) : rng.Uniform(0.005, 0.05);
        const double t0 = glm::length(aim - origin) - rng.Uniform(0, length), t1 = t0 + length;
        CompiledField::SpanAllowance allowance;
        RegionBound bound;
        if (!field.SpanTerms(ray, t0, t1, all, terms, &allowance, &bound)) continue;  // a cut
        ++spans;
        const RegionBound along = field.BoundAlong(ray.At(t0), ray.At(t1), all);
        EXPECT_NEAR(bound.value.hi, along.value.hi, 1e-12);
        EXPECT_NEAR(bound.value.lo, along.value.lo, 1e-12);
        EXPECT_NEAR(bound.lipschitz, along.lipschitz, 1e-12);
        if (bound.value.hi < field.Iso()) {  // no terms: the bound alone shows F < T
            EXPECT_TRUE(terms.empty());
            for (int k = 0; k <= 20; ++k)
                ASSERT_LE(field.Value(ray.At(t0 + k / 20.0 * length), all), bound.value.hi + 1e-12);
            continue;
        }
        ++solved;
        double worst = 0;
        for (int k = 0; k <= 200; ++k) {
            const double u = k / 200.0, t = t0 + u * length;
            // A warp's allowance bounds the terms' error both ways.
            EXPECT_EQ(allowance.above, allowance.below);
            double sum = allowance.above * u * (1 - u);
            for (const CompiledField::SpanTerm& term : terms)
                if (t >= term.lo && t <= term.hi) sum += term.Value(t);
            const double f = field.Value(ray.At(t), all);
            ASSERT_GE(sum, f - 1e-12) << "ray " << r << " u " << u;
            ASSERT_LE(sum - (allowance.above + allowance.below) * u * (1 - u), f + 1e-12)
                << "ray " << r << " u " << u;
            if (k == 0 || k == 200) {
                EXPECT_NEAR(sum, f, 1e-12) << "ray " << r << " u " << u;
            }
            worst = std::max(worst, sum - f);
        }
        nearlyExact += length < 0.05 && worst < 1e-3;
    }
    EXPECT_GT(spans, 350);
    EXPECT_GT(solved, 250);
    EXPECT_GT(nearlyExact, 150);
}

TEST(CompiledField, SubtreesOverLargeBlendsEvaluateOnlyNearbyTerms) {
    // union(blend of 40 points, blend of 40 points): the union stays a node, its blends become
    // compiled groups. Same field and weights as the tree, and a point evaluates the few
    // terms near it, not all 80.
    std::vector<std::unique_ptr<Node>> blends;
    for (int b = 0; b < 2; ++b) {
        std::vector<std::unique_ptr<Node>> points;
        for (int i = 0; i < 40; ++i) points.push_back(Point({0.5 * i, 2.0 * b, 0}, 1));
        blends.push_back(std::make_unique<SumBlend>(std::move(points)));
    }
    const Model scene(std::make_unique<CsgNode>(CsgOp::Union, std::move(blends)));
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
        const auto expected = Eq3Weights(*scene.model, p);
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
    std::vector<std::unique_ptr<Node>> points;
    for (int i = 0; i < 20; ++i) points.push_back(Point({0.5 * i, 0, 0}, 1));
    const Model scene(
        Union(Blend(Union(std::make_unique<SumBlend>(std::move(points)), Point({0, 3, 0}, 1)),
                    Point({0, -3, 0}, 1)),
              Point({5, 5, 0}, 1)));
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
