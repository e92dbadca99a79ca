// Ricci's generalised blend F = (Σ max(F_i, 0)^n)^(1/n), n ≥ 1: n = 1 is the sum of positive
// parts, n → ∞ tends to the union (max). Attribute shares are F_i^n / Σ F_j^n.
#pragma once

#include "blobtex/blobtree/composite.h"
#include "blobtex/blobtree/node_type.h"

namespace blobtex {

class RicciBlend final : public CompositeNode {
  public:
    static const NodeType& Description();
    RicciBlend(double n, std::vector<std::unique_ptr<Node>> children)
        : CompositeNode("ricci", NodeRole::Blend, std::move(children)), n_(n) {}
    double Value(const Vec3& p) const noexcept override;
    FieldSample Sample(const Vec3& p) const noexcept override;
    void AccumulateWeights(const Vec3& p, double scale,
                           std::vector<PrimitiveWeight>& out) const override;
    RegionBound Bound(const Ball& region) const noexcept override;
    RegionBound BoundAlong(const Vec3& a, const Vec3& b) const noexcept override;
    RegionBound BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept override;
    double Exponent() const { return n_; }
    std::optional<double> PowerSumExponent() const noexcept override { return n_; }
    std::unique_ptr<Node> WithChildren(std::vector<std::unique_ptr<Node>> children) const override {
        return std::make_unique<RicciBlend>(n_, std::move(children));
    }

  private:
    // F's bound from the children's bounds over the same region.
    template <class ChildBound>
    RegionBound Combine(const ChildBound& childBound) const noexcept;
    double n_;
};

}  // namespace blobtex
