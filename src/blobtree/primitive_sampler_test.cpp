#include "blobtex/blobtree/primitive_sampler.h"

#include <gtest/gtest.h>

#include "testutil/testutil.h"
#include "testutil/trees.h"

namespace blobtex {
namespace {

// The inline samplers are a second implementation of eq. 1 and 2 for points and lines; they
// must agree with Primitive::Sample (and fall back to it for everything else).
TEST(PrimitiveSampler, AgreesWithPrimitiveSampleForEveryKernelAndSkeleton) {
    const test::Model s(
        test::Blend(test::Point({0.1, 0.2, 0.3}, 1.5, {.strength = 1.3}),
                    test::Line({-1, 0, 0}, {1, 0.5, 0.2}, 1.2),
                    test::Line({0, -1, 0}, {0, 1, 1}, 0.9, {.kernel = "cubic"}),
                    test::Point({0, 0, 1}, 1.2, {.kernel = "blinn", .blobbiness = 3}),
                    test::Cone({0, -1, 0}, {0.3, 1.5, 0}, 1.6, 0.6)));
    test::Rng rng(12);
    const Box box = s.model->SupportBox();
    for (const Primitive* p : s.primitives) {
        const PrimitiveSampler sampler(*p);
        for (int i = 0; i < 2000; ++i) {
            const Vec3 x = rng.InBox(box);
            const FieldSample a = sampler.Sample(x), b = p->Sample(x);
            ASSERT_NEAR(a.value, b.value, 1e-13) << p->Kind() << " " << x;
            ASSERT_LT(glm::length(a.gradient - b.gradient), 1e-12) << p->Kind() << " " << x;
            const SkeletonQuery qa = sampler.Closest(x), qb = p->GetSkeleton().Closest(x);
            ASSERT_LT(glm::length(qa.closest - qb.closest), 1e-12) << p->Kind() << " " << x;
            ASSERT_NEAR(qa.distance, qb.distance, 1e-12);
            ASSERT_NEAR(qa.param, qb.param, 1e-12);
            ASSERT_EQ(qa.supportRadius, qb.supportRadius);
        }
    }
    // Points and lines with cubic profiles are inline; the Blinn point and the cone are not
    // (their Primitive::Sample counts itself).
    EXPECT_TRUE(PrimitiveSampler(*s.primitives[0]).Inline());
    EXPECT_TRUE(PrimitiveSampler(*s.primitives[2]).Inline());
    EXPECT_FALSE(PrimitiveSampler(*s.primitives[3]).Inline());
    EXPECT_FALSE(PrimitiveSampler(*s.primitives[4]).Inline());
}

}  // namespace
}  // namespace blobtex
