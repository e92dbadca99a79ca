// Event location inside one integration step: where a function of the step's parameter
// t ∈ [0, 1] crosses zero, given its values at the ends.
#pragma once

#include "blobtex/math/bracketed_root.h"

namespace blobtex {

// A t in [0, 1] where event(t) crosses zero upwards, given event(0) = e0 < 0 ≤ e1 = event(1)
// (steps are short enough to hold one crossing), by IllinoisRoot. Returns the bracket's upper
// end, where event ≥ 0: within `tolerance` of zero, or with the bracket shrunk to 1e-12, or
// after 60 iterations.
template <class Event>
double LocateEvent(double e0, double e1, double tolerance, const Event& event) {
    return IllinoisRoot(
        event, 0.0, 1.0, e0, e1,
        {.width = 1e-12, .maxIterations = 60, .zero = tolerance, .eitherSide = false});
}

}  // namespace blobtex
