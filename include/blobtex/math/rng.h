// A small, fast, seedable generator (PCG32, O'Neill 2014) for per-pixel sampling: one cheap
// generator per pixel makes images independent of how pixels are shared among threads.
#pragma once

#include <cstdint>

namespace blobtex {

class Pcg32 {
  public:
    explicit Pcg32(uint64_t seed, uint64_t stream = 0x853c49e6748fea9bULL)
        : inc_((stream << 1u) | 1u) {
        Next();
        state_ += seed;
        Next();
    }
    uint32_t Next() {
        const uint64_t old = state_;
        state_ = old * 6364136223846793005ULL + inc_;
        const uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
        const uint32_t rot = static_cast<uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }
    // Uniform in [0, 1).
    double Uniform() { return Next() * (1.0 / 4294967296.0); }

  private:
    uint64_t state_ = 0;
    uint64_t inc_;
};

// Mixes integers into a 64-bit seed (splitmix64 finaliser).
inline uint64_t HashSeed(uint64_t a, uint64_t b, uint64_t c) {
    uint64_t z = a * 0x9E3779B97F4A7C15ULL ^ (b + 0x632BE59BD9B4E019ULL) * 0xBF58476D1CE4E5B9ULL ^
                 (c + 0x94D049BB133111EBULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

}  // namespace blobtex
