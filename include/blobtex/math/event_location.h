// Event location inside one integration step: where a function of the step's parameter
// t ∈ [0, 1] crosses zero, given its values at the ends.
#pragma once

namespace blobtex {

// A t in [0, 1] where event(t) crosses zero upwards, given event(0) = e0 < 0 ≤ e1 = event(1)
// (steps are short enough to hold one crossing). The Illinois variant of regula falsi: it
// keeps the root bracketed and converges superlinearly for smooth events. Returns the
// bracket's upper end, where event ≥ 0: within `tolerance` of zero, or with the bracket shrunk
// to 1e-12, or after 60 iterations.
template <class Event>
double LocateEvent(double e0, double e1, double tolerance, const Event& event) {
    double lo = 0, hi = 1, flo = e0, fhi = e1;  // fhi, flo: Illinois-scaled
    double eventHi = e1;
    int side = 0;
    for (int i = 0; i < 60 && hi - lo > 1e-12 && eventHi > tolerance; ++i) {
        double t = (lo * fhi - hi * flo) / (fhi - flo);
        if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
        const double f = event(t);
        if (f < 0) {
            lo = t;
            flo = f;
            if (side == -1) fhi *= 0.5;  // the same end moved twice: halve the other's weight
            side = -1;
        } else {
            hi = t;
            fhi = eventHi = f;
            if (side == 1) flo *= 0.5;
            side = 1;
        }
    }
    return hi;
}

}  // namespace blobtex
