#include "blobtex/skeleton/skeleton.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <memory>

#include "blobtex/skeleton/circle.h"
#include "blobtex/skeleton/cone.h"
#include "blobtex/skeleton/line.h"
#include "blobtex/skeleton/point.h"
#include "blobtex/skeleton/polyline.h"
#include "blobtex/skeleton/segment_geometry.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

// A skeleton with a dense sampling of its points, to check closest-point queries by brute force.
struct SkeletonCase {
    std::string label;
    std::function<std::unique_ptr<Skeleton>()> make;
    std::function<Vec3(double)> at;  // t in [0, 1] → a skeleton point
};
void PrintTo(const SkeletonCase& c, std::ostream* os) { *os << c.label; }

// n vertices on three turns of a helix of radius 1.5 and height 4.
std::vector<Vec3> Helix(int n) {
    std::vector<Vec3> h;
    for (int i = 0; i < n; ++i) {
        const double a = 6 * Pi * i / (n - 1);
        h.emplace_back(1.5 * std::cos(a), -2 + 4.0 * i / (n - 1), 1.5 * std::sin(a));
    }
    return h;
}

std::vector<SkeletonCase> Cases() {
    const Vec3 a(-1, 0.3, 0.2), b(1.5, -0.4, 0.7);
    const std::vector<Vec3> pts = {{-2, 0, 0}, {-0.5, 1, 0.3}, {0.5, -0.5, 1}, {2, 0.2, -0.4}};
    const Vec3 n = glm::normalize(Vec3(0.3, 1, -0.2)), c(0.2, -0.1, 0.4);
    const Vec3 e1 = glm::normalize(glm::cross(n, Vec3(0, 0, 1))), e2 = glm::cross(n, e1);
    return {
        {"point", [] { return std::make_unique<PointSkeleton>(Vec3(0.1, 0.2, -0.3), 1.2); },
         [](double) { return Vec3(0.1, 0.2, -0.3); }},
        {"line", [=] { return std::make_unique<LineSkeleton>(a, b, 0.9); },
         [=](double t) { return a + t * (b - a); }},
        {"cone", [=] { return std::make_unique<ConeSkeleton>(a, b, 1.3, 0.4); },
         [=](double t) { return a + t * (b - a); }},
        {"polyline", [=] { return std::make_unique<PolylineSkeleton>(pts, 0.7); },
         [=](double t) {
             const double s = t * 3;
             const int i = std::min(2, static_cast<int>(s));
             return pts[i] + (s - i) * (pts[i + 1] - pts[i]);
         }},
        // 60 segments: long enough for the poly-line's BVH over its segments.
        {"long_polyline", [] { return std::make_unique<PolylineSkeleton>(Helix(61), 0.5); },
         [h = Helix(61)](double t) {
             const double s = t * 60;
             const int i = std::min(59, static_cast<int>(s));
             return h[i] + (s - i) * (h[i + 1] - h[i]);
         }},
        {"circle", [=] { return std::make_unique<CircleSkeleton>(c, n, 1.1, 0.6); },
         [=](double t) {
             return c + 1.1 * (std::cos(2 * Pi * t) * e1 + std::sin(2 * Pi * t) * e2);
         }},
        {"spindle_circle", [=] { return std::make_unique<CircleSkeleton>(c, n, 0.5, 0.9); },
         [=](double t) {
             return c + 0.5 * (std::cos(2 * Pi * t) * e1 + std::sin(2 * Pi * t) * e2);
         }},
    };
}

class AnySkeleton : public ::testing::TestWithParam<SkeletonCase> {};

TEST_P(AnySkeleton, ClosestPointIsTheNearestSkeletonPoint) {
    const auto skel = GetParam().make();
    const uint64_t seed = 7;
    test::Rng rng(seed);
    const Box box = skel->SupportBox().Expanded(1.0);
    const int n = 20000;
    for (int trial = 0; trial < 200; ++trial) {
        const Vec3 p = rng.InBox(box);
        double best = 1e300, bestOnSkeleton = 1e300;
        const SkeletonQuery q = skel->Closest(p);
        for (int i = 0; i <= n; ++i) {
            const Vec3 s = GetParam().at(static_cast<double>(i) / n);
            best = std::min(best, glm::length(p - s));
            bestOnSkeleton = std::min(bestOnSkeleton, glm::length(q.closest - s));
        }
        // Dense sampling overestimates the true minimum by at most the sample spacing.
        EXPECT_LE(q.distance, best + 1e-12) << "seed " << seed << " trial " << trial;
        EXPECT_GE(q.distance, best - 1e-3) << "seed " << seed << " trial " << trial;
        EXPECT_LT(bestOnSkeleton, 1e-3) << "closest point is not on the skeleton";
        EXPECT_NEAR(q.distance, glm::length(p - q.closest), 1e-12);
    }
}

// The field's query is the same point without the parameter.
TEST_P(AnySkeleton, NearestIsClosestWithoutItsParameter) {
    const auto skel = GetParam().make();
    test::Rng rng(11);
    const Box box = skel->SupportBox().Expanded(1.0);
    for (int trial = 0; trial < 500; ++trial) {
        const Vec3 p = rng.InBox(box);
        const SkeletonQuery q = skel->Closest(p), n = skel->Nearest(p);
        EXPECT_NEAR(glm::length(n.closest - q.closest), 0, 1e-12) << "trial " << trial;
        EXPECT_NEAR(n.distance, q.distance, 1e-12) << "trial " << trial;
        EXPECT_EQ(n.supportRadius, q.supportRadius) << "trial " << trial;
        EXPECT_NEAR(glm::length(n.supportRadiusGradient - q.supportRadiusGradient), 0, 1e-12);
    }
}

TEST_P(AnySkeleton, SupportBoxContainsSupport) {
    const auto skel = GetParam().make();
    const Box box = skel->SupportBox();
    const uint64_t seed = 11;
    test::Rng rng(seed);
    int inside = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const Vec3 p = rng.InBox(box.Expanded(0.5));
        if (skel->InSupport(p)) {
            ++inside;
            ASSERT_TRUE(box.Contains(p)) << "seed " << seed << " trial " << trial;
        }
    }
    EXPECT_GT(inside, 100);
}

// The enclosing shape (Zonenschein's tight auxiliary surface) holds the whole support.
TEST_P(AnySkeleton, EnclosureContainsSupport) {
    const auto skel = GetParam().make();
    const EnclosingShape e = skel->Enclosure();
    const uint64_t seed = 17;
    test::Rng rng(seed);
    int inside = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const Vec3 p = rng.InBox(skel->SupportBox());
        if (!skel->InSupport(p)) continue;
        ++inside;
        if (e.sphere) {
            ASSERT_LE(glm::length(p - e.center), e.radius * (1 + 1e-12)) << "trial " << trial;
        } else {
            const Vec3 axis = e.to - e.from;
            const double t = glm::dot(p - e.from, axis) / glm::dot(axis, axis);
            ASSERT_GE(t, -1e-12) << "trial " << trial;
            ASSERT_LE(t, 1 + 1e-12) << "trial " << trial;
            ASSERT_LE(glm::length(p - (e.from + t * axis)), e.radius * (1 + 1e-12))
                << "trial " << trial;
        }
    }
    EXPECT_GT(inside, 100);
}

// Every outline vertex lies on the skeleton, and the outline reaches its whole extent: every
// skeleton point is near the outline (within the sampling of curved skeletons).
TEST_P(AnySkeleton, OutlineDrawsTheSkeleton) {
    const auto skel = GetParam().make();
    const std::vector<Vec3> outline = skel->Outline();
    ASSERT_FALSE(outline.empty());
    for (const Vec3& v : outline) EXPECT_LT(skel->Distance(v), 1e-9);
    for (int i = 0; i <= 200; ++i) {
        const Vec3 q = GetParam().at(i / 200.0);
        double best = glm::length(q - outline[0]);
        for (size_t k = 0; k + 1 < outline.size(); ++k) {
            const Vec3 a = outline[k], ab = outline[k + 1] - a;
            const double t = std::clamp(glm::dot(q - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
            best = std::min(best, glm::length(q - (a + t * ab)));
        }
        EXPECT_LT(best, 0.01) << "skeleton point " << i << " is far from the outline";
    }
}

// (u, v) lies in [0, 1) × [0, 1] everywhere in the support and depends only on the direction
// from the skeleton: moving a point radially away from its closest point keeps its (u, v).
TEST_P(AnySkeleton, ParametrizationIsInRangeAndRadial) {
    const auto skel = GetParam().make();
    const auto mapping = skel->MakeParametrization(ParametrizationInputs{});
    const uint64_t seed = 19;
    test::Rng rng(seed);
    int checked = 0;
    for (int trial = 0; trial < 5000; ++trial) {
        const Vec3 p = rng.InBox(skel->SupportBox());
        const SkeletonQuery q = skel->Closest(p);
        if (!(q.distance > 1e-3 && q.distance < q.supportRadius)) continue;
        const Uv uv = mapping->Map(p);
        ASSERT_GE(uv.u, 0) << "trial " << trial;
        ASSERT_LT(uv.u, 1) << "trial " << trial;
        ASSERT_GE(uv.v, 0) << "trial " << trial;
        ASSERT_LE(uv.v, 1) << "trial " << trial;
        const Vec3 farther = q.closest + 0.5 * (p - q.closest);
        if (glm::length(skel->Closest(farther).closest - q.closest) > 1e-9) continue;
        const Uv uv2 = mapping->Map(farther);
        const double du = std::min(std::abs(uv.u - uv2.u), 1 - std::abs(uv.u - uv2.u));
        ASSERT_LT(du, 1e-9) << "trial " << trial;
        ASSERT_NEAR(uv.v, uv2.v, 1e-9) << "trial " << trial;
        ++checked;
    }
    EXPECT_GT(checked, 100);
}

// A capsule form, where a type has one, is the same skeleton: same distance, same radius.
TEST_P(AnySkeleton, CapsuleFormIsTheSameSkeleton) {
    const auto skel = GetParam().make();
    const std::optional<CapsuleForm> c = skel->Capsule();
    if (!c) GTEST_SKIP() << skel->TypeName() << " is not a capsule";
    EXPECT_EQ(c->radius, skel->MaxSupportRadius());
    EXPECT_EQ(c->radius, skel->MinSupportRadius());
    test::Rng rng(23);
    for (int trial = 0; trial < 1000; ++trial) {
        const Vec3 p = rng.InBox(skel->SupportBox());
        const Vec3 ab = c->to - c->from;
        const double t =
            c->IsPoint() ? 0 : std::clamp(glm::dot(p - c->from, ab) / glm::dot(ab, ab), 0.0, 1.0);
        EXPECT_NEAR(glm::length(p - (c->from + t * ab)), skel->Distance(p), 1e-12);
    }
}

// The type describes itself: registered under its name, building from its own keys.
TEST_P(AnySkeleton, IsRegisteredUnderItsName) {
    const auto skel = GetParam().make();
    EXPECT_EQ(FindSkeletonType(skel->TypeName()), &skel->Type());
}

TEST_P(AnySkeleton, SegmentTestAgreesWithDenseSampling) {
    const auto skel = GetParam().make();
    const Box box = skel->SupportBox().Expanded(0.5);
    const uint64_t seed = 13;
    test::Rng rng(seed);
    int hits = 0, misses = 0;
    for (int trial = 0; trial < 1500; ++trial) {
        const Vec3 a = rng.InBox(box);
        const Vec3 b = trial % 3 == 0 ? a + 0.3 * rng.UnitVector() : rng.InBox(box);
        const bool exact = skel->SegmentMeetsSupport(a, b);
        // Brute force: the smallest r - R along the segment.
        double margin = 1e300;
        for (int i = 0; i <= 4000; ++i) {
            const SkeletonQuery q = skel->Closest(a + (i / 4000.0) * (b - a));
            margin = std::min(margin, q.distance - q.supportRadius);
        }
        if (margin < 0) {
            ASSERT_TRUE(exact) << "missed a segment that enters the support; seed " << seed
                               << " trial " << trial;
        } else {
            // Between samples the segment may dip in by at most the sample spacing.
            ASSERT_TRUE(!exact || margin < 1e-3 * glm::length(b - a) + 1e-9)
                << "claimed a hit with margin " << margin << "; seed " << seed << " trial "
                << trial;
        }
        (exact ? hits : misses)++;
    }
    EXPECT_GT(hits, 100);
    EXPECT_GT(misses, 100);
}

TEST_P(AnySkeleton, DistanceRangeContainsTheDistancesAlongASegment) {
    const auto skel = GetParam().make();
    const Box box = skel->SupportBox().Expanded(1.0);
    const uint64_t seed = 17;
    test::Rng rng(seed);
    const bool convex =
        GetParam().label == "point" || GetParam().label == "line" || GetParam().label == "cone";
    for (int trial = 0; trial < 300; ++trial) {
        const Vec3 a = rng.InBox(box), b = trial % 4 == 0 ? a : rng.InBox(box);
        const Interval range = skel->DistanceRange(a, b);
        double lo = 1e300, hi = 0;
        for (int i = 0; i <= 2000; ++i) {
            const double d = skel->Distance(a + (i / 2000.0) * (b - a));
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
        ASSERT_LE(range.lo, lo + 1e-12) << "seed " << seed << " trial " << trial;
        ASSERT_GE(range.hi, hi - 1e-12) << "seed " << seed << " trial " << trial;
        if (convex) {  // exact: sampling misses the minimum by at most the spacing
            EXPECT_GE(range.lo, lo - 1e-3 * glm::length(b - a) - 1e-12) << "trial " << trial;
            EXPECT_NEAR(range.hi, hi, 1e-12) << "trial " << trial;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Skeletons, AnySkeleton, ::testing::ValuesIn(Cases()),
                         [](const auto& testInfo) { return testInfo.param.label; });

TEST(LineSkeleton, ParallelSegmentMeetsSupportIffCloserThanRadius) {
    const LineSkeleton line({0, 0, 0}, {0, 2, 0}, 1.0);
    EXPECT_TRUE(line.SegmentMeetsSupport({0.999, -0.5, 0}, {0.999, 2.5, 0}));
    EXPECT_FALSE(line.SegmentMeetsSupport({1.001, -0.5, 0}, {1.001, 2.5, 0}));
    // Past the end cap: the ball of radius 1 around (0, 2, 0).
    EXPECT_TRUE(line.SegmentMeetsSupport({-1, 2.99, 0}, {1, 2.99, 0}));
    EXPECT_FALSE(line.SegmentMeetsSupport({-1, 3.01, 0}, {1, 3.01, 0}));
}

TEST(ConeSkeleton, SupportRadiusGradientMatchesCentralDifference) {
    const ConeSkeleton cone({0, 0, 0}, {0, 3, 0}, 1.5, 0.5);
    const auto R = [&](const Vec3& p) { return cone.Closest(p).supportRadius; };
    for (double y : {0.3, 1.0, 2.7}) {
        const Vec3 p(0.4, y, -0.2);
        const Vec3 fd = test::CentralDifference(R, p, 1e-6);
        EXPECT_NEAR(glm::length(fd - cone.Closest(p).supportRadiusGradient), 0, 1e-8) << y;
    }
    // Beyond the ends t is clamped, so R is constant.
    EXPECT_EQ(cone.Closest({0, -1, 0}).supportRadiusGradient, Vec3(0));
    EXPECT_EQ(cone.Closest({0, 4, 0}).supportRadius, 0.5);
    EXPECT_NEAR(cone.SupportRadiusSlope(), 1.0 / 3, 1e-15);
}

TEST(CircleSkeleton, AxisSegmentMeetsSupportOnlyForSpindleTori) {
    // On the axis the distance to the circle is sqrt(a² + y²): inside iff a < R.
    const CircleSkeleton ring({0, 0, 0}, {0, 1, 0}, 1.0, 0.6);
    EXPECT_FALSE(ring.SegmentMeetsSupport({0, -5, 0}, {0, 5, 0}));
    const CircleSkeleton spindle({0, 0, 0}, {0, 1, 0}, 1.0, 1.2);
    EXPECT_TRUE(spindle.SegmentMeetsSupport({0, -5, 0}, {0, 5, 0}));
    // Parallel to the axis at distance x: the nearest approach to the circle is |1 - x|.
    EXPECT_TRUE(ring.SegmentMeetsSupport({0.5, -3, 0}, {0.5, 3, 0}));
    EXPECT_FALSE(ring.SegmentMeetsSupport({0.39, -3, 0}, {0.39, 3, 0}));
    EXPECT_TRUE(ring.SegmentMeetsSupport({1.59, -3, 0}, {1.59, 3, 0}));
    EXPECT_FALSE(ring.SegmentMeetsSupport({1.61, -3, 0}, {1.61, 3, 0}));
}

TEST(CircleSkeleton, DistanceRangeIsExactAlongTheAxisAndInThePlane) {
    // Valid ranges are checked for every skeleton; these must also be tight. Along the axis,
    // from h = -2 to 2, the distance runs from a to √(a² + 4); the bound over the segment's
    // ball would be [0, a + 2].
    const Vec3 c(0.2, -0.1, 0.4), n = glm::normalize(Vec3(0.3, 1, -0.2));
    const double a = 1.1;
    const CircleSkeleton circle(c, n, a, 0.6);
    const Interval axis = circle.DistanceRange(c - 2.0 * n, c + 2.0 * n);
    EXPECT_NEAR(axis.lo, a, 1e-12);
    EXPECT_NEAR(axis.hi, std::sqrt(a * a + 4), 1e-12);
    // In the plane, through the centre and out to 3a: the distance touches 0 on the circle.
    const Vec3 e = glm::normalize(glm::cross(n, Vec3(1, 0, 0)));
    const Interval across = circle.DistanceRange(c, c + 3 * a * e);
    EXPECT_NEAR(across.lo, 0, 1e-12);
    EXPECT_NEAR(across.hi, 2 * a, 1e-12);
}

TEST(PolylineSkeleton, LongOnesFindTheNearestSegmentAsAScanDoes) {
    const std::vector<Vec3> h = Helix(200);
    const PolylineSkeleton poly(h, 0.4);
    test::Rng rng(23);
    for (int trial = 0; trial < 2000; ++trial) {
        const Vec3 p = rng.InBox(poly.SupportBox().Expanded(trial % 2 ? 0.0 : 3.0));
        double best = 1e300;
        for (size_t i = 0; i + 1 < h.size(); ++i) {
            const Vec3 d = h[i + 1] - h[i];
            const double t = std::clamp(glm::dot(p - h[i], d) / glm::dot(d, d), 0.0, 1.0);
            best = std::min(best, glm::length(p - (h[i] + t * d)));
        }
        const SkeletonQuery q = poly.Closest(p);
        ASSERT_NEAR(q.distance, best, 1e-12) << "trial " << trial;
        ASSERT_NEAR(glm::length(q.closest - p), best, 1e-12) << "trial " << trial;
        // Along a segment from p: the least distance is the scan's least segment-to-segment
        // distance, and the upper end is no less than the largest distance sampled on it.
        const Vec3 b = p + rng.Uniform(0.05, 1.5) * rng.UnitVector();
        double least = 1e300, largest = 0;
        for (size_t i = 0; i + 1 < h.size(); ++i)
            least = std::min(least, detail::SegmentSegmentDistance(p, b, h[i], h[i + 1]));
        for (int k = 0; k <= 100; ++k)
            largest = std::max(largest, poly.Distance(p + (k / 100.0) * (b - p)));
        const Interval range = poly.DistanceRange(p, b);
        ASSERT_EQ(range.lo, least) << "trial " << trial;
        ASSERT_GE(range.hi, largest - 1e-12) << "trial " << trial;
    }
}

TEST(PolylineSkeleton, AnswersDoNotDependOnTheThreadsLastQuery) {
    // Each thread remembers its last query (the same point's answer, the nearest segment as the
    // next search's bound): a point's answer must be the same after any other query, of this
    // poly-line or of another built where a destroyed one was.
    const auto scan = [](const std::vector<Vec3>& h, const Vec3& p) {
        double best = 1e300;
        for (size_t i = 0; i + 1 < h.size(); ++i) {
            const Vec3 d = h[i + 1] - h[i];
            const double t = std::clamp(glm::dot(p - h[i], d) / glm::dot(d, d), 0.0, 1.0);
            best = std::min(best, glm::length(p - (h[i] + t * d)));
        }
        return best;
    };
    test::Rng rng(29);
    Vec3 lastPoint(0.3, 0.2, 0.1);
    for (int round = 0; round < 20; ++round) {
        std::vector<Vec3> h = Helix(40 + round);
        for (Vec3& v : h) v *= 1 + 0.05 * round;  // another shape at, likely, the same address
        const auto poly = std::make_unique<PolylineSkeleton>(h, 0.4);
        // The last point the previous poly-line was asked about: this one's own answer.
        ASSERT_NEAR(poly->Closest(lastPoint).distance, scan(h, lastPoint), 1e-12) << round;
        for (int trial = 0; trial < 100; ++trial) {
            const Vec3 p = rng.InBox(poly->SupportBox());
            const SkeletonQuery first = poly->Closest(p);
            ASSERT_NEAR(first.distance, scan(h, p), 1e-12) << round << " " << trial;
            const SkeletonQuery again = poly->Closest(p);                  // the remembered answer
            poly->Closest(p + rng.Uniform(0.01, 0.3) * rng.UnitVector());  // a nearby one
            const SkeletonQuery afterNear = poly->Closest(p);
            poly->Closest(rng.InBox(poly->SupportBox()));  // anywhere
            const SkeletonQuery afterFar = poly->Closest(p);
            lastPoint = p;
            for (const SkeletonQuery& q : {again, afterNear, afterFar}) {
                ASSERT_EQ(q.segment, first.segment) << round << " " << trial;
                ASSERT_EQ(q.param, first.param) << round << " " << trial;
                ASSERT_EQ(q.closest, first.closest) << round << " " << trial;
            }
        }
        // A walk in small steps, as a path asks (answered from the thread's list of nearby
        // segments), against the same points each asked right after a far one (answered by the
        // BVH): the same answers, and the brute-force distance.
        const Vec3 dir = rng.UnitVector();
        Vec3 p = rng.InBox(poly->SupportBox());
        std::vector<SkeletonQuery> walked;
        for (int k = 0; k < 60; ++k) walked.push_back(poly->Closest(p + (0.03 * k) * dir));
        for (int k = 0; k < 60; ++k) {
            poly->Closest(p + Vec3(50, 0, 0));
            const Vec3 x = p + (0.03 * k) * dir;
            const SkeletonQuery fresh = poly->Closest(x);
            ASSERT_EQ(walked[k].segment, fresh.segment) << round << " " << k;
            ASSERT_EQ(walked[k].param, fresh.param) << round << " " << k;
            ASSERT_NEAR(walked[k].distance, scan(h, x), 1e-12) << round << " " << k;
        }
    }
}

TEST(PolylineSkeleton, ArcLengthParameter) {
    const PolylineSkeleton poly({{0, 0, 0}, {1, 0, 0}, {1, 2, 0}}, 0.5);
    EXPECT_NEAR(poly.Length(), 3, 1e-15);
    const SkeletonQuery q = poly.Closest({1.3, 1.5, 0});
    EXPECT_EQ(q.segment, 1);
    EXPECT_NEAR(q.param, 2.5, 1e-12);
    EXPECT_NEAR(q.distance, 0.3, 1e-12);
}

}  // namespace
}  // namespace blobtex
