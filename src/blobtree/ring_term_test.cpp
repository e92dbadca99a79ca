// The ring term against the circle primitive it stands for, and its chord bounds against the
// field sampled densely along random steps.
#include "blobtex/blobtree/ring_term.h"

#include <gtest/gtest.h>

#include "testutil/testutil.h"
#include "testutil/trees.h"

namespace blobtex {
namespace {

using namespace test;  // the tree builders

const Primitive& AsPrimitive(const Node& n) { return *n.AsPrimitive(); }

// A similarity: rotation, uniform scale 1/σ and a shift, as the compiled field folds it.
Affine SomeSimilarity(double sigmaInverse) {
    Affine m;
    m.linear = sigmaInverse * RotationAbout(glm::normalize(Vec3(0.3, 1, -0.2)), 0.7);
    m.offset = Vec3(0.4, -0.3, 1.1);
    return m;
}

TEST(RingTerm, EvaluatesAsTheCirclePrimitive) {
    for (const std::string kernel : {"soft", "cubic"}) {
        const auto node =
            Circle({0.2, -0.1, 0.3}, {0.3, 1, 0.2}, 1.4, 0.7, {.strength = 1.3, .kernel = kernel});
        const Primitive& circle = AsPrimitive(*node);
        // In the primitive's space, and seen through a similarity of scale 2.
        for (const double scale : {1.0, 2.0}) {
            const Affine worldFromLocal = SomeSimilarity(scale);
            const Affine localFromWorld = worldFromLocal.Inverse();
            const std::optional<RingTerm> ring = MakeRingTerm(circle, worldFromLocal, 1 / scale);
            ASSERT_TRUE(ring);
            EXPECT_TRUE(ring->chordBounds);
            test::Rng rng(5);
            const Box box = TransformBox(circle.SupportBox(), worldFromLocal);
            for (int i = 0; i < 3000; ++i) {
                const Vec3 p = rng.InBox(box);
                const FieldSample expected = circle.Sample(localFromWorld.Apply(p));
                const FieldSample s = ring->Sample(p);
                ASSERT_NEAR(ring->Value(p), expected.value, 1e-13) << kernel << " " << p;
                ASSERT_EQ(s.value, ring->Value(p));
                // ∇ in world = (local-from-world)ᵀ ∇ in local.
                const Vec3 gradient = glm::transpose(localFromWorld.linear) * expected.gradient;
                ASSERT_LT(glm::length(s.gradient - gradient), 1e-12) << kernel << " " << p;
                const SkeletonQuery q = ring->Nearest(p);
                const SkeletonQuery e = circle.GetSkeleton().Closest(localFromWorld.Apply(p));
                ASSERT_LT(glm::length(q.closest - worldFromLocal.Apply(e.closest)), 1e-12);
                ASSERT_NEAR(q.distance, e.distance * scale, 1e-12);
                ASSERT_NEAR(q.supportRadius, e.supportRadius * scale, 1e-12);
            }
        }
    }
}

// A carving circle's field rises with the distance (and a Blinn profile is no cubic): no chord
// bounds, and no term at all for the latter.
TEST(RingTerm, ChordBoundsOnlyWhereTheProfileFalls) {
    const auto carving = Circle({0, 0, 0}, {0, 1, 0}, 1, 0.5, {.strength = -0.7});
    const std::optional<RingTerm> ring = MakeRingTerm(AsPrimitive(*carving), Affine{}, 1);
    ASSERT_TRUE(ring);
    EXPECT_FALSE(ring->chordBounds);
    const auto blinn = Circle({0, 0, 0}, {0, 1, 0}, 1, 0.5, {.kernel = "blinn"});
    EXPECT_FALSE(MakeRingTerm(AsPrimitive(*blinn), Affine{}, 1));
    const auto line = Line({0, 0, 0}, {1, 0, 0}, 0.5);
    EXPECT_FALSE(MakeRingTerm(AsPrimitive(*line), Affine{}, 1));
}

// Over random steps near and through the torus (a spindle one too, whose support holds its
// axis): h(S) ≥ f ≥ h(S) - A·v(1 - v) where S counts, f = 0 where it does not, S = s at both
// ends, and A falls with the square of the step (halving it quarters A at least: the half's
// least axis distance and range of S can only be narrower).
TEST(RingTerm, ChordsBoundTheFieldAlongSteps) {
    for (const double circleRadius : {1.5, 0.4}) {
        const auto node = Circle({0.1, 0.2, -0.1}, {0.2, 1, 0.4}, circleRadius, 0.8);
        const Primitive& circle = AsPrimitive(*node);
        const RingTerm ring = *MakeRingTerm(circle, Affine{}, 1);
        test::Rng rng(17);
        const Box box = circle.SupportBox().Expanded(0.3);
        int counted = 0, halvings = 0;
        for (int r = 0; r < 2000; ++r) {
            const Vec3 from = rng.InBox(box);
            const Ray ray{from, rng.UnitVector()};
            const double length = r % 2 ? rng.Uniform(0.2, 2.0) : rng.Uniform(0.005, 0.1);
            RingTerm::Chord chord;
            if (!ring.ChordAlong(ray, 0, length, &chord)) continue;  // on the axis
            const auto s = [&](double t) { return ring.Scaled(ray.At(t)); };
            const auto S = [&](double t) { return chord.q[0] + t * (chord.q[1] + t * chord.q[2]); };
            EXPECT_NEAR(S(0), s(0), 1e-12 * std::max(1.0, s(0)));
            EXPECT_NEAR(S(length), s(length), 1e-10 * std::max(1.0, s(length)));
            for (int k = 0; k <= 100; ++k) {
                const double v = k / 100.0, t = v * length;
                const double f = circle.Value(ray.At(t));
                ASSERT_LE(S(t), s(t) + 1e-12);
                if (!(t >= chord.lo && t <= chord.hi)) {
                    ASSERT_EQ(f, 0.0) << "ray " << r << " t " << t;
                    continue;
                }
                const double x = S(t);
                const double upper = ring.k[0] + x * (ring.k[1] + x * (ring.k[2] + x * ring.k[3]));
                ASSERT_GE(upper, f - 1e-12) << "ray " << r << " t " << t;
                ASSERT_LE(upper - chord.allowance * v * (1 - v), f + 1e-12)
                    << "ray " << r << " t " << t;
                ++counted;
            }
            RingTerm::Chord half;
            if (chord.allowance > 0 && ring.ChordAlong(ray, 0, length / 2, &half)) {
                ++halvings;
                EXPECT_LE(half.allowance, 0.25 * chord.allowance * (1 + 1e-9)) << "ray " << r;
            }
        }
        EXPECT_GT(counted, 20000) << circleRadius;
        EXPECT_GT(halvings, 500) << circleRadius;
    }
}

// The hull clip holds the whole support: outside its interval the field is 0 all along the
// ray; and it cuts, some rays through the support box missing it.
TEST(RingTerm, HullClipHoldsTheSupport) {
    const auto node = Circle({0.1, 0.2, -0.1}, {0.2, 1, 0.4}, 1.5, 0.6);
    const Primitive& circle = AsPrimitive(*node);
    const RingTerm ring = *MakeRingTerm(circle, Affine{}, 1);
    test::Rng rng(29);
    const Box box = circle.SupportBox();
    int missed = 0, cut = 0;
    for (int r = 0; r < 1000; ++r) {
        const Vec3 origin = box.Center() + 6.0 * rng.UnitVector();
        const Ray ray{origin, glm::normalize(rng.InBox(box) - origin)};
        double t0 = 0, t1 = 12;
        const bool meets = ring.ClipToHull(ray, &t0, &t1);
        missed += !meets;
        cut += meets && t1 - t0 < 11;
        for (int k = 0; k <= 2400; ++k) {
            const double t = 12.0 * k / 2400;
            if (meets && t >= t0 && t <= t1) continue;
            ASSERT_EQ(circle.Value(ray.At(t)), 0) << "ray " << r << " t " << t;
        }
    }
    EXPECT_GT(missed, 50);
    EXPECT_GT(cut, 500);
}

}  // namespace
}  // namespace blobtex
