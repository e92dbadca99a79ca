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

// F is increasing in each max(F_i, 0). F is the n-norm of the vector of max(F_i, 0), so by the
// triangle inequality |F(x) - F(y)| ≤ ‖(L_i |x - y|)_i‖_n: the Lipschitz bound is the n-norm of
// the children's, which for n > 1 is below their sum (√2 of it for two equal children, n = 2).
template <class ChildBound>
RegionBound RicciBlend::Combine(const ChildBound& childBound) const noexcept {
    double lo = 0, hi = 0;
    // The n-norm of the Lipschitz bounds in one pass, as Σ (L_i / m)^n with m the largest so
    // far (rescaled when it grows), so that the powers neither overflow nor vanish for large n.
    double largest = 0, scaledPowers = 0;
    for (const auto& c : children_) {
        const RegionBound b = childBound(*c);
        lo += std::pow(std::max(0.0, b.value.lo), n_);
        hi += std::pow(std::max(0.0, b.value.hi), n_);
        if (b.lipschitz > largest) {
            scaledPowers = scaledPowers * std::pow(largest / b.lipschitz, n_) + 1;
            largest = b.lipschitz;
        } else if (b.lipschitz > 0) {
            scaledPowers += std::pow(b.lipschitz / largest, n_);
        }
    }
    const double lipschitz = largest * std::pow(scaledPowers, 1 / n_) * (1 + 1e-12);
    return {{std::pow(lo, 1 / n_), std::pow(hi, 1 / n_)}, lipschitz};
}

RegionBound RicciBlend::Bound(const Ball& region) const noexcept {
    return Combine([&](const Node& c) { return c.Bound(region); });
}

// Along a segment the children's own segment bounds are tighter than those over its ball.
RegionBound RicciBlend::BoundAlong(const Vec3& a, const Vec3& b) const noexcept {
    return Combine([&](const Node& c) { return c.BoundAlong(a, b); });
}

RegionBound RicciBlend::BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept {
    return Combine([&](const Node& c) { return c.BoundNear(a, b, radius); });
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
