// The terms of a sum (eq. 1) with nested sums opened and, optionally, affine space changes too:
// eq. 1 is associative and F(p) = G(A p) is a term like any other, so the eq.-3 shares are
// taken over the terms of the whole flattened sum and regrouping a blend never changes them.
// The one flattening of sums: the compiled field's items, the tree's eq.-3 shares and the
// compiled groups' sizes all come from it.
#pragma once

#include <cstdint>
#include <functional>

#include "blobtex/blobtree/node.h"

namespace blobtex {

struct SumTerm {
    const Node* node = nullptr;
    Affine localFromSum;  // the map from the sum's space into the term's
    // Which space the term is in: 0 the sum's own, then one per affine node opened, numbered
    // in visiting order (so terms under one transform share a number).
    uint32_t space = 0;
};

enum class OpenTransforms { No, Yes };

// Visits the terms under `n` in order (n itself if it is neither a sum nor, when opened, an
// affine space change); returns whether a sum was opened.
bool ForEachSumTerm(const Node& n, OpenTransforms open,
                    const std::function<void(const SumTerm&)>& visit);

// The number of terms ForEachSumTerm visits, through transforms.
size_t SumTermCount(const Node& n);

}  // namespace blobtex
