#include "blobtex/serve/frame_scheduler.h"

namespace blobtex {

FrameScheduler::Outcome FrameScheduler::Run(
    const std::function<void(const std::function<bool()>& cancelled)>& work) {
    if (waiting_.fetch_add(1) >= maxWaiting_) {
        waiting_.fetch_sub(1);
        return Outcome::Busy;
    }
    const uint64_t ticket = ++newest_;
    std::lock_guard lock(rendering_);
    waiting_.fetch_sub(1);
    const auto overtaken = [&] { return newest_.load(std::memory_order_relaxed) != ticket; };
    if (overtaken()) return Outcome::Superseded;
    work(overtaken);
    return Outcome::Done;
}

}  // namespace blobtex
