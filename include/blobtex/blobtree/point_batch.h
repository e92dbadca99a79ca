// A batch of points held as coordinate arrays, for evaluating many points at once
// (CompiledField::Values): gathered from x, y, z triples with the box around them, and the
// capsule terms' values added over the whole batch in loops the compiler vectorises.
#pragma once

#include <cstddef>

#include "blobtex/blobtree/capsule_term.h"
#include "blobtex/math/box.h"

namespace blobtex {

struct PointBatch {
    static constexpr size_t Capacity = 256;
    double x[Capacity], y[Capacity], z[Capacity];
    size_t size = 0;
    Box box;  // around the points

    // Takes n ≤ Capacity points from xyz (x, y, z triples), and their box if `withBox`.
    void Gather(const double* xyz, size_t n, bool withBox = true) noexcept;
};

// Adds the term's c·f at each point of the batch to out[i], each exactly as CapsuleTerm::Value
// gives it.
void AddCapsuleValues(const CapsuleTerm& c, const PointBatch& batch, double* out) noexcept;
// The same written to out[i] (the first term of a sum).
void SetCapsuleValues(const CapsuleTerm& c, const PointBatch& batch, double* out) noexcept;

}  // namespace blobtex
