#include "blobtex/core/flat_key_map.h"

#include <gtest/gtest.h>

#include <map>

namespace blobtex {
namespace {

// Against std::map on random keys (many sharing their low bits, so that probes run long):
// every key inserted is found with its first value, every other key is absent, a second
// insert keeps the first value, and the table grows past many doublings.
TEST(FlatKeyMap, AgreesWithAnOrderedMap) {
    FlatKeyMap<int> flat;
    std::map<uint64_t, int> reference;
    uint64_t state = 3;
    for (int i = 0; i < 5000; ++i) {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;  // Knuth's LCG
        const uint64_t key = ((state >> 40) << 12 | static_cast<uint64_t>(i % 3)) + 1;
        const int stored = flat.Insert(key, i);
        const auto [it, inserted] = reference.try_emplace(key, i);
        EXPECT_EQ(stored, it->second);
        (void)inserted;
    }
    EXPECT_EQ(flat.Size(), reference.size());
    for (const auto& [key, value] : reference) {
        const int* found = flat.Find(key);
        ASSERT_NE(found, nullptr);
        EXPECT_EQ(*found, value);
    }
    for (uint64_t key = 1; key < 5000; key += 7) {
        if (!reference.count(key)) {
            EXPECT_EQ(flat.Find(key), nullptr);
        }
    }
    EXPECT_EQ(FlatKeyMap<int>().Find(42), nullptr);
}

}  // namespace
}  // namespace blobtex
