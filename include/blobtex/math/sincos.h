// sin and cos of one angle together, for the twist warp's inner loop (its inverse rotates every
// point it maps). glibc's sincos, exact to the last bit for any argument, was a fifth of a
// twisted render; this one reduces by π/2 in three parts (Cody–Waite: q·P1 and q·P2 are exact
// for |q| < 2^20, P1 and P2 having 33 significant bits) and sums the Taylor series on
// |r| ≤ π/4, whose first omitted terms (r^17/17!, r^18/18!) are below 1e-16 there. Within a
// few units in the last place of std::sin and std::cos (tested); beyond |x| = 10^6 it calls them.
#pragma once

#include <cmath>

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
    const double q = std::nearbyint(x * TwoOverPi);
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
    switch (static_cast<long long>(q) & 3) {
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

}  // namespace blobtex
