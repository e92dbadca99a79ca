#include "blobtex/core/memory_guard.h"

#include <gtest/gtest.h>

#include "blobtex/core/error.h"

namespace blobtex {
namespace {

// On Linux /proc/meminfo says what is available: a real, positive figure below 2^50 bytes.
TEST(MemoryGuard, KnowsWhatTheMachineHasAvailable) {
    const std::optional<uint64_t> available = AvailableMemoryBytes();
    ASSERT_TRUE(available.has_value());
    EXPECT_GT(*available, 0u);
    EXPECT_LT(*available, uint64_t{1} << 50);
}

TEST(MemoryGuard, RefusesWhatCannotFitAndAllowsWhatCan) {
    EXPECT_NO_THROW(CheckMemoryFor(1 << 20, "a small buffer"));
    EXPECT_FALSE(MemoryShortfall(1 << 20).has_value());
    try {
        CheckMemoryFor(uint64_t{1} << 60, "a 2^60-byte buffer");
        FAIL() << "not refused";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind("a 2^60-byte buffer needs about 1152921504.6 GB, more than the ", 0),
                  0u)
            << what;
        EXPECT_NE(what.find(" available to this process"), std::string::npos) << what;
    }
}

TEST(MemoryGuard, SizesReadAsPeopleWriteThem) {
    EXPECT_EQ(ReadableBytes(640'000'000), "640 MB");
    EXPECT_EQ(ReadableBytes(3'840'000'000), "3.8 GB");
    EXPECT_EQ(ReadableBytes(10), "1 MB");
}

}  // namespace
}  // namespace blobtex
