// sin and cos of one angle together, and atan2, for the warps' inner loops (a twist's inverse
// rotates every point it maps, a bend's measures every point's angle about its centre): glibc's,
// exact to the last bit for any argument, were a sixth of a twisted or bent render.
// SinCos reduces by π/2 in three parts (Cody–Waite: q·P1 and q·P2 are exact for |q| < 2^20, P1
// and P2 having 33 significant bits) and sums the Taylor series on |r| ≤ π/4, whose first
// omitted terms (r^17/17!, r^18/18!) are below 1e-16 there; beyond |x| = 10^6 it calls the
// library. Atan2 reduces the ratio of the smaller to the larger magnitude, z in [0, 1], to
// w = (z - c)/(1 + z c) with c the nearest multiple of 1/8 (|w| < 0.063), adds atan c from a
// table, and sums atan w's series to w^13 (the next term is below 1e-19). Both agree with
// std::sin, std::cos and std::atan2 to a few units in the last place (tested).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "blobtex/math/vec.h"

namespace blobtex {

struct SinCosPair {
    double sin, cos;
};

inline SinCosPair SinCos(double x) noexcept {
    if (!(std::abs(x) < 1e6)) return {std::sin(x), std::cos(x)};
    constexpr double TwoOverPi = 0.6366197723675814;
    constexpr double P1 = 1.5707963267341256;      // π/2 to 33 bits
    constexpr double P2 = 6.077100506303966e-11;   // the next 33 bits
    constexpr double P3 = 2.0222662487959506e-21;  // the rest
    // The nearest integer by truncation (an instruction; std::nearbyint is a library call).
    const double v = x * TwoOverPi;
    const long long n = static_cast<long long>(v + std::copysign(0.5, v));
    const double q = static_cast<double>(n);
    const double r = ((x - q * P1) - q * P2) - q * P3;
    const double z = r * r;
    // sin r = r Σ (-z)^k/(2k+1)!, cos r = Σ (-z)^k/(2k)!, Horner in z.
    const double s =
        r +
        r * z *
            (-1.0 / 6 +
             z * (1.0 / 120 +
                  z * (-1.0 / 5040 + z * (1.0 / 362880 + z * (-1.0 / 39916800 +
                                                              z * (1.0 / 6227020800 +
                                                                   z * (-1.0 / 1307674368000)))))));
    const double c =
        1 + z * (-0.5 +
                 z * (1.0 / 24 +
                      z * (-1.0 / 720 +
                           z * (1.0 / 40320 +
                                z * (-1.0 / 3628800 +
                                     z * (1.0 / 479001600 + z * (-1.0 / 87178291200 +
                                                                 z * (1.0 / 20922789888000))))))));
    switch (n & 3) {
        case 0:
            return {s, c};
        case 1:
            return {c, -s};
        case 2:
            return {-s, -c};
        default:
            return {-c, s};
    }
}

// atan2(y, x) in [-π, π], the library's for zeros, infinities and NaNs.
inline double Atan2(double y, double x) noexcept {
    const double ay = std::abs(y), ax = std::abs(x);
    const double big = std::max(ax, ay), small = std::min(ax, ay);
    if (std::isnan(x) || std::isnan(y) || !(big > 0) || std::isinf(big)) return std::atan2(y, x);
    constexpr double AtanOfEighths[9] = {0.0,
                                         0.12435499454676144,
                                         0.24497866312686414,
                                         0.35877067027057225,
                                         0.4636476090008061,
                                         0.5585993153435624,
                                         0.6435011087932844,
                                         0.7188299996216245,
                                         0.7853981633974483};
    const double z = small / big;
    const int k = static_cast<int>(z * 8 + 0.5);
    const double c = k * 0.125;
    const double w = (z - c) / (1 + z * c);
    const double w2 = w * w;
    double angle =
        AtanOfEighths[k] +
        (w + w * w2 *
                 (-1.0 / 3 +
                  w2 * (1.0 / 5 + w2 * (-1.0 / 7 + w2 * (1.0 / 9 + w2 * (-1.0 / 11 + w2 / 13))))));
    if (ay > ax) angle = Pi / 2 - angle;
    if (x < 0) angle = Pi - angle;
    return std::copysign(angle, y);
}

}  // namespace blobtex
