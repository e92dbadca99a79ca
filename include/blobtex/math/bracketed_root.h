// The one bracketed root finder: the Illinois variant of regula falsi. It keeps the root
// bracketed and converges superlinearly for smooth functions; used for eq. 7's events (inside
// one integration step), the ray tracer's surface refinement and polynomial spans' roots.
#pragma once

#include <cmath>

namespace blobtex {

struct BracketedRootOptions {
    double width = 1e-12;    // stop once the bracket is this narrow
    int maxIterations = 60;  // or after this many evaluations
    // Stop once a value is within `zero` of 0: with `eitherSide`, at any new point (returned);
    // otherwise only at the upper end (where f ≥ 0, so the result is never short of the root).
    double zero = 0;
    bool eitherSide = false;
};

// A point of [lo, hi] where f crosses zero upwards, given f(lo) = flo < 0 ≤ fhi = f(hi) (one
// crossing in between). Returns the bracket's upper end (f ≥ 0 there) unless `eitherSide`
// returns a point with |f| < zero first.
template <class F>
double IllinoisRoot(const F& f, double lo, double hi, double flo, double fhi,
                    const BracketedRootOptions& o) {
    double valueHi = fhi;  // f(hi), unscaled
    int side = 0;
    for (int i = 0; i < o.maxIterations && hi - lo > o.width; ++i) {
        if (!o.eitherSide && valueHi <= o.zero) break;
        double t = (lo * fhi - hi * flo) / (fhi - flo);
        if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
        const double ft = f(t);
        if (o.eitherSide && std::abs(ft) < o.zero) return t;
        if (ft < 0) {
            lo = t;
            flo = ft;
            if (side == -1) fhi *= 0.5;  // the same end moved twice: halve the other's weight
            side = -1;
        } else {
            hi = t;
            fhi = valueHi = ft;
            if (side == 1) flo *= 0.5;
            side = 1;
        }
    }
    return hi;
}

}  // namespace blobtex
