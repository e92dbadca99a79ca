// `repeat` instances its child under step^i; checked against the same model written out by
// hand as nested transforms (the tree composing the steps itself), and in a controlled blend
// whose `neighbours: chain` blends each copy with the next only.
#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/blobtree/compiled_field.h"
#include "blobtex/blobtree/controlled_blend.h"
#include "blobtex/blobtree/primitive.h"
#include "blobtex/io/scene.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

const char* const Step =
    "{translate: [0.7, 0.2, 0], rotate: {axis: [0.2, 1, 0.1], degrees: 33}, "
    "scale: [1.1, 1.1, 1.1]}";
const char* const Child =
    "{blend: [{cone: {name: arm, from: [1, 0, 0], to: [2, 0.5, 0], radius_from: 0.8, "
    "radius_to: 0.4}}, {point: {name: knob, center: [2, 0.5, 0], radius: 0.7}}]}";

// Copy i written by hand: i transforms by the step, nested around the child.
std::string ByHand(int count) {
    std::string yaml = "model:\n  blend:\n";
    for (int i = 0; i < count; ++i) {
        std::string node = Child;
        const std::string suffix = "." + std::to_string(i);
        for (const char* name : {"name: arm", "name: knob"}) {
            const size_t at = node.find(name);
            node.insert(at + std::string(name).size(), suffix);
        }
        for (int k = 0; k < i; ++k) {
            std::string step = Step;
            step.pop_back();  // the closing brace: the child goes inside
            node = "{transform: " + step + ", child: " + node + "}}";
        }
        yaml += "    - " + node + "\n";
    }
    return yaml;
}

TEST(Repeat, MatchesTheSameModelWrittenOutByHand) {
    const int count = 7;
    const Scene repeated = ParseScene("model: {repeat: {count: " + std::to_string(count) +
                                          ", step: " + Step + ", child: " + Child + "}}\n",
                                      "<repeat>", ".");
    const Scene hand = ParseScene(ByHand(count), "<hand>", ".");
    ASSERT_EQ(repeated.primitives.size(), 2u * count);
    ASSERT_EQ(hand.primitives.size(), 2u * count);
    for (size_t i = 0; i < repeated.primitives.size(); ++i)
        EXPECT_EQ(repeated.primitives[i]->Name(), hand.primitives[i]->Name());
    EXPECT_EQ(repeated.primitives[2]->Name(), "arm.1");
    // (The boxes differ: nested transforms bound a box of a box; step^i bounds the child's.)
    const Box box = repeated.model->SupportBox();
    test::Rng rng(11);
    int inside = 0;
    for (int i = 0; i < 5000; ++i) {
        const Vec3 p = rng.InBox(box);
        const FieldSample a = repeated.model->Sample(p), b = hand.model->Sample(p);
        EXPECT_NEAR(a.value, b.value, 1e-12) << p;
        EXPECT_LT(glm::length(a.gradient - b.gradient), 1e-10) << p;
        inside += b.value > hand.iso;
    }
    EXPECT_GT(inside, 50);  // the points test the surface, not empty space
}

TEST(Repeat, InAControlledChainEachCopyBlendsWithItsNeighboursOnly) {
    // Five balls in a row, spaced so that each overlaps the next and the one after: the chain
    // sums neighbours, and copy 0 and copy 2 meet as a union.
    const Scene s = ParseScene(
        "model:\n  controlled:\n    neighbours: chain\n    children:\n"
        "      - repeat: {count: 5, step: {translate: [1, 0, 0]}, child: {point: {name: b, "
        "center: [0, 0, 0], radius: 2.2}}}\n",
        "<chain>", ".");
    const auto* blend = dynamic_cast<const ControlledBlend*>(s.model.get());
    ASSERT_NE(blend, nullptr);
    const std::vector<std::vector<size_t>> chain = {{0, 1}, {1, 2}, {2, 3}, {3, 4}};
    EXPECT_EQ(blend->Cliques(), chain);
    // Between copies 0 and 1 (x = 0.5): F = F_0 + F_1, not F_0 + F_1 + F_2.
    const Vec3 p(0.5, 0.3, 0);
    const double f0 = s.primitives[0]->Value(p), f1 = s.primitives[1]->Value(p - Vec3(1, 0, 0)),
                 f2 = s.primitives[2]->Value(p - Vec3(2, 0, 0));
    EXPECT_GT(f2, 0);  // copy 2 reaches here, but does not blend
    EXPECT_NEAR(s.model->Value(p), f0 + f1, 1e-12);
    // reach 2 blends copies two apart too.
    const Scene wide = ParseScene(
        "model:\n  controlled:\n    neighbours: chain\n    reach: 2\n    children:\n"
        "      - repeat: {count: 5, step: {translate: [1, 0, 0]}, child: {point: {center: [0, "
        "0, 0], radius: 2.2}}}\n",
        "<wide>", ".");
    EXPECT_NEAR(wide.model->Value(p), f0 + f1 + f2, 1e-12);
    // A ring closes the chain.
    const Scene ring = ParseScene(
        "model:\n  controlled:\n    neighbours: ring\n    children:\n"
        "      - repeat: {count: 4, child: {point: {center: [0, 0, 0], radius: 1}}}\n",
        "<ring>", ".");
    EXPECT_EQ(dynamic_cast<const ControlledBlend&>(*ring.model).Cliques(),
              (std::vector<std::vector<size_t>>{{0, 1}, {0, 3}, {1, 2}, {2, 3}}));
}

TEST(Repeat, AControlledChainIsContinuousAlongTheSequence) {
    // F = max over the chain's cliques of their sums: continuous, so along any line its steps
    // shrink with the step (a jump where the active clique changes would not).
    const Scene s = ParseScene(
        "model:\n  controlled:\n    neighbours: chain\n    children:\n"
        "      - repeat: {count: 6, step: {translate: [0.9, 0.1, 0], scale: 1.05}, child: {point: "
        "{center: [0, 0, 0], radius: 2}}}\n",
        "<chain>", ".");
    const auto largestStep = [&](int n) {
        double largest = 0, last = s.model->Value(Vec3(-1, 0.3, 0.2));
        for (int i = 1; i <= n; ++i) {
            const double v = s.model->Value(Vec3(-1 + 7.0 * i / n, 0.3, 0.2));
            largest = std::max(largest, std::abs(v - last));
            last = v;
        }
        return largest;
    };
    const double coarse = largestStep(1000), fine = largestStep(2000);
    EXPECT_GT(coarse, 0);
    EXPECT_LT(fine, 0.6 * coarse);  // halves with the step: no jump
    EXPECT_LT(coarse, 0.01);
}

TEST(Repeat, NamesInsideNestedRepeatsCarryEveryIndex) {
    const Scene s = ParseScene(
        "model: {repeat: {count: 2, child: {repeat: {count: 3, step: {translate: [1, 0, 0]}, "
        "child: {point: {name: p, center: [0, 0, 0], radius: 1}}}}}}\n",
        "<nested>", ".");
    ASSERT_EQ(s.primitives.size(), 6u);
    EXPECT_EQ(s.primitives[0]->Name(), "p.0.0");
    EXPECT_EQ(s.primitives[5]->Name(), "p.1.2");
}

TEST(Repeat, RegionsInsideARepeatAreOnePerCopy) {
    const Scene s = ParseScene(
        "model: {repeat: {count: 3, step: {translate: [4, 0, 0]}, child: {blend: {name: w, "
        "mapping: zonenschein-global, children: [{point: {center: [0, 0, 0], radius: 1}}]}}}}\n",
        "<regions>", ".");
    ASSERT_EQ(s.regions.size(), 3u);
    EXPECT_EQ(s.regions[2].name, "w.2");
    EXPECT_EQ(s.regions[2].primitives.size(), 1u);
}

}  // namespace
}  // namespace blobtex
