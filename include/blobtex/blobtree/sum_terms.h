// The terms of a sum (eq. 1) with nested sums opened and, optionally, space changes too: eq. 1
// is associative and F(p) = G(M p) is a term like any other, whether M is affine or a warp, so
// the eq.-3 shares are taken over the terms of the whole flattened sum and regrouping a blend
// never changes them. The one flattening of sums: the compiled field's items, the tree's eq.-3
// shares and the compiled groups' sizes all come from it.
#pragma once

#include <cstdint>
#include <functional>

#include "blobtex/blobtree/node.h"

namespace blobtex {

// A term and the map from the sum's space into its own: the affine `localFromSum`, or, below a
// warp, localFromSum ∘ W⁻¹ ∘ warpFromSum. One warp is opened on each path from the sum; a warp
// below it stays a term of its own (it is rare, and each bound would stack the warps' factors).
struct SumTerm {
    const Node* node = nullptr;
    Affine localFromSum;
    const Warp* warp = nullptr;
    Affine warpFromSum;  // into the warp's outer space (when there is a warp)
    // Which space the term is in: 0 the sum's own, then one per space change opened, numbered
    // in visiting order (so terms under one transform or warp share a number).
    uint32_t space = 0;

    Vec3 ToTerm(const Vec3& p) const noexcept;
};

enum class OpenSpaceChanges { No, Yes };

// Visits the terms under `n` in order (n itself if it is neither a sum nor, when opened, a space
// change); returns whether a sum was opened.
bool ForEachSumTerm(const Node& n, OpenSpaceChanges open,
                    const std::function<void(const SumTerm&)>& visit);

// The number of terms ForEachSumTerm visits, through space changes.
size_t SumTermCount(const Node& n);

}  // namespace blobtex
