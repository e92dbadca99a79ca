// Eq. 3 as implemented (docs/maths.md): the attribute shares of a blend's contributions. Each
// positive contribution v_i gets scale · v_i / Σ_j max(v_j, 0); the others get none; when none
// is positive (F ≤ 0 there) nobody gets anything. The one place the shares are computed: sums
// (through the tree and compiled), Ricci blends (over F_i^n) and controlled blends (over the
// active clique).
#pragma once

#include <algorithm>
#include <cstddef>

namespace blobtex {

// Calls give(i, share) for each i with values[i] > 0, in order.
template <class Give>
void GiveEq3Shares(const double* values, size_t count, double scale, const Give& give) {
    double total = 0;
    for (size_t i = 0; i < count; ++i) total += std::max(0.0, values[i]);
    if (!(total > 0)) return;
    for (size_t i = 0; i < count; ++i)
        if (values[i] > 0) give(i, scale * values[i] / total);
}

}  // namespace blobtex
