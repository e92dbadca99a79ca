// Shared helpers for tests: seeded random points, central differences, running the CLI.
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <string>

#include "blobtex/math/box.h"
#include "blobtex/scene/scene.h"

namespace blobtex::test {

// A seeded generator; tests stream the seed into failure messages.
class Rng {
  public:
    explicit Rng(uint64_t seed) : engine_(seed) {}
    double Uniform(double lo = 0, double hi = 1) {
        return std::uniform_real_distribution<double>(lo, hi)(engine_);
    }
    Vec3 InBox(const Box& b) {
        return {Uniform(b.lo.x, b.hi.x), Uniform(b.lo.y, b.hi.y), Uniform(b.lo.z, b.hi.z)};
    }
    Vec3 InBall(const Vec3& c, double r) {
        for (;;) {
            const Vec3 d(Uniform(-1, 1), Uniform(-1, 1), Uniform(-1, 1));
            if (LengthSquared(d) <= 1) return c + r * d;
        }
    }
    Vec3 UnitVector() {
        for (;;) {
            const Vec3 d(Uniform(-1, 1), Uniform(-1, 1), Uniform(-1, 1));
            const double l = glm::length(d);
            if (l > 0.1 && l <= 1) return d / l;
        }
    }

  private:
    std::mt19937_64 engine_;
};

// `count` points of the scene's surface: seeded random points of its support box moved onto
// F = iso.
std::vector<Vec3> SurfacePoints(const Scene& s, int count, uint64_t seed);

// The central-difference gradient of f at p with step h.
inline Vec3 CentralDifference(const std::function<double(const Vec3&)>& f, const Vec3& p,
                              double h) {
    Vec3 g;
    for (int i = 0; i < 3; ++i) {
        Vec3 e(0);
        e[i] = h;
        g[i] = (f(p + e) - f(p - e)) / (2 * h);
    }
    return g;
}

struct CommandResult {
    int exitCode = -1;
    std::string out, err;
    double seconds = 0;
};

// Runs the blobtex executable with the given arguments (shell-quoted by the caller) and
// optional stdin text; captures stdout and stderr. `shellPrefix` runs first in the same shell
// (e.g. "ulimit -v 400000; ").
CommandResult RunBlobtex(const std::string& args, const std::string& stdinText = "",
                         const std::string& shellPrefix = "");

// A file's bytes (empty when it cannot be read).
std::string ReadAll(const std::string& path);

// A fresh temporary directory for the calling test.
std::string TempDir();
// Writes text to dir/name and returns the path.
std::string WriteFile(const std::string& dir, const std::string& name, const std::string& text);

}  // namespace blobtex::test
