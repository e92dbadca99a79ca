#include "blobtex/core/thread_clock.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace blobtex {
namespace {

// The clock counts the thread's own work and not its sleep: a busy loop advances it, a
// sleep of 50 ms advances it by far less.
TEST(ThreadClock, CountsWorkNotSleep) {
    const double start = ThreadCpuSeconds();
    volatile double sink = 0;
    while (ThreadCpuSeconds() - start < 0.02) sink = sink + 1;
    const double afterWork = ThreadCpuSeconds();
    EXPECT_GE(afterWork - start, 0.02);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_LT(ThreadCpuSeconds() - afterWork, 0.025);
}

}  // namespace
}  // namespace blobtex
