// One render at a time, the newest first. A live view asks for frames faster than they render
// (a mouse drag sends one per move): a request that a newer one has overtaken is dropped while
// it waits, and the frame being rendered is cancelled at its next row of pixels. At most
// `maxWaiting` requests wait; more are refused at once (the server answers 503).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>

namespace blobtex {

class FrameScheduler {
  public:
    explicit FrameScheduler(size_t maxWaiting = 4) : maxWaiting_(maxWaiting) {}

    enum class Outcome { Done, Superseded, Busy };
    // Runs work(cancelled) once every earlier render has ended, unless a newer request has
    // come in by then (Superseded); `cancelled` turns true when one comes in during the work,
    // which then ends early (still Done: the work knows it stopped).
    Outcome Run(const std::function<void(const std::function<bool()>& cancelled)>& work);

  private:
    const size_t maxWaiting_;
    std::atomic<uint64_t> newest_{0};
    std::atomic<size_t> waiting_{0};
    std::mutex rendering_;
};

}  // namespace blobtex
