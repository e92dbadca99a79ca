#include "blobtex/blobtree/compiled_sum.h"

namespace blobtex {

void CompiledSum::AccumulateWeights(const Vec3& p, double scale,
                                    std::vector<PrimitiveWeight>& out) const {
    // The compiled field's eq.-3 shares (over the flattened sum, as SumBlend's), scaled.
    std::vector<PrimitiveWeight> shares;
    field_.SampleWithShares(p, shares);
    for (PrimitiveWeight& w : shares) {
        w.weight *= scale;
        if (w.weight > 0) out.push_back(w);
    }
}

}  // namespace blobtex
