// TBB's worker threads are joined before the test binary exits. Left running, they were still
// winding down when LeakSanitizer stopped every thread for its exit-time leak check, and its
// tracer crashed on one of them ("Tracer caught signal 11") after the tests had passed: a
// failure of the sanitizer build that depended on the memory layout (the binary's path).
#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>

#include <new>

namespace {

class JoinTbbWorkers : public ::testing::Environment {
  public:
    void SetUp() override { handle_ = tbb::task_scheduler_handle{tbb::attach{}}; }
    // Joining can fail only while a task arena or a global_control is alive: none is after the
    // tests, and a failure would leave things as they were without it.
    void TearDown() override { (void)tbb::finalize(handle_, std::nothrow); }

  private:
    tbb::task_scheduler_handle handle_;
};

[[maybe_unused]] ::testing::Environment* const joinTbbWorkers =
    ::testing::AddGlobalTestEnvironment(new JoinTbbWorkers);

}  // namespace
