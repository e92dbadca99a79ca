#include "blobtex/math/polynomial.h"

#include <gtest/gtest.h>

namespace blobtex {
namespace {

TEST(RealRootsIn, FindsEveryRootOfAFactoredQuartic) {
    // (t - 0.1)(t - 0.35)(t - 0.6)(t - 2) expanded.
    const double r[4] = {0.1, 0.35, 0.6, 2};
    std::vector<double> c = {1};
    for (double root : r) {
        std::vector<double> next(c.size() + 1, 0);
        for (size_t i = 0; i < c.size(); ++i) {
            next[i + 1] += c[i];
            next[i] -= root * c[i];
        }
        c = next;
    }
    const auto roots = RealRootsIn(c, 0, 1);
    ASSERT_EQ(roots.size(), 3u);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(roots[i], r[i], 1e-12);
}

TEST(RealRootsIn, DoubleRootAndNoRoot) {
    EXPECT_EQ(RealRootsIn({0.25, -1, 1}, 0, 1).size(), 1u);  // (t - 0.5)²
    EXPECT_TRUE(RealRootsIn({1, 0, 1}, -5, 5).empty());      // t² + 1
    EXPECT_TRUE(RealRootsIn({3}, 0, 1).empty());
}

}  // namespace
}  // namespace blobtex
