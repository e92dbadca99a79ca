#include "blobtex/attrib/trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/blobtree/surface_projection.h"
#include "blobtex/io/scene.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

Scene Yaml(const std::string& s) { return ParseScene(s, "<test>", "."); }

const PrimitiveContext& ContextOf(const std::vector<PrimitiveContext>& all,
                                  const std::string& name) {
    for (const PrimitiveContext& c : all)
        if (c.primitive->Name() == name) return c;
    throw std::runtime_error("no primitive " + name);
}

using test::SurfacePoints;

const char* const TwoPoints =
    "model:\n  blend:\n    - point: {name: C, center: [0, 0, 0], radius: 2}\n"
    "    - point: {name: D, center: [1.4, 0, 0], radius: 1.6}\n";

// The cull against brute force for C = the scene's first primitive, a point at the origin
// with support radius 2: at random starts in its support, do the other fields vanish all
// along the radial path out to r = 2 (sampled densely), and does the cull say "straight"
// exactly then? Counts the starts where they vanish, where the path was straight and where
// it was bent.
struct CullTally {
    int vanishing = 0, straight = 0, bent = 0;
};
CullTally CompareCullWithSampling(const Scene& s, const PrimitiveContext& c, test::Rng& rng,
                                  int trials, const std::string& label) {
    CullTally t;
    for (int trial = 0; trial < trials; ++trial) {
        const Vec3 p = rng.InBall(Vec3(0), 1.8);
        const Vec3 end = 2.0 * glm::normalize(p);
        double others = 0;
        for (int k = 0; k <= 2000; ++k) {
            const Vec3 x = p + (k / 2000.0) * (end - p);
            others = std::max(others, std::abs(s.model->Value(x) - s.primitives[0]->Value(x)));
        }
        const TrajectoryResult r = TraceToSkeletonSurface(c, p);
        t.vanishing += others == 0;
        t.straight += r.status == TrajectoryStatus::Straight;
        if (others > 1e-9) {
            EXPECT_NE(r.status, TrajectoryStatus::Straight) << label << " trial " << trial;
            ++t.bent;
        } else if (r.status != TrajectoryStatus::Straight) {
            // Only a graze between samples may disagree.
            EXPECT_LT(others, 1e-6) << label << " trial " << trial;
        }
    }
    return t;
}

TEST(Trajectory, EndsOnTheLZeroSurfaceOfItsPrimitive) {
    const Scene s = Yaml(TwoPoints);
    const auto contexts = BuildPrimitiveContexts(*s.model);
    const PrimitiveContext& c = ContextOf(contexts, "C");
    int traced = 0, onSurface = 0;
    for (const Vec3& p : SurfacePoints(s, 300, 3)) {
        if (s.primitives[0]->Value(p) <= 0) continue;
        const TrajectoryResult r = TraceToSkeletonSurface(c, p);
        ASSERT_TRUE(IsFinite(r.endLocal));
        if (r.status != TrajectoryStatus::Converged) continue;
        ++traced;
        const double dist = glm::length(r.endLocal);
        // Ends on dist = R, or stops early where the rest of the path is straight: D's field
        // vanishes all along the radial segment from the end out to dist = R.
        if (std::abs(dist - 2) < 1e-6 * 2) {
            ++onSurface;
            continue;
        }
        const Vec3 end = 2.0 * glm::normalize(r.endLocal);
        for (int k = 0; k <= 500; ++k)
            ASSERT_LE(s.primitives[1]->Value(r.endLocal + (k / 500.0) * (end - r.endLocal)), 0)
                << p;
    }
    EXPECT_GT(traced, 20);
    EXPECT_GT(onSurface, 5);
}

// Eq. 7 integrated here, independently of the library: two soft points C (origin, R = 2) and D
// (strength 3, so it bends the paths hard), V = (1 - k)∇f_C + k∇F with k = clamp(f_C, 0, 1),
// the path dx/ds = -V/|V| stepped by classical Runge–Kutta at 1e-4 and stopped exactly on
// dist_C = R_C by bisecting the last step. The library's end, traced to a tight tolerance,
// matches it to 1e-6: the event is at R itself, not merely projected onto it afterwards.
TEST(Trajectory, EndsWhereAReferenceIntegrationOfEq7MeetsTheSupportBoundary) {
    const Scene s = Yaml(
        "model:\n  blend:\n    - point: {name: C, center: [0, 0, 0], radius: 2}\n"
        "    - point: {name: D, center: [1.4, 0.3, 0], radius: 1.6, strength: 3}\n");
    const Vec3 d(1.4, 0.3, 0);
    // A soft point's value and gradient, from eq. 2 written out.
    const auto soft = [](const Vec3& x, const Vec3& c, double R, double strength) {
        const double s2 = LengthSquared(x - c) / (R * R);
        if (s2 >= 1) return FieldSample{};
        const double f = 1 - 22.0 / 9 * s2 + 17.0 / 9 * s2 * s2 - 4.0 / 9 * s2 * s2 * s2;
        const double df = -22.0 / 9 + 34.0 / 9 * s2 - 12.0 / 9 * s2 * s2;
        return FieldSample{strength * f, strength * df * 2 / (R * R) * (x - c)};
    };
    const auto direction = [&](const Vec3& x) {
        const FieldSample c = soft(x, Vec3(0), 2, 1), dd = soft(x, d, 1.6, 3);
        if (c.value == 0) return glm::normalize(x);  // past R (a stage's probe): radially out
        const double k = std::clamp(c.value, 0.0, 1.0);
        const Vec3 v = (1 - k) * c.gradient + k * (c.gradient + dd.gradient);
        return -v / glm::length(v);
    };
    const auto rk4 = [&](const Vec3& x, double h) {
        const Vec3 k1 = direction(x), k2 = direction(x + 0.5 * h * k1),
                   k3 = direction(x + 0.5 * h * k2), k4 = direction(x + h * k3);
        return x + h / 6 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    };
    const auto reference = [&](Vec3 x) {
        const double h = 1e-4;
        for (int step = 0; step < 100000; ++step) {
            const Vec3 next = rk4(x, h);
            if (glm::length(next) < 2) {
                x = next;
                continue;
            }
            double lo = 0, hi = h;  // the sub-step that lands on |x| = 2
            for (int i = 0; i < 60; ++i) {
                const double mid = 0.5 * (lo + hi);
                (glm::length(rk4(x, mid)) < 2 ? lo : hi) = mid;
            }
            return rk4(x, hi);
        }
        return Vec3(std::numeric_limits<double>::quiet_NaN());
    };
    const auto contexts = BuildPrimitiveContexts(*s.model);
    const PrimitiveContext& c = ContextOf(contexts, "C");
    TrajectorySettings tight;
    tight.toleranceScale = 1e-10;
    tight.maxSteps = 4000;
    int compared = 0;
    double farthest = 0;  // how far the bent ends lie from the radial projection of the start
    for (const Vec3& p : SurfacePoints(s, 200, 11)) {
        if (s.primitives[0]->Value(p) <= 0 || s.primitives[1]->Value(p) <= 0) continue;
        const TrajectoryResult r = TraceToSkeletonSurface(c, p, tight);
        if (r.status != TrajectoryStatus::Converged) continue;
        if (std::abs(glm::length(r.endLocal) - 2) > 1e-9) continue;  // an early straight exit
        ++compared;
        const Vec3 expected = reference(p);
        EXPECT_LT(glm::length(r.endLocal - expected), 1e-6)
            << "start " << p << " end " << r.endLocal << " reference " << expected;
        farthest = std::max(farthest, glm::length(expected - 2.0 * glm::normalize(p)));
    }
    EXPECT_GT(compared, 20);
    EXPECT_GT(farthest, 0.05);  // the paths do bend: a radial answer would fail
}

TEST(Trajectory, IsScaleInvariantThroughAScalingTransformBelowTheBlend) {
    // The same two points, each scaled by 10 below the blend: eq. 7 is invariant under scaling,
    // so every path ends at the same (u, v) with the same status (an early exit may stop at
    // another point of the same radial line). (The path is integrated in the blend's space: its
    // steps and length guard follow C's radius there.)
    const Scene a = Yaml(TwoPoints);
    const Scene b = Yaml(
        "model:\n  blend:\n"
        "    - transform: {scale: 10, child: {point: {name: C, center: [0, 0, 0], radius: 2}}}\n"
        "    - transform: {scale: 10, child: {point: {name: D, center: [1.4, 0, 0], radius: "
        "1.6}}}\n");
    const auto ctxA = BuildPrimitiveContexts(*a.model), ctxB = BuildPrimitiveContexts(*b.model);
    const PrimitiveContext &ca = ContextOf(ctxA, "C"), &cb = ContextOf(ctxB, "C");
    const auto uvOf = MakeParametrization(*ca.primitive, a.iso);
    int traced = 0;
    for (const Vec3& p : SurfacePoints(a, 60, 21)) {
        const TrajectoryResult ra = TraceToSkeletonSurface(ca, p),
                               rb = TraceToSkeletonSurface(cb, 10.0 * p);
        EXPECT_EQ(ra.status, rb.status) << p;
        EXPECT_NE(rb.status, TrajectoryStatus::Fallback) << p;
        const Uv x = uvOf->Map(ra.endLocal), y = uvOf->Map(rb.endLocal);  // both in C's space
        EXPECT_LT(std::abs(x.u - y.u), 2e-4) << p;  // the integration tolerance, 1e-4 R
        EXPECT_LT(std::abs(x.v - y.v), 2e-4) << p;
        traced += rb.status == TrajectoryStatus::Converged;
    }
    EXPECT_GT(traced, 10);  // the blend bends many of them
}

TEST(Trajectory, DefaultIntegratorIsBogackiShampineInPlainSumsAndDormandPrinceElsewhere) {
    // Where C's partners are known (a plain sum in C's space) the unset integrator is
    // Bogacki–Shampine at 1e-3 R; below a transform, where no kink can be found and split at,
    // Dormand–Prince at 1e-4 R.
    const Scene a = Yaml(TwoPoints);
    const Scene b = Yaml(
        "model:\n  blend:\n"
        "    - transform: {scale: 10, child: {point: {name: C, center: [0, 0, 0], radius: 2}}}\n"
        "    - point: {name: D, center: [14, 0, 0], radius: 16}\n");
    const auto ctxA = BuildPrimitiveContexts(*a.model), ctxB = BuildPrimitiveContexts(*b.model);
    const PrimitiveContext &ca = ContextOf(ctxA, "C"), &cb = ContextOf(ctxB, "C");
    TrajectorySettings rk23, rk45;
    rk23.integrator = TrajectoryIntegrator::BogackiShampine;
    rk23.toleranceScale = 1e-3;
    rk45.integrator = TrajectoryIntegrator::DormandPrince;
    rk45.toleranceScale = 1e-4;
    int bent = 0;
    for (const Vec3& p : SurfacePoints(a, 40, 5)) {
        const TrajectoryResult r = TraceToSkeletonSurface(ca, p);
        if (r.status != TrajectoryStatus::Converged) continue;
        ++bent;
        EXPECT_EQ(r.endLocal, TraceToSkeletonSurface(ca, p, rk23).endLocal) << p;
        EXPECT_EQ(r.evaluations, TraceToSkeletonSurface(ca, p, rk23).evaluations) << p;
        EXPECT_EQ(TraceToSkeletonSurface(cb, 10.0 * p).endLocal,
                  TraceToSkeletonSurface(cb, 10.0 * p, rk45).endLocal)
            << p;
    }
    EXPECT_GT(bent, 5);
}

TEST(Trajectory, StraightWhereThePrimitiveActsAlone) {
    const Scene s = Yaml(TwoPoints);
    const auto contexts = BuildPrimitiveContexts(*s.model);
    // On the far side of C, D's support is nowhere near the radial path.
    const TrajectoryResult r = TraceToSkeletonSurface(ContextOf(contexts, "C"), Vec3(-1, 0, 0));
    EXPECT_EQ(r.status, TrajectoryStatus::Straight);
    EXPECT_EQ(r.steps, 0);
}

TEST(Trajectory, MirrorSymmetricSceneGivesMirroredEnds) {
    // Two equal points: the plane x = 0 mirrors the scene, so a trajectory from a mirrored
    // start ends at the mirrored end (for C and for its twin).
    const Scene s = Yaml(
        "model:\n  blend:\n    - point: {name: A, center: [-0.8, 0, 0], radius: 2}\n"
        "    - point: {name: B, center: [0.8, 0, 0], radius: 2}\n");
    const auto contexts = BuildPrimitiveContexts(*s.model);
    for (const Vec3& p : SurfacePoints(s, 40, 9)) {
        const Vec3 m(-p.x, p.y, p.z);
        const TrajectoryResult a = TraceToSkeletonSurface(ContextOf(contexts, "A"), p);
        const TrajectoryResult b = TraceToSkeletonSurface(ContextOf(contexts, "B"), m);
        const Vec3 mirroredEnd(-b.endLocal.x, b.endLocal.y, b.endLocal.z);
        EXPECT_LT(glm::length(a.endLocal - mirroredEnd), 1e-5) << p;
        // Rotational symmetry about the x axis: rotating the start rotates the end.
        const double angle = 0.7, c = std::cos(angle), sn = std::sin(angle);
        const Vec3 turned(p.x, c * p.y - sn * p.z, sn * p.y + c * p.z);
        const TrajectoryResult t = TraceToSkeletonSurface(ContextOf(contexts, "A"), turned);
        const Vec3 e = a.endLocal;
        const Vec3 turnedEnd(e.x, c * e.y - sn * e.z, sn * e.y + c * e.z);
        EXPECT_LT(glm::length(t.endLocal - turnedEnd), 1e-5) << p;
    }
}

TEST(Trajectory, CullAgreesWithBruteForceSamplingOfTheStraightPath) {
    for (uint64_t seed = 1; seed <= 4; ++seed) {
        test::Rng rng(seed);
        std::string yaml =
            "model:\n  blend:\n    - point: {name: C, center: [0, 0, 0], radius: 2}\n";
        // Seeds 3 and 4 have more partners than the cull's linear-scan limit: its BVH answers.
        for (int i = 0; i < (seed <= 2 ? 4 : 12); ++i) {
            const Vec3 c = 2.2 * rng.UnitVector();
            yaml += "    - line: {from: [" + std::to_string(c.x) + ", " + std::to_string(c.y) +
                    ", " + std::to_string(c.z) + "], to: [" + std::to_string(c.x + 0.5) + ", " +
                    std::to_string(c.y) + ", " + std::to_string(c.z) +
                    "], radius: " + std::to_string(rng.Uniform(0.3, 1.0)) + "}\n";
        }
        const Scene s = Yaml(yaml);
        const auto contexts = BuildPrimitiveContexts(*s.model);
        const CullTally t = CompareCullWithSampling(s, ContextOf(contexts, "C"), rng, 200,
                                                    "seed " + std::to_string(seed));
        // The cull must not just play safe.
        EXPECT_GT(t.vanishing, 10) << "seed " << seed;
        EXPECT_GE(t.straight, 0.9 * t.vanishing) << "seed " << seed;
    }
}

// The others of a general tree: a transformed line, a union of points and a nested blend under
// a transform. The cull interval-evaluates them (exact for the primitives, bounds along the
// path for the rest) and must agree with sampling, and must still find straight paths.
TEST(Trajectory, CullThroughCsgAndTransformsAgreesWithBruteForce) {
    const Scene s = Yaml(
        "model:\n  blend:\n    - point: {name: C, center: [0, 0, 0], radius: 2}\n"
        "    - transform:\n        translate: [1.6, 0.4, 0]\n"
        "        rotate: {axis: [0, 0, 1], degrees: 30}\n"
        "        child: {line: {from: [0, 0, 0], to: [0.8, 0, 0], radius: 0.7}}\n"
        "    - union:\n        - point: {center: [-1.5, 1.2, 0.3], radius: 0.8}\n"
        "        - point: {center: [-1.2, -1.6, 0], radius: 0.6}\n"
        "    - transform:\n        translate: [0, 0.3, 1.9]\n        scale: 0.8\n"
        "        child:\n          blend:\n"
        "            - point: {center: [0.3, 0, 0], radius: 0.7}\n"
        "            - point: {center: [-0.3, 0, 0], radius: 0.7}\n");
    const auto contexts = BuildPrimitiveContexts(*s.model);
    const PrimitiveContext& c = ContextOf(contexts, "C");
    ASSERT_TRUE(c.cull && c.cull->Usable());
    EXPECT_EQ(c.cull->OtherCount(), 3u);
    test::Rng rng(17);
    const CullTally t = CompareCullWithSampling(s, c, rng, 400, "csg");
    EXPECT_GT(t.straight, 40);
    EXPECT_GT(t.bent, 40);
}

TEST(Trajectory, CullIsConservativeThroughAnIntersection) {
    // With min(f_C, f_D) between S and C, "the others vanish" does not make F_S = f_C.
    const Scene s = Yaml(
        "model:\n  blend:\n    - intersection:\n"
        "        - point: {name: C, center: [0, 0, 0], radius: 2}\n"
        "        - point: {center: [0.5, 0, 0], radius: 3}\n"
        "    - point: {center: [5, 0, 0], radius: 1}\n");
    const auto contexts = BuildPrimitiveContexts(*s.model);
    const PrimitiveContext& c = ContextOf(contexts, "C");
    ASSERT_TRUE(c.cull);
    EXPECT_FALSE(c.cull->Usable());
    EXPECT_NE(TraceToSkeletonSurface(c, Vec3(-1, 0, 0)).status, TrajectoryStatus::Straight);
}

TEST(Trajectory, NestedBlendsAreOneSurface) {
    // sum(sum(C, D), E) is the surface of sum(C, D, E): E bends C's paths just the same.
    const std::string c = "point: {name: C, center: [0, 0, 0], radius: 2}";
    const std::string d = "point: {name: D, center: [1.4, 0, 0], radius: 1.6}";
    const std::string e = "point: {name: E, center: [0, 1.5, 0], radius: 1.5}";
    const Scene nested = Yaml("model:\n  blend:\n    - blend:\n        - " + c + "\n        - " +
                              d + "\n    - " + e + "\n");
    const Scene flat =
        Yaml("model:\n  blend:\n    - " + c + "\n    - " + d + "\n    - " + e + "\n");
    const auto nc = BuildPrimitiveContexts(*nested.model);
    const auto fc = BuildPrimitiveContexts(*flat.model);
    EXPECT_EQ(ContextOf(nc, "C").blend, nested.model.get());
    EXPECT_EQ(ContextOf(nc, "C").partners.size(), 2u);
    int bentByE = 0;
    for (const Vec3& p : SurfacePoints(flat, 80, 5)) {
        if (flat.primitives[0]->Value(p) <= 0) continue;
        const TrajectoryResult a = TraceToSkeletonSurface(ContextOf(nc, "C"), p);
        const TrajectoryResult b = TraceToSkeletonSurface(ContextOf(fc, "C"), p);
        EXPECT_EQ(a.status, b.status) << p;
        EXPECT_LT(glm::length(a.endLocal - b.endLocal), 1e-12) << p;
        bentByE += flat.primitives[2]->Value(p) > 0 && a.status != TrajectoryStatus::Straight;
    }
    EXPECT_GT(bentByE, 3);
}

TEST(Trajectory, Rk45AndTinyStepEulerAgree) {
    const Scene s = Yaml(
        "textures: {dbg: {procedural: uv}}\n"
        "model:\n  blend:\n    - point: {name: C, center: [0, 0, 0], radius: 2, texture: dbg}\n"
        "    - line: {name: D, from: [1.2, -0.5, 0], to: [2.5, 1, 0.3], radius: 1.4, texture: "
        "dbg}\n");
    TrajectorySettings euler;
    euler.integrator = TrajectoryIntegrator::Euler;
    euler.eulerStep = 1e-4;
    const TextureMapper rk(*s.model, s.primitives, s.textures, s.iso, MappingMode::Field);
    const TextureMapper eu(*s.model, s.primitives, s.textures, s.iso, MappingMode::Field, euler);
    int compared = 0;
    for (const Vec3& p : SurfacePoints(s, 60, 31)) {
        std::vector<PrimitiveWeight> weights;
        s.model->AccumulateWeights(p, 1.0, weights);
        for (const PrimitiveWeight& w : weights) {
            const PrimitiveMapping a = rk.Map(w, p), b = eu.Map(w, p);
            if (a.method != MappingMethod::Trajectory || b.method != MappingMethod::Trajectory)
                continue;
            ++compared;
            const double du = std::min(std::abs(a.uv.u - b.uv.u), 1 - std::abs(a.uv.u - b.uv.u));
            EXPECT_LT(du, 1e-4) << p;
            EXPECT_LT(std::abs(a.uv.v - b.uv.v), 1e-4) << p;
        }
    }
    EXPECT_GT(compared, 10);
}

// docs/maths.md's known weakness: a weak blob D inside C's support, beyond C's surface and never
// reaching it, bends the trajectories of surface points that belong to C alone, distorting C's
// texture where the radial (closed-form) mapping is the right one. Ignoring hidden partners
// mends it: those points map straight again.
TEST(Trajectory, HiddenBlobDistortsTheTextureUnlessIgnored) {
    const Scene s = Yaml(
        "model:\n  blend:\n    - point: {name: C, center: [0, 0, 0], radius: 3}\n"
        "    - point: {name: D, center: [2.6, 0, 0], radius: 0.8, strength: 0.4}\n");
    const auto contexts = BuildPrimitiveContexts(*s.model, s.iso);
    const PrimitiveContext& c = ContextOf(contexts, "C");
    ASSERT_EQ(c.hidden.size(), 1u);  // D is proved never to reach the surface
    const auto mapping = MakeParametrization(*s.primitives[0], s.iso);
    TrajectorySettings plain, fixed;
    fixed.ignoreHiddenPartners = true;
    double worst = 0;
    for (double theta : {0.05, 0.1, 0.15, 0.2, -0.1}) {
        const Vec3 p(1.5 * std::cos(theta), 1.5 * std::sin(theta), 0);
        ASSERT_NEAR(s.model->Value(p), 0.5, 1e-9);  // C's own, unchanged surface
        const double closed = mapping->Map(p).v;
        const TrajectoryResult bent = TraceToSkeletonSurface(c, p, plain);
        const TrajectoryResult straight = TraceToSkeletonSurface(c, p, fixed);
        EXPECT_EQ(bent.status, TrajectoryStatus::Converged) << theta;
        worst = std::max(worst, std::abs(mapping->Map(bent.endLocal).v - closed));
        EXPECT_EQ(straight.status, TrajectoryStatus::Straight) << theta;
        EXPECT_NEAR(mapping->Map(straight.endLocal).v, closed, 1e-12) << theta;
    }
    EXPECT_GT(worst, 5e-3);  // reproduced: visibly off the radial mapping
}

TEST(Trajectory, StallCasesEndFlaggedNeverHang) {
    // A partner of half the radius and twice the strength, and points at the saddle between
    // two equal points: the method must end (converged or flagged fallback), never NaN.
    for (const char* yaml :
         {"model:\n  blend:\n    - point: {name: C, center: [0, 0, 0], radius: 2}\n"
          "    - point: {name: D, center: [0.9, 0, 0], radius: 1, strength: 2}\n",
          "model:\n  blend:\n    - point: {name: C, center: [-1, 0, 0], radius: 2.4}\n"
          "    - point: {name: D, center: [1, 0, 0], radius: 2.4}\n"}) {
        const Scene s = Yaml(yaml);
        const auto contexts = BuildPrimitiveContexts(*s.model);
        const PrimitiveContext& c = ContextOf(contexts, "C");
        std::vector<Vec3> starts = SurfacePoints(s, 100, 21);
        starts.push_back(Vec3(0, 0, 0));    // the saddle itself (inside)
        starts.push_back(Vec3(0.9, 0, 0));  // on D's skeleton
        starts.push_back(Vec3(0, 1e-9, 0));
        for (const Vec3& p : starts) {
            const TrajectoryResult r = TraceToSkeletonSurface(c, p);
            ASSERT_TRUE(IsFinite(r.endLocal)) << p;
            EXPECT_LE(r.steps, TrajectorySettings{}.maxSteps);
        }
    }
}

TEST(TextureMapper, BlendedColourIsContinuousAcrossTheBlend) {
    // Along a surface curve from C's pure region across the neck into D's, the eq.-3 blend of
    // the uv texture changes by small amounts between close points.
    const Scene s = Yaml(
        "textures: {dbg: {procedural: uv}}\n"
        "model:\n  blend:\n    - point: {name: C, center: [0, 0, 0], radius: 2, texture: dbg}\n"
        "    - line: {name: D, from: [1.2, 0, 0], to: [3, 0, 0], radius: 1.4, texture: dbg}\n");
    const TextureMapper mapper(*s.model, s.primitives, s.textures, s.iso, MappingMode::Field);
    Vec3 previousColor(-1);
    for (int i = 0; i <= 400; ++i) {
        // The curve: start points above the axis, projected onto the surface.
        const Vec3 start(-0.5 + 3.0 * i / 400, 1.2, 0.35);
        const auto proj = ProjectOntoSurface(*s.model, s.iso, start, 0.05);
        ASSERT_TRUE(proj.point.has_value()) << i;
        std::vector<PrimitiveWeight> weights;
        s.model->AccumulateWeights(*proj.point, 1.0, weights);
        const Vec3 color = mapper.Color(weights, *proj.point);
        ASSERT_TRUE(IsFinite(color));
        if (previousColor.x >= 0) {
            EXPECT_LT(glm::length(color - previousColor), 0.05) << i;
        }
        previousColor = color;
    }
}

}  // namespace
}  // namespace blobtex

namespace blobtex {
namespace {

// The number of overlapping primitive pairs the contexts hold (each pair is in two contexts).
size_t PartnerPairs(const Scene& s) {
    size_t n = 0;
    for (const PrimitiveContext& c : BuildPrimitiveContexts(*s.model)) n += c.partners.size();
    return n / 2;
}

std::string PointRow(int count, double spacing) {
    std::string yaml = "model:\n  blend:\n";
    for (int i = 0; i < count; ++i)
        yaml += "    - point: {center: [" + std::to_string(i * spacing) + ", 0, 0], radius: 1}\n";
    return yaml;
}

TEST(PrimitiveContexts, PartnersAreOverlappingPairsOnly) {
    // Supports of radius 1 three apart never overlap: no partners at all.
    EXPECT_EQ(PartnerPairs(Yaml(PointRow(400, 3.0))), 0u);
    // 1.5 apart: each overlaps its neighbours only (a chain), n − 1 pairs, not n².
    EXPECT_EQ(PartnerPairs(Yaml(PointRow(400, 1.5))), 399u);
    // The cull shares one set of siblings per node: each context sees n − 1 others through it.
    const Scene chain = Yaml(PointRow(50, 1.5));
    for (const PrimitiveContext& c : BuildPrimitiveContexts(*chain.model))
        EXPECT_EQ(c.cull->OtherCount(), 49u);
}

TEST(PrimitiveContexts, BvhPartnersTraceLikeTheWholeBlend) {
    // A partner whose support misses C's cannot bend C's paths: the trajectories through the
    // BVH's partners equal those of a blend whose far partners are gone.
    const std::string c = "    - point: {name: C, center: [0, 0, 0], radius: 2}\n";
    const std::string d = "    - point: {name: D, center: [1.4, 0, 0], radius: 1.6}\n";
    std::string far;
    for (int i = 0; i < 30; ++i)
        far += "    - point: {center: [" + std::to_string(8 + 1.5 * i) + ", 0, 0], radius: 1}\n";
    const Scene with = Yaml("model:\n  blend:\n" + c + d + far);
    const Scene without = Yaml("model:\n  blend:\n" + c + d);
    const auto wc = BuildPrimitiveContexts(*with.model);
    const auto oc = BuildPrimitiveContexts(*without.model);
    EXPECT_EQ(ContextOf(wc, "C").partners.size(), 1u);
    int bent = 0;
    for (const Vec3& p : SurfacePoints(without, 60, 3)) {
        if (without.primitives[0]->Value(p) <= 0) continue;
        const TrajectoryResult a = TraceToSkeletonSurface(ContextOf(wc, "C"), p);
        const TrajectoryResult b = TraceToSkeletonSurface(ContextOf(oc, "C"), p);
        EXPECT_EQ(a.status, b.status) << p;
        EXPECT_EQ(a.endLocal, b.endLocal) << p;
        bent += a.status == TrajectoryStatus::Converged;
    }
    EXPECT_GT(bent, 5);
}

// A sample density's square-root-free comparison agrees with its spacing, on both sides of it.
TEST(SampleDensity, AtMostAgreesWithTheSpacing) {
    const SampleDensity d{Vec3(0.3, -1, 8), 2e-3, 1e-4};
    for (int i = 0; i < 200; ++i) {
        const Vec3 p(std::sin(i * 1.3) * 3, std::cos(i * 0.7) * 2, std::sin(i * 0.31) * 5);
        const double s = d.SpacingAt(p);
        EXPECT_TRUE(d.AtMost(p, s * (1 + 1e-12)));
        EXPECT_FALSE(d.AtMost(p, s * (1 - 1e-12)));
    }
    EXPECT_FALSE(d.AtMost(d.eye, 0.5e-4));  // below the spacing itself
    EXPECT_TRUE(d.AtMost(d.eye, 1e-4));
}

}  // namespace
}  // namespace blobtex
