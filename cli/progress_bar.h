// A one-line progress bar with an ETA on stderr, for the commands that take a while.
#pragma once

#include <chrono>
#include <cstdio>

namespace blobtex::cli {

class ProgressBar {
  public:
    void Update(double fraction) {
        const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
        const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
        const int width = 40, filled = static_cast<int>(fraction * width);
        std::fprintf(stderr, "\r[%.*s%*s] %3d%%  ETA %5.1fs ", filled,
                     "########################################", width - filled, "",
                     static_cast<int>(100 * fraction), eta);
        std::fflush(stderr);
    }
    ~ProgressBar() { std::fprintf(stderr, "\r%70s\r", ""); }

  private:
    using Clock = std::chrono::steady_clock;
    Clock::time_point start_ = Clock::now();
};

}  // namespace blobtex::cli
