// The model tracer against dense sampling of the ray: a union traced child by child finds the
// first hit of the union's own field, on random rays and on rays grazing the creases where
// children meet.
#include "blobtex/render/model_tracer.h"

#include <gtest/gtest.h>

#include <map>

#include "blobtex/io/scene.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

// The first t in [0, tMax] with F ≥ T by sampling every `h` and bisecting the first bracket:
// independent of every tracer (a sliver thinner than h may be missed).
std::optional<double> DenseFirstHit(const Node& model, double iso, const Ray& ray, double tMax,
                                    double h = 1e-3) {
    if (model.Value(ray.At(0)) >= iso) return 0.0;
    for (double t = h; t <= tMax; t += h) {
        if (model.Value(ray.At(t)) < iso) continue;
        double lo = t - h, hi = t;
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            (model.Value(ray.At(mid)) >= iso ? hi : lo) = mid;
        }
        return hi;
    }
    return std::nullopt;
}

struct Traced {
    Scene scene;
    CompiledField field;
    PolynomialSpans spans;
    TracePlan plan;
    explicit Traced(const std::string& yaml)
        : scene(ParseScene(yaml, "<test>", ".")),
          field(*scene.model, scene.iso),
          spans(field),
          plan(*scene.model, field, spans, FieldEvaluator::Compiled) {}
};

std::vector<uint32_t> AllItems(const CompiledField& field) {
    std::vector<uint32_t> all(field.ItemCount());
    for (uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    return all;
}

// Rays from a sphere of radius 7 at the middle of the model: the exact intersector finds the
// dense-sampled first hit on each (within 1e-7); `also(ray)` checks more on each. The hit count.
template <class Also>
int ExpectExactFirstHits(const Traced& t, uint64_t seed, const Also& also) {
    RayTracer exact(t.field, Intersector::Polynomial, &t.spans);
    test::Rng rng(seed);
    int hits = 0;
    for (int i = 0; i < 300; ++i) {
        const Vec3 origin = 7.0 * rng.UnitVector();
        const Ray ray{origin, glm::normalize(rng.InBall(Vec3(0), 1.8) - origin)};
        const auto expected = DenseFirstHit(*t.scene.model, t.scene.iso, ray, 20);
        const auto hit = exact.Intersect(ray, 0, 20);
        EXPECT_EQ(hit.has_value(), expected.has_value()) << "ray " << i;
        if (hit && expected) {
            ++hits;
            EXPECT_NEAR(hit->t, *expected, 1e-7) << "ray " << i;
        }
        also(ray);
    }
    return hits;
}

class CsgTracing : public ::testing::TestWithParam<std::string> {};

TEST_P(CsgTracing, FindsTheFirstHitOfTheModelsField) {
    const Traced t(GetParam());
    ASSERT_GT(t.plan.PartCount(), 1u);
    const uint64_t seed = 31;
    test::Rng rng(seed);
    const Box box = t.scene.model->SupportBox();
    // Points where two children's fields are both near T: on or beside the creases.
    std::vector<Vec3> creases;
    std::vector<const Node*> children;
    t.scene.model->ForEachChild([&](const Node& c) { children.push_back(&c); });
    for (int tries = 0; tries < 200000 && creases.size() < 60; ++tries) {
        const Vec3 p = rng.InBox(box);
        int near = 0;
        for (const Node* c : children) near += std::abs(c->Value(p) - t.scene.iso) < 0.02;
        if (near >= 2) creases.push_back(p);
    }
    // The rays and their dense-sampled first hits, once for both intersectors.
    std::vector<Ray> rays;
    std::vector<std::optional<double>> expected;
    for (int i = 0; i < 200; ++i) {
        const Vec3 origin = box.Center() + 7.0 * rng.UnitVector();
        // Half the rest at points near the surface (thin parts are hard to hit at random).
        Vec3 aim = i < static_cast<int>(creases.size()) ? creases[i] : rng.InBox(box);
        for (int tries = 0; i % 2 == 0 && tries < 100000; ++tries) {
            if (std::abs(t.scene.model->Value(aim) - t.scene.iso) < 0.05) break;
            aim = rng.InBox(box);
        }
        rays.push_back({origin, glm::normalize(aim - origin)});
        expected.push_back(DenseFirstHit(*t.scene.model, t.scene.iso, rays.back(), 20));
    }
    for (Intersector mode : {Intersector::Polynomial, Intersector::Segment}) {
        ModelTracer tracer(t.plan, mode);
        int hits = 0;
        for (size_t i = 0; i < rays.size(); ++i) {
            const Ray& ray = rays[i];
            const auto hit = tracer.Intersect(ray, 0, 20);
            ASSERT_EQ(hit.has_value(), expected[i].has_value())
                << "seed " << seed << " ray " << i << " mode " << static_cast<int>(mode);
            if (!hit) continue;
            ++hits;
            // The tracers' contract: a bracket below 1e-6 of the scene's size (or |F - T| <
            // 1e-7), for each part.
            EXPECT_NEAR(hit->t, *expected[i], 2e-6 * t.field.Size())
                << "seed " << seed << " ray " << i << " mode " << static_cast<int>(mode) << " F "
                << t.scene.model->Value(hit->point) << " at the expected "
                << t.scene.model->Value(ray.At(*expected[i])) << " steps " << hit->steps;
            // |F - T| as that bracket leaves it where the field is steep (thin tapered parts).
            const double slope = glm::length(t.scene.model->Sample(hit->point).gradient);
            EXPECT_NEAR(t.scene.model->Value(hit->point), t.scene.iso,
                        std::max(1e-4, 2 * slope * 1e-6 * t.field.Size()))
                << "ray " << i;
            // The shading sees the whole model's items at the hit.
            EXPECT_NEAR(t.field.Value(hit->point, hit->active), t.scene.model->Value(hit->point),
                        1e-12);
            // Shadow rays: occluded up to the hit, not before it (the dense first hit).
            EXPECT_TRUE(tracer.Occluded(ray, 0, 20));
            EXPECT_FALSE(tracer.Occluded(ray, 0, 0.999 * hit->t)) << "ray " << i;
        }
        EXPECT_GE(hits, 60);  // at least the rays aimed at the creases and the surface
    }
}

INSTANTIATE_TEST_SUITE_P(
    Models, CsgTracing,
    ::testing::Values(
        // Blends under a union: every child on the exact polynomial path.
        "model:\n  union:\n    - blend:\n        - point: {center: [-0.8, 0, 0], radius: 1.8}\n"
        "        - line: {from: [-1, -1, 0.2], to: [-0.5, 1.2, 0], radius: 1.1}\n"
        "    - point: {center: [0.9, 0.3, 0.1], radius: 1.9}\n"
        "    - line: {from: [0, -1.5, -0.6], to: [0.4, 1.5, 0.8], radius: 0.8}",
        // A union below a union, a ricci blend and a cone (segment-traced children), a
        // non-uniformly scaled point.
        "model:\n  union:\n    - union:\n        - cone: {from: [0, -1, 0], to: [0.8, 1, 0.2], "
        "radius_from: 1.4, radius_to: 0.6}\n"
        "        - point: {center: [-1, 0.5, 0], radius: 1.5}\n"
        "    - ricci: {n: 2, children: [{point: {center: [0.6, -0.6, 0.5], radius: 1.6}}, "
        "{point: {center: [1.3, 0, 0], radius: 1.5}}]}\n"
        "    - transform: {scale: [1.5, 0.3, 1], child: {point: {center: [0, -3, 0], radius: "
        "2}}}",
        // Intersections and differences: entries and exits of each child.
        "model:\n  intersection:\n    - point: {center: [-0.5, 0, 0], radius: 3.2}\n"
        "    - blend: [{point: {center: [0.5, 0, 0], radius: 3}}, {line: {from: [0, -2, 0], "
        "to: [0, 2, 0], radius: 1.2}}]",
        "model:\n  difference:\n    - line: {from: [0, -1.5, 0], to: [0, 0.6, 0], radius: 2.4}\n"
        "    - line: {from: [0, -0.9, 0], to: [0, 2, 0], radius: 2.0}",
        // A cup: a difference inside a union, beside a handle; the iso moved off 0.5.
        "iso: 0.4\nmodel:\n  union:\n    - difference:\n        - point: {center: [0, 0, 0], "
        "radius: 3}\n        - intersection: [{point: {center: [0.8, 0.5, 0.6], radius: 2.4}}, "
        "{point: {center: [1.2, 0.5, 0.6], radius: 2.4}}]\n"
        "    - circle: {center: [1.5, 0, 0], normal: [0, 0, 1], circle_radius: 0.6, radius: "
        "0.5}",
        // Ricci blends of points and lines, n = 2, 3, 4: the exact spans of their power sums,
        // at the top, under a union, and with a transformed child.
        "model:\n  ricci:\n    n: 2\n    children:\n"
        "      - point: {center: [-0.7, 0, 0], radius: 1.8}\n"
        "      - line: {from: [0.2, -1, 0.3], to: [0.9, 1.2, 0], radius: 1.2}\n"
        "      - point: {center: [0.4, 0.9, -0.5], radius: 1.3, kernel: cubic}",
        "model:\n  union:\n    - ricci: {n: 3, children: [{point: {center: [-1, 0, 0], radius: "
        "1.6}}, {point: {center: [0, 0.3, 0], radius: 1.6}}]}\n"
        "    - ricci: {n: 4, children: [{line: {from: [1, -1, 0], to: [1.5, 1, 0.4], radius: "
        "1}}, {transform: {scale: [1, 0.5, 1.5], child: {point: {center: [1.2, 0, 0], radius: "
        "1.4}}}}]}",
        // A Ricci blend whose child is a blend (under a union): the power of that blend's sum,
        // not of its terms, so no power-sum spans.
        "model:\n  union:\n    - ricci: {n: 2, children: [{blend: [{point: {center: [-0.9, 0, 0], "
        "radius: 1.6}}, {point: {center: [-0.1, 0.2, 0], radius: 1.5}}]}, {point: {center: [0.9, "
        "0, 0.2], radius: 1.7}}]}\n"
        "    - point: {center: [0, 2.5, 0], radius: 1.2}",
        // A controlled blend: the union of its cliques' sums (a chain a–b–c: {a, b}, {b, c}).
        "model:\n  controlled:\n    edges: [[0, 1], [1, 2]]\n    children:\n"
        "      - point: {center: [-1.1, 0, 0], radius: 1.6}\n"
        "      - line: {from: [-0.2, -0.8, 0.2], to: [0.2, 0.9, 0], radius: 1.2}\n"
        "      - point: {center: [1.1, 0.2, -0.3], radius: 1.7}",
        // Thin warped parts (surface radius 0.1): the warps' chord bounds must not step over
        // them.
        "model:\n  union:\n    - twist: {rate: 60, child: {line: {from: [0.6, -1.5, 0], to: "
        "[0.6, 1.5, 0], radius: 0.2}}}\n"
        "    - bend: {rate: 40, child: {line: {from: [-0.8, -1, 0.3], to: [-0.8, 1.5, 0.3], "
        "radius: 0.2}}}\n"
        "    - taper: {from: -1, to: 1, scale_from: 2, scale_to: 0.3, child: {blend: [{line: "
        "{from: [0.3, -1.5, 0.8], to: [0.3, 1.5, 0.8], radius: 0.2}}, {point: {center: [0, 0, "
        "-0.8], radius: 0.6}}]}}",
        // Warped blends: their terms are items of the part's sum, clipped to their warped
        // supports by marching; a thin line among them, and a bend bent past its cut.
        "model:\n  union:\n    - twist:\n        rate: 70\n        child: {blend: [{line: "
        "{from: [0.7, -1.5, 0], to: [0.7, 1.5, 0.2], radius: 0.2}}, {point: {center: [-0.5, "
        "0.3, 0.2], radius: 1.2}}, {line: {from: [0, -1, -0.6], to: [0, 1, -0.6], radius: "
        "0.9}}]}\n    - point: {center: [0, 2.2, 0], radius: 1.2}",
        "model:\n  union:\n    - bend:\n        rate: 80\n        child: {blend: [{line: "
        "{from: [-0.3, -3, 0], to: [-0.3, 3, 0], radius: 0.5}}, {point: {center: [0.4, 0, 0], "
        "radius: 1}}]}\n    - point: {center: [2.5, 0, 0], radius: 1.2}"));

// Points and lines under maps that are not similarities keep their polynomial form along rays,
// in their own space: the exact spans find the dense-sampled first hit, and each item's clipped
// support interval is where its field is non-zero.
TEST(PolynomialSpans, TermsUnderNonUniformMapsAreExact) {
    const Traced t(
        "model:\n  blend:\n"
        "    - transform: {scale: [1.5, 0.3, 1], child: {point: {center: [0, 0, 0], radius: 2}}}\n"
        "    - transform: {rotate: {axis: [1, 1, 0], degrees: 40}, scale: [0.5, 1.4, 1], "
        "child: {line: {from: [-1, -1, 0], to: [1, 1.5, 0.3], radius: 1.1}}}\n"
        "    - point: {center: [1.2, 0.4, 0], radius: 1.3}");
    size_t affine = 0;
    for (uint32_t i = 0; i < t.field.ItemCount(); ++i)
        affine += t.field.Kind(i) == CompiledField::ItemKind::AffineCapsule;
    ASSERT_EQ(affine, 2u);
    ASSERT_TRUE(t.spans.Applies(AllItems(t.field)));
    const int hits = ExpectExactFirstHits(t, 41, [&](const Ray& ray) {
        // The support interval of each item: its field vanishes outside and not inside.
        for (uint32_t item = 0; item < t.field.ItemCount(); ++item) {
            double t0 = 0, t1 = 20;
            const bool meets = t.field.ClipToSupport(item, ray, &t0, &t1);
            const std::vector<uint32_t> one = {item};
            for (int k = 0; k <= 400; ++k) {
                const double s = 20.0 * k / 400;
                const double f = t.field.Value(ray.At(s), one);
                const bool inside = meets && s > t0 + 1e-9 && s < t1 - 1e-9;
                const bool outside = !meets || s < t0 - 1e-9 || s > t1 + 1e-9;
                if (inside) {
                    EXPECT_GT(f, 0) << "item " << item << " t " << s;
                } else if (outside) {
                    EXPECT_EQ(f, 0) << "item " << item << " t " << s;
                }
            }
        }
    });
    EXPECT_GT(hits, 100);
}

// A poly-line with long segments is one capsule term per segment, its field the largest of
// theirs: spans over its segments are solved exactly, once per segment (and per choice of one
// segment of each poly-line where two meet), and find the dense-sampled first hit; a carving
// (negative) poly-line, whose field is the least of its segments', is segment-traced.
TEST(PolynomialSpans, PolylinesAreExactAsTheLargestOfTheirSegments) {
    const Traced t(
        "model:\n  blend:\n"
        "    - polyline: {points: [[-2, -1, 0], [-0.5, 1, 0.3], [0.5, -1, -0.2], [2, 1, 0]], "
        "radius: 1.2}\n"
        "    - polyline: {points: [[-1.5, 0, 1], [0, 0.3, -1], [1.5, 0, 1]], radius: 1}\n"
        "    - point: {center: [0, 1.6, 0], radius: 1.3}");
    std::map<uint32_t, int> segments;
    for (uint32_t i = 0; i < t.field.ItemCount(); ++i)
        if (const uint32_t g = t.field.PieceGroup(i)) ++segments[g];
    ASSERT_EQ(segments.size(), 2u);
    ASSERT_TRUE(t.spans.Applies(AllItems(t.field)));  // 3 × 2 choices
    EXPECT_GT(ExpectExactFirstHits(t, 43, [](const Ray&) {}), 100);
    const Traced carved(
        "model:\n  blend:\n    - point: {center: [0, 0, 0], radius: 3}\n"
        "    - polyline: {points: [[-2, 0, 0], [0, 0.5, 0], [2, 0, 0]], radius: 1, strength: "
        "-1}");
    EXPECT_FALSE(carved.spans.Applies(AllItems(carved.field)));
}

// A poly-line whose segments are short beside its radius stays one item: each point would be
// inside many segments' supports.
TEST(CompiledFieldItems, DensePolylinesStayOneItem) {
    std::string points;
    for (int i = 0; i <= 40; ++i) points += (i ? ", [" : "[") + std::to_string(0.1 * i) + ", 0, 0]";
    const Traced t("model: {polyline: {points: [" + points + "], radius: 1}}");
    ASSERT_EQ(t.field.ItemCount(), 1u);
    EXPECT_EQ(t.field.Kind(0), CompiledField::ItemKind::Primitive);
}

// A lone soft point of strength 1 at iso 0.5 has its surface at r = R/2 exactly (f(1/4) = 1/2):
// the exact intersector's hit is the ray's entry into that sphere to the documented accuracy,
// |F - T| < 1e-9 — so within 1e-9/|dF/dt| of it in t, dF/dt = f'(1/4)·2(x - c)·d for R = 1.
TEST(PolynomialSpans, ALonePointIsHitAtHalfItsRadius) {
    const Traced t("model: {point: {center: [0.3, -0.2, 0.1], radius: 1}}");
    const Vec3 c(0.3, -0.2, 0.1);
    const auto soft = [&](const Vec3& x) {
        const double s2 = LengthSquared(x - c);
        return 1 - 22.0 / 9 * s2 + 17.0 / 9 * s2 * s2 - 4.0 / 9 * s2 * s2 * s2;
    };
    const double slope = -22.0 / 9 + 34.0 / 9 / 4 - 12.0 / 9 / 16;  // f'(s) at s = 1/4
    RayTracer exact(t.field, Intersector::Polynomial, &t.spans);
    test::Rng rng(47);
    int hits = 0;
    for (int i = 0; i < 500; ++i) {
        const Vec3 origin = c + 5.0 * rng.UnitVector();
        const Ray ray{origin, glm::normalize(rng.InBall(c, 0.6) - origin)};
        // |o + t d - c| = 1/2, the nearer root.
        const Vec3 oc = origin - c;
        const double b = glm::dot(oc, ray.direction), disc = b * b - (glm::dot(oc, oc) - 0.25);
        const auto hit = exact.Intersect(ray, 0, 20);
        ASSERT_EQ(hit.has_value(), disc > 0) << "ray " << i;
        if (!hit || disc < 1e-6) continue;  // tangent rays: the root is ill-conditioned
        ++hits;
        const double root = -b - std::sqrt(disc);
        const double dFdt = std::abs(slope * 2 * glm::dot(ray.At(root) - c, ray.direction));
        EXPECT_LT(std::abs(soft(hit->point) - 0.5), 1e-9) << "ray " << i;
        EXPECT_NEAR(hit->t, root, 1e-9 / dFdt + 1e-12) << "ray " << i;
    }
    EXPECT_GT(hits, 300);
}

// Segment tracing on thin features whose surfaces lie where the kernel is steepest, so the
// local bounds are nearly tight and a step longer than they allow would jump the feature: a
// line of support radius 0.2 (a tube of radius 0.1), and a shell — a point of radius 2 carved
// by a strong negative one of radius 0.98, F ≥ T only for r from about 0.9 to 1. Rays cross
// them from every side; each hit is the dense-sampled first hit and F < T all along the ray
// before it (every step stayed outside).
class ThinFeature : public ::testing::TestWithParam<const char*> {};

TEST_P(ThinFeature, SegmentTracingNeverStepsOverIt) {
    const Traced t(GetParam());
    // Under a warp the default (polynomial) intersector segment-traces too, with chord steps.
    for (Intersector mode : {Intersector::Segment, Intersector::Polynomial}) {
        RayTracer segment(t.field, mode, &t.spans);
        test::Rng rng(53);
        int hits = 0;
        for (int i = 0; i < 400; ++i) {
            const Vec3 origin = 6.0 * rng.UnitVector();
            const Vec3 aim(rng.Uniform(-1.8, 1.8), rng.Uniform(-0.12, 0.12),
                           rng.Uniform(-0.12, 0.12));
            const Ray ray{origin, glm::normalize(aim - origin)};
            const auto expected = DenseFirstHit(*t.scene.model, t.scene.iso, ray, 12, 1e-4);
            const auto hit = segment.Intersect(ray, 0, 12);
            ASSERT_EQ(hit.has_value(), expected.has_value()) << "ray " << i;
            if (!hit) continue;
            ++hits;
            EXPECT_NEAR(hit->t, *expected, 2e-6 * t.field.Size()) << "ray " << i;
            for (int k = 0; k < 2000; ++k) {
                const double s = hit->t * k / 2000.0;
                ASSERT_LT(t.scene.model->Value(ray.At(s)), t.scene.iso)
                    << "ray " << i << " t " << s;
            }
        }
        EXPECT_GT(hits, 200);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, ThinFeature,
    ::testing::Values(
        "model: {blend: [{line: {from: [-2, 0, 0], to: [2, 0, 0], radius: 0.2}}, "
        "{point: {center: [0, 2.5, 0], radius: 1}}]}",
        "model: {blend: [{point: {center: [0, 0, 0], radius: 2}}, {point: {center: "
        "[0, 0, 0], radius: 0.98, strength: -3}}]}",
        // The same under warps: a tube under a taper, the shell under a twist and a bend.
        "model: {taper: {from: -1, to: 1, scale_from: 1.3, scale_to: 0.8, child: {blend: [{line: "
        "{from: [-2, 0, 0], to: [2, 0, 0], radius: 0.2}}, {point: {center: [0, 2.5, 0], radius: "
        "1}}]}}}",
        "model: {twist: {rate: 50, child: {blend: [{point: {center: [0, 0, 0], radius: 2}}, "
        "{point: {center: [0, 0, 0], radius: 0.98, strength: -3}}]}}}",
        "model: {bend: {rate: 20, child: {blend: [{point: {center: [0, 0, 0], radius: 2}}, "
        "{point: {center: [0, 0, 0], radius: 0.98, strength: -3}}]}}}"));

// Rings (circles with a polynomial profile) are traced by chord steps: each step bounds the
// circle's term by the cubic of a quadratic below its s = r²/R² (render/ring_term.h) beside the
// capsule terms' polynomials, a poly-line's segments as the largest of theirs. Rays from every
// side, half aimed at points near the surface: the dense-sampled first hit, and F < T all along
// the ray before it (and shadow rays occluded just where a hit is). A ring with a poly-line
// helix winding through its support; a thin ring;
// a spindle ring, whose support holds its axis (steps across the axis fall back to Lipschitz
// steps); a carving ring (no chord bounds); a ring beside a twisted poly-line (warped segments).
class RingTracing : public ::testing::TestWithParam<std::string> {};

std::string Helix(int points, double radius) {
    std::string s = "{polyline: {radius: " + std::to_string(radius) + ", points: [";
    for (int i = 0; i < points; ++i) {
        const double a = 2 * Pi * i / (points - 1), b = 5 * a;
        const double rho = 1.5 + 0.45 * std::cos(b);
        s += (i ? ", [" : "[") + std::to_string(rho * std::cos(a)) + ", " +
             std::to_string(0.45 * std::sin(b)) + ", " + std::to_string(rho * std::sin(a)) + "]";
    }
    return s + "]}}";
}

TEST_P(RingTracing, FindsTheDenseFirstHit) {
    const Traced t(GetParam());
    const Box box = t.scene.model->SupportBox();
    test::Rng rng(71);
    std::vector<Ray> rays;
    std::vector<std::optional<double>> expected;
    for (int i = 0; i < 240; ++i) {
        const Vec3 origin = box.Center() + 6.0 * rng.UnitVector();
        Vec3 aim = rng.InBox(box);
        for (int tries = 0; i % 2 == 0 && tries < 100000; ++tries) {
            if (std::abs(t.scene.model->Value(aim) - t.scene.iso) < 0.05) break;
            aim = rng.InBox(box);
        }
        rays.push_back({origin, glm::normalize(aim - origin)});
        expected.push_back(DenseFirstHit(*t.scene.model, t.scene.iso, rays.back(), 14, 5e-4));
    }
    for (Intersector mode : {Intersector::Polynomial, Intersector::Segment}) {
        RayTracer tracer(t.field, mode, &t.spans);
        int hits = 0;
        for (size_t i = 0; i < rays.size(); ++i) {
            const auto hit = tracer.Intersect(rays[i], 0, 14);
            ASSERT_EQ(hit.has_value(), expected[i].has_value())
                << "ray " << i << " mode " << static_cast<int>(mode);
            // Shadow rays stop at any point inside, but only where there is one.
            EXPECT_EQ(tracer.Occluded(rays[i], 0, 14), hit.has_value()) << "ray " << i;
            if (!hit) continue;
            ++hits;
            EXPECT_FALSE(tracer.Occluded(rays[i], 0, 0.999 * hit->t)) << "ray " << i;
            EXPECT_NEAR(hit->t, *expected[i], 2e-6 * t.field.Size())
                << "ray " << i << " mode " << static_cast<int>(mode);
            for (int k = 0; k < 1000; ++k) {
                const double s = hit->t * k / 1000.0;
                ASSERT_LT(t.scene.model->Value(rays[i].At(s)), t.scene.iso)
                    << "ray " << i << " t " << s;
            }
        }
        EXPECT_GE(hits, 100) << static_cast<int>(mode);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, RingTracing,
    ::testing::Values(
        "model: {blend: [{circle: {center: [0, 0, 0], normal: [0, 1, 0.4], circle_radius: 1.5, "
        "radius: 0.8}}, " +
            Helix(61, 0.35) + "]}",
        "model: {blend: [{circle: {center: [0, 0, 0], normal: [0.3, 1, 0], circle_radius: 1.6, "
        "radius: 0.2}}, {point: {center: [0, 0.6, 0], radius: 1.2}}]}",
        "model: {blend: [{circle: {center: [0, 0, 0], normal: [0, 0, 1], circle_radius: 0.4, "
        "radius: 1.1}}, {line: {from: [0, 0, -1.5], to: [0, 0, 1.5], radius: 0.5}}]}",
        "model: {blend: [{point: {center: [0, 0, 0], radius: 2.2}}, {circle: {center: [0, 0, 0], "
        "normal: [0, 1, 0], circle_radius: 1.2, radius: 0.7, strength: -1.5}}]}",
        "model: {blend: [{circle: {center: [0, 0, 0], normal: [0, 1, 0], circle_radius: 1.5, "
        "radius: 0.8}}, {twist: {rate: 40, child: " +
            Helix(41, 0.35) + "}}]}"));

// Sphere tracing crawls where a ray grazes a surface (steps of (T - F)/L with the global L): after
// its step budget the ray is finished by segment tracing, counted, and hits what segment
// tracing hits.
TEST(RayTracer, SphereTracingIsBoundedPerRay) {
    // A ray along a line's surface, just outside it (r = 0.5 is the surface): every sphere step
    // is the least step, so unbounded it would take about a million; then it meets a ball.
    const Traced t(
        "model: {blend: [{line: {from: [-2, 0, 0], to: [2, 0, 0], radius: 1}}, "
        "{point: {center: [3.5, 0.5, 0], radius: 1}}]}");
    RayTracer sphere(t.field, Intersector::Sphere), segment(t.field, Intersector::Segment);
    int hits = 0;
    for (double miss : {1e-7, 1e-6, 1e-5}) {
        const Ray ray{{-3, 0.5 + miss, 0}, {1, 0, 0}};
        const auto a = sphere.Intersect(ray, 0, 20), b = segment.Intersect(ray, 0, 20);
        ASSERT_EQ(a.has_value(), b.has_value()) << miss;
        if (a) {
            ++hits;
            EXPECT_NEAR(a->t, b->t, 2e-6 * t.field.Size()) << miss;
        }
        EXPECT_LE(sphere.LastSteps(), RayTracer::SphereStepBudget + segment.LastSteps() + 100)
            << miss;
    }
    EXPECT_EQ(hits, 3);
    EXPECT_EQ(sphere.SphereFallbacks(), 3u);
    EXPECT_EQ(segment.SphereFallbacks(), 0u);
}

// Past its step budget a query marches the rest of the ray in even steps: still the first hit
// (refined exactly), counted, and bounded in evaluations.
TEST(RayTracer, PastItsStepBudgetARayIsMarchedAndCounted) {
    // Segment tracing, and chord steps (the polynomial intersector under a twist).
    for (const char* model :
         {"model: {blend: [{circle: {center: [0, 0, 0], normal: [0, 1, 0], circle_radius: 1.5, "
          "radius: 1}}, {point: {center: [0, 0.6, 0], radius: 1.4}}]}",
          "model: {twist: {rate: 40, child: {blend: [{line: {from: [-1.2, -0.5, 0], to: [1.2, "
          "0.5, 0], radius: 1}}, {point: {center: [0, 0.6, 0], radius: 1.4}}]}}}"}) {
        const Traced t(model);
        RayTracer tracer(t.field, Intersector::Polynomial, &t.spans);
        // One step: most rays need more (a hit under the twist takes a chord and F's values
        // between the bounds' roots).
        constexpr int Budget = 1;
        tracer.SetStepBudget(Budget);
        test::Rng rng(11);
        int hits = 0;
        for (int i = 0; i < 200; ++i) {
            const Vec3 origin = 5.0 * rng.UnitVector();
            const Ray ray{origin, glm::normalize(rng.InBall(Vec3(0, 0, 0), 1.6) - origin)};
            const auto expected = DenseFirstHit(*t.scene.model, t.scene.iso, ray, 10);
            const auto hit = tracer.Intersect(ray, 0, 10);
            ASSERT_EQ(hit.has_value(), expected.has_value()) << model << " ray " << i;
            const double rayLength = 2 * std::sqrt(3.0) * t.field.Size();
            EXPECT_LE(tracer.LastSteps(), Budget + rayLength / tracer.MarchStep() + 2 + 100)
                << "ray " << i;
            if (!hit) continue;
            ++hits;
            EXPECT_NEAR(hit->t, *expected, 1e-5) << model << " ray " << i;
        }
        EXPECT_GT(hits, 50);
        EXPECT_GT(tracer.BudgetFallbacks(), 100u) << model;
    }
    const Traced t(
        "model: {blend: [{circle: {center: [0, 0, 0], normal: [0, 1, 0], circle_radius: 1.5, "
        "radius: 1}}, {point: {center: [0, 0.6, 0], radius: 1.4}}]}");
    test::Rng rng(12);
    // A ray leaving a lone ball (radius 2: the surface is at 1) from its centre.
    const Traced ball("model: {point: {center: [0, 0, 0], radius: 2}}");
    RayTracer leaving(ball.field, Intersector::Segment);
    leaving.SetStepBudget(1);
    const auto exit = leaving.Exit({{0, 0, 0}, {1, 0, 0}}, 0, 10);
    ASSERT_TRUE(exit.has_value());
    EXPECT_NEAR(*exit, 1.0, 1e-6);
    EXPECT_EQ(leaving.BudgetFallbacks(), 1u);
    // The default budget is not reached by ordinary rays.
    RayTracer plain(t.field, Intersector::Segment);
    for (int i = 0; i < 200; ++i) {
        const Vec3 origin = 5.0 * rng.UnitVector();
        plain.Intersect({origin, glm::normalize(rng.InBall(Vec3(0, 0, 0), 1.6) - origin)}, 0, 10);
    }
    EXPECT_EQ(plain.BudgetFallbacks(), 0u);
}

// Windows follow the typical support; a ray inside one support 10^5 times larger (or inside its
// box, outside the support) lengthens them while nothing changes, so it costs windows in the
// log of its length: it used to take one per typical support, 10^5 here.
TEST(RayTracer, ARayThroughAHugeSupportTakesFewWindows) {
    std::string yaml = "model: {blend: [{point: {center: [0, 0, 0], radius: 100000}}";
    for (int i = 0; i < 9; ++i)
        yaml +=
            ", {point: {center: [" + std::to_string(20000 * (i - 4)) + ", 30000, 0], radius: 1}}";
    const Traced t(yaml + "]}");
    for (Intersector mode : {Intersector::Polynomial, Intersector::Segment}) {
        RayTracer tracer(t.field, mode, &t.spans);
        // Through the ball's surface (at 50 000), and through the box's corner, missing it.
        const auto hit = tracer.Intersect({{0, 0, 300000}, {0, 0, -1}}, 0, 1e6);
        ASSERT_TRUE(hit.has_value());
        EXPECT_NEAR(hit->t, 250000, 1e-6 * t.field.Size());
        EXPECT_LT(tracer.LastWindows(), 100);
        EXPECT_LT(tracer.LastSteps(), 100);
        const Vec3 corner(95000, -95000, 300000);
        EXPECT_FALSE(tracer.Intersect({corner, {0, 0, -1}}, 0, 1e6).has_value());
        EXPECT_LT(tracer.LastWindows(), 100);
    }
}

TEST(RayTracer, ARayStartingInsideTheSurfaceHitsAtOnce) {
    const Traced t(
        "model: {blend: [{point: {center: [0, 0, 0], radius: 2}}, {point: {center: "
        "[0.8, 0, 0], radius: 2}}]}");
    for (Intersector mode : {Intersector::Polynomial, Intersector::Segment}) {
        RayTracer tracer(t.field, mode, &t.spans);
        const auto hit = tracer.Intersect({{0.3, 0.2, 0}, {0, 0, 1}}, 0, 10);
        ASSERT_TRUE(hit.has_value());
        EXPECT_EQ(hit->t, 0);
    }
}

TEST(RayTracer, ARayStartingInsideASupportSeesTheFieldThere) {
    // Rays that start inside the supports, outside the surface (as shadow rays do), towards a
    // second ball: the first hit is the dense-sampled one.
    const Traced t(
        "model: {blend: [{point: {center: [0, 0, 0], radius: 2}}, {point: {center: "
        "[0, 0, 2.2], radius: 1.2}}]}");
    test::Rng rng(5);
    for (Intersector mode : {Intersector::Polynomial, Intersector::Segment}) {
        RayTracer tracer(t.field, mode, &t.spans);
        for (int i = 0; i < 100; ++i) {
            const Vec3 origin = rng.InBall(Vec3(0, 0, 0), 1.9);
            if (t.scene.model->Value(origin) >= t.scene.iso) continue;
            const Ray ray{origin, glm::normalize(rng.InBall(Vec3(0, 0, 2.2), 0.7) - origin)};
            const auto expected = DenseFirstHit(*t.scene.model, t.scene.iso, ray, 10);
            const auto hit = tracer.Intersect(ray, 0, 10);
            ASSERT_EQ(hit.has_value(), expected.has_value()) << "ray " << i;
            if (hit) {
                EXPECT_NEAR(hit->t, *expected, 1e-5) << "ray " << i;
            }
        }
    }
}

}  // namespace
}  // namespace blobtex
