#include "blobtex/blobtree/ricci_blend.h"

#include <algorithm>
#include <cmath>

#include "blobtex/blobtree/eq3_shares.h"

namespace blobtex {

double RicciBlend::Value(const Vec3& p) const noexcept {
    double sum = 0;
    for (const auto& c : children_) sum += std::pow(std::max(0.0, c->Value(p)), n_);
    return std::pow(sum, 1 / n_);
}

FieldSample RicciBlend::Sample(const Vec3& p) const noexcept {
    double sum = 0;
    std::vector<FieldSample> samples;
    samples.reserve(children_.size());
    for (const auto& c : children_) {
        samples.push_back(c->Sample(p));
        sum += std::pow(std::max(0.0, samples.back().value), n_);
    }
    FieldSample out;
    out.value = std::pow(sum, 1 / n_);
    if (out.value <= 0) return out;
    // ∂F/∂F_i = (F_i / F)^(n-1)
    for (const FieldSample& s : samples)
        if (s.value > 0) out.gradient += std::pow(s.value / out.value, n_ - 1) * s.gradient;
    return out;
}

void RicciBlend::AccumulateWeights(const Vec3& p, double scale,
                                   std::vector<PrimitiveWeight>& out) const {
    // Shares of F^n = Σ max(F_i, 0)^n.
    std::vector<double> v(children_.size());
    for (size_t i = 0; i < children_.size(); ++i)
        v[i] = std::pow(std::max(0.0, children_[i]->Value(p)), n_);
    GiveEq3Shares(v.data(), v.size(), scale,
                  [&](size_t i, double share) { children_[i]->AccumulateWeights(p, share, out); });
}

RegionBound RicciBlend::Bound(const Ball& region) const noexcept {
    // F is increasing in each max(F_i, 0); |∇F| ≤ Σ |∇F_i| since each ∂F/∂F_i ≤ 1.
    double lo = 0, hi = 0, lipschitz = 0;
    for (const auto& c : children_) {
        const RegionBound b = c->Bound(region);
        lo += std::pow(std::max(0.0, b.value.lo), n_);
        hi += std::pow(std::max(0.0, b.value.hi), n_);
        lipschitz += b.lipschitz;
    }
    return {{std::pow(lo, 1 / n_), std::pow(hi, 1 / n_)}, lipschitz};
}

const NodeType& RicciBlend::Description() {
    static const NodeType type{
        .name = "ricci",
        .summary = "Ricci's blend (Σ max(F_i, 0)ⁿ)^(1/n): the sum for n = 1, the union as n → ∞",
        .keys = {{"n", KeyKind::Number, true, "the exponent, ≥ 1", ""},
                 {"children", KeyKind::Children, true, "the nodes blended", ""}},
        .build = [](NodeArgs& a) -> std::unique_ptr<Node> {
            const double n = a.Number("n");
            if (!(n >= 1)) a.Fail("n", "expected ricci 'n' ≥ 1");
            return std::make_unique<RicciBlend>(n, a.TakeChildren("children"));
        }};
    return type;
}

}  // namespace blobtex
