// The BVH against brute force over every box, with boxes of one size and with a few far larger
// ones among them (split off at the root), empty boxes included.
#include "blobtex/math/bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "testutil/testutil.h"

namespace blobtex {
namespace {

std::vector<Box> RandomBoxes(test::Rng& rng, int n, int large) {
    std::vector<Box> boxes;
    for (int i = 0; i < n; ++i) {
        if (i % 17 == 5) {
            boxes.push_back(Box::Empty());
            continue;
        }
        const Vec3 c = rng.InBox(Box{Vec3(-4), Vec3(4)});
        const double r = i < large ? rng.Uniform(3, 5) : rng.Uniform(0.2, 0.6);
        boxes.push_back(Box::Around(c, r));
    }
    return boxes;
}

void ExpectSameItems(std::vector<uint32_t> got, std::vector<uint32_t> expected) {
    std::sort(got.begin(), got.end());
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(got, expected);
}

TEST(Bvh, AnswersAsBruteForceDoes) {
    for (const int large : {0, 1, 3}) {
        test::Rng rng(41 + large);
        const std::vector<Box> boxes = RandomBoxes(rng, 300, large);
        const Bvh bvh(boxes);
        for (int q = 0; q < 300; ++q) {
            const Vec3 origin = 9.0 * rng.UnitVector();
            const Ray ray{origin, glm::normalize(rng.InBox(Box{Vec3(-3), Vec3(3)}) - origin)};
            const Vec3 inv(1 / ray.direction.x, 1 / ray.direction.y, 1 / ray.direction.z);
            const double tMin = rng.Uniform(0, 8), tMax = tMin + rng.Uniform(0.5, 6);
            std::vector<Bvh::Crossing> crossings;
            bvh.Query(ray, inv, tMin, tMax, crossings);
            std::vector<uint32_t> got, expected;
            for (const Bvh::Crossing& c : crossings) got.push_back(c.item);
            double first = std::numeric_limits<double>::infinity();
            for (uint32_t i = 0; i < boxes.size(); ++i) {
                double t0, t1;
                if (boxes[i].IsEmpty() ||
                    !IntersectBox(boxes[i], ray.origin, inv, tMin, tMax, &t0, &t1))
                    continue;
                expected.push_back(i);
                first = std::min(first, t0);
            }
            ExpectSameItems(got, expected);
            EXPECT_EQ(bvh.NextEntry(ray, inv, tMin, tMax), first) << "query " << q;

            const Vec3 p = rng.InBox(Box{Vec3(-5), Vec3(5)});
            std::vector<uint32_t> containing, overlapping;
            bvh.Containing(p, containing);
            const Box around = Box::Around(p, 0.7);
            bvh.Overlapping(around, overlapping);
            std::vector<uint32_t> contains, overlaps;
            uint32_t nearest = Bvh::NoItem;
            double nearestSq = std::numeric_limits<double>::infinity();
            for (uint32_t i = 0; i < boxes.size(); ++i) {
                if (boxes[i].IsEmpty()) continue;
                if (Bvh::BoxDistanceSq(boxes[i], p) == 0) contains.push_back(i);
                if (Bvh::BoxDistanceSq(boxes[i], around) == 0) overlaps.push_back(i);
                // A distance of its own: to the box's centre.
                const double dSq = LengthSquared(boxes[i].Center() - p);
                if (dSq < nearestSq) nearestSq = dSq, nearest = i;
            }
            ExpectSameItems(containing, contains);
            ExpectSameItems(overlapping, overlaps);
            const auto [item, dSq] = bvh.Nearest(
                p, [&](uint32_t i) { return LengthSquared(boxes[i].Center() - p); },
                std::numeric_limits<double>::infinity());
            EXPECT_EQ(item, nearest) << "query " << q;
            EXPECT_EQ(dSq, nearestSq);
        }
    }
}

}  // namespace
}  // namespace blobtex
