// eq. 3: attributes are the field-weighted mean of the primitives' attributes.
#include "blobtex/attrib/attribute.h"

#include <gtest/gtest.h>

#include "blobtex/field/soft_object_kernel.h"
#include "testutil/trees.h"

namespace blobtex {
namespace {

using namespace test;

const Vec3 Yellow(1, 1, 0), Blue(0, 0, 1);

TEST(InterpolateAttributes, TheMidpointOfTwoEqualPointsIsTheMeanColour) {  // Figure 2
    const auto blend =
        Blend(Point({-0.6, 0, 0}, 2, {.color = Yellow}), Point({0.6, 0, 0}, 2, {.color = Blue}));
    const Attributes a = InterpolateAttributes(AttributeWeights(*blend, Vec3(0, 0, 0)));
    EXPECT_NEAR(a.color.x, 0.5, 1e-12);
    EXPECT_NEAR(a.color.y, 0.5, 1e-12);
    EXPECT_NEAR(a.color.z, 0.5, 1e-12);
}

TEST(InterpolateAttributes, ColourFollowsTheStrengthWeightedFields) {
    const auto blend = Blend(Point({-0.6, 0, 0}, 2, {.strength = 1.5, .color = Yellow}),
                             Point({0.6, 0, 0}, 1.8, {.color = Blue}));
    const Vec3 p(0.2, 0.3, -0.1);
    const SoftObjectKernel soft;
    const double f1 = 1.5 * soft.Value(glm::length(p - Vec3(-0.6, 0, 0)), 2);
    const double f2 = soft.Value(glm::length(p - Vec3(0.6, 0, 0)), 1.8);
    const Vec3 expected = (f1 * Yellow + f2 * Blue) / (f1 + f2);
    const Attributes a = InterpolateAttributes(AttributeWeights(*blend, p));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.color[k], expected[k], 1e-14);
}

TEST(InterpolateAttributes, NoContributionGivesTheDefaults) {
    const auto blend = Blend(Point({0, 0, 0}, 1, {.color = Yellow}));
    const Attributes a = InterpolateAttributes(AttributeWeights(*blend, Vec3(3, 0, 0)));
    EXPECT_EQ(a.color, Attributes{}.color);
}

}  // namespace
}  // namespace blobtex
