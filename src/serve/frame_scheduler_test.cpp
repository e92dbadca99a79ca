#include "blobtex/serve/frame_scheduler.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace blobtex {
namespace {

using namespace std::chrono_literals;

// A newer request cancels the running work and overtakes the waiting ones; past the bound,
// requests are refused at once.
TEST(FrameScheduler, TheNewestRequestWins) {
    FrameScheduler frames(2);
    std::atomic<bool> running{false}, sawCancel{false};
    std::thread first([&] {
        const auto outcome = frames.Run([&](const std::function<bool()>& cancelled) {
            running = true;
            while (!cancelled()) std::this_thread::sleep_for(1ms);
            sawCancel = true;
            std::this_thread::sleep_for(200ms);  // until the second waiter has come in too
        });
        EXPECT_EQ(outcome, FrameScheduler::Outcome::Done);  // it ran, and stopped early
    });
    while (!running) std::this_thread::sleep_for(1ms);
    // Two more wait behind it (the bound); the later of them overtakes the earlier.
    std::atomic<int> superseded{0}, done{0};
    std::vector<std::thread> waiting;
    for (int i = 0; i < 2; ++i) {
        waiting.emplace_back([&] {
            const auto outcome = frames.Run([&](const std::function<bool()>&) {});
            (outcome == FrameScheduler::Outcome::Superseded ? superseded : done)++;
        });
        std::this_thread::sleep_for(20ms);
    }
    first.join();
    for (auto& t : waiting) t.join();
    EXPECT_TRUE(sawCancel);
    EXPECT_EQ(done, 1);
    EXPECT_EQ(superseded, 1);
}

TEST(FrameScheduler, RefusesBeyondTheBound) {
    FrameScheduler frames(1);
    std::atomic<bool> running{false}, release{false};
    std::thread first([&] {
        frames.Run([&](const std::function<bool()>&) {
            running = true;
            while (!release) std::this_thread::sleep_for(1ms);
        });
    });
    while (!running) std::this_thread::sleep_for(1ms);
    std::thread second([&] { frames.Run([](const std::function<bool()>&) {}); });
    std::this_thread::sleep_for(30ms);  // second is waiting now: the bound is reached
    EXPECT_EQ(frames.Run([](const std::function<bool()>&) {}), FrameScheduler::Outcome::Busy);
    release = true;
    first.join();
    second.join();
}

}  // namespace
}  // namespace blobtex
