#include "blobtex/attrib/end_point_cache.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "blobtex/blobtree/primitive.h"
#include "blobtex/blobtree/surface_projection.h"
#include "blobtex/io/examples.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

// The default scene's blend of a line and a point, both textured: every surface point has a
// path to each primitive with a weight there.
struct DefaultScene {
    Scene scene = LoadExample("fig7c");
    std::vector<PrimitiveContext> contexts = BuildPrimitiveContexts(*scene.model);
};

TrajectorySettings Dense() {
    TrajectorySettings s;
    s.sampleDensity = SampleDensity{};  // samples infinitely dense: every start is cached
    return s;
}

TrajectorySettings Reference() {
    TrajectorySettings s;
    s.integrator = TrajectoryIntegrator::DormandPrince;
    s.toleranceScale = 1e-9;
    s.maxSteps = 100000;
    return s;
}

// The end point on C's L = 0 surface, where the (u, v) are taken.
Vec3 OnLZero(const PrimitiveContext& c, const Vec3& endLocal) {
    return OntoSupportBoundary(c.primitive->GetSkeleton().Closest(endLocal), endLocal);
}

bool Weighted(const PrimitiveContext& c, const Vec3& p) {
    return c.primitive->Value(PrimitiveFromBlend(c, BlendFromWorld(c, p))) > 0;
}

// Surface points across the neck of the model, where the paths bend most, the arm's cap meets
// its cylinder and the partners' supports end: the end-point map is only C¹ there.
std::vector<Vec3> NeckPoints(const Scene& s) {
    std::vector<Vec3> out;
    for (double y = -1.2; y <= 1.0; y += 0.004)
        for (const double x : {0.0, 0.7, 1.3}) {
            const auto proj = ProjectOntoSurface(*s.model, s.iso, Vec3(x, y, 1.5), 0.1);
            if (proj.point) out.push_back(*proj.point);
        }
    return out;
}

TEST(EndPointCache, InterpolatedEndPointsAreWithinTheToleranceOfTheExactPaths) {
    // Against a 1e-9 R integration: the cache's end points (interpolated where its tests
    // accepted a block, traced elsewhere) stay within 1e-4 R, the traced paths' own accuracy;
    // the interpolated ones within a few tolerances (test points see about a third of a
    // block's worst error).
    const DefaultScene d;
    const TrajectorySettings settings = Dense(), reference = Reference();
    std::vector<Vec3> points = test::SurfacePoints(d.scene, 300, 7);
    const std::vector<Vec3> neck = NeckPoints(d.scene);
    points.insert(points.end(), neck.begin(), neck.end());
    for (const PrimitiveContext& c : d.contexts) {
        ASSERT_NE(c.blend, nullptr);
        const EndPointCache cache(c, settings, nullptr);
        const double R = c.primitive->GetSkeleton().MaxSupportRadius();
        int interpolated = 0, compared = 0;
        double worst = 0;
        for (const Vec3& p : points) {
            if (!Weighted(c, p)) continue;
            const TrajectoryResult r = cache.Trace(p),
                                   exact = TraceToSkeletonSurface(c, p, reference);
            ASSERT_NE(exact.status, TrajectoryStatus::Fallback) << p;
            const double error =
                glm::length(OnLZero(c, r.endLocal) - OnLZero(c, exact.endLocal)) / R;
            ++compared;
            EXPECT_LT(error, 1e-4) << p << " interpolated " << r.interpolated;
            if (!r.interpolated) continue;
            ++interpolated;
            worst = std::max(worst, error);
        }
        EXPECT_GT(interpolated, compared / 4) << c.primitive->Name();
        EXPECT_LT(worst, 4 * settings.cacheToleranceScale) << c.primitive->Name();
        const EndPointCache::Counts n = cache.GetCounts();
        EXPECT_GT(n.accepted, n.blocks / 2);
        EXPECT_LT(n.accepted, n.blocks);  // the neck's kinks are found and traced instead
    }
}

TEST(EndPointCache, GivesTheSameEndPointsWhateverOrderItsBlocksAreFilledIn) {
    // A node's path depends on the node alone and a block's verdict on its nodes and test
    // points: forwards, backwards or from two threads at once, every start maps alike.
    const DefaultScene d;
    const PrimitiveContext& c = d.contexts[0];
    const std::vector<Vec3> points = test::SurfacePoints(d.scene, 200, 11);
    const TrajectorySettings settings = Dense();
    const EndPointCache forwards(c, settings, nullptr), backwards(c, settings, nullptr),
        shared(c, settings, nullptr);
    std::vector<Vec3> a(points.size()), b(points.size()), t(points.size());
    for (size_t i = 0; i < points.size(); ++i) a[i] = forwards.Trace(points[i]).endLocal;
    for (size_t i = points.size(); i-- > 0;) b[i] = backwards.Trace(points[i]).endLocal;
    std::thread other([&] {
        for (size_t i = 0; i < points.size(); i += 2) t[i] = shared.Trace(points[i]).endLocal;
    });
    for (size_t i = 1; i < points.size(); i += 2) t[i] = shared.Trace(points[i]).endLocal;
    other.join();
    for (size_t i = 0; i < points.size(); ++i) {
        EXPECT_EQ(a[i], b[i]) << points[i];
        EXPECT_EQ(a[i], t[i]) << points[i];
    }
}

TEST(EndPointCache, TracesEveryPathWhereSamplesAreSparseOrTheBudgetIsSpent) {
    // Samples farther apart than a tenth of a block, or no blocks left in the budget: the
    // cache's answer is the traced path's, bit for bit.
    const DefaultScene d;
    const PrimitiveContext& c = d.contexts[1];
    TrajectorySettings sparse = Dense();
    sparse.sampleDensity->spacing = 0.1;
    const EndPointCache sparseCache(c, sparse, nullptr);
    const EndPointCache spent(c, Dense(), std::make_shared<EndPointCache::Budget>(0));
    int traced = 0;
    for (const Vec3& p : test::SurfacePoints(d.scene, 100, 3)) {
        const TrajectoryResult exact = TraceToSkeletonSurface(c, p, TrajectorySettings{});
        for (const EndPointCache* cache : {&sparseCache, &spent}) {
            const TrajectoryResult r = cache->Trace(p);
            EXPECT_FALSE(r.interpolated);
            EXPECT_EQ(r.endLocal, exact.endLocal) << p;
            EXPECT_EQ(r.status, exact.status) << p;
        }
        traced += exact.paths;
    }
    EXPECT_GT(traced, 10);
    EXPECT_EQ(sparseCache.GetCounts().blocks, 0u);
    EXPECT_EQ(spent.GetCounts().blocks, 0u);
}

TEST(EndPointCache, KeepsTheClosedFormWhereEveryPathOfABlockIsStraight) {
    // At the top of the ball, far from the arm's support, every path runs straight out (§4.2):
    // the block is all straight and the start maps by the closed form exactly.
    const DefaultScene d;
    const PrimitiveContext* ball = nullptr;
    for (const PrimitiveContext& c : d.contexts)
        if (c.primitive->Name() == "ball") ball = &c;
    ASSERT_NE(ball, nullptr);
    const auto top = ProjectOntoSurface(*d.scene.model, d.scene.iso, Vec3(0.1, 2.8, 0.2), 0.1);
    ASSERT_TRUE(top.point);
    ASSERT_TRUE(StartsStraight(*ball, *top.point));
    const EndPointCache cache(*ball, Dense(), nullptr);
    const TrajectoryResult r = cache.Trace(*top.point);
    EXPECT_EQ(r.status, TrajectoryStatus::Straight);
    EXPECT_EQ(r.endLocal, *top.point);
    EXPECT_EQ(cache.GetCounts().accepted, 1u);
}

}  // namespace
}  // namespace blobtex
