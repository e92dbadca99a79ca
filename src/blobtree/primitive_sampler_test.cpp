#include "blobtex/blobtree/primitive_sampler.h"

#include <gtest/gtest.h>

#include "blobtex/io/scene.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

// The inline samplers are a second implementation of eq. 1 and 2 for points and lines; they
// must agree with Primitive::Sample (and fall back to it for everything else).
TEST(PrimitiveSampler, AgreesWithPrimitiveSampleForEveryKernelAndSkeleton) {
    const Scene s = ParseScene(
        "model:\n  blend:\n"
        "    - point: {center: [0.1, 0.2, 0.3], radius: 1.5, strength: 1.3}\n"
        "    - line: {from: [-1, 0, 0], to: [1, 0.5, 0.2], radius: 1.2}\n"
        "    - line: {from: [0, -1, 0], to: [0, 1, 1], radius: 0.9, kernel: cubic}\n"
        "    - point: {center: [0, 0, 1], radius: 1.2, kernel: blinn, blobbiness: 3}\n"
        "    - cone: {from: [0, -1, 0], to: [0.3, 1.5, 0], radius_from: 1.6, radius_to: 0.6}\n",
        "<test>", ".");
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
