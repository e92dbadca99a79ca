// Eq. 1: the sum blend F = Σ F_i of its children (for primitives, Σ c_i f_i(r_i)).
//
// Attribute weights (eq. 3, corrected in docs/maths.md): child i's share is
// max(F_i, 0) / Σ max(F_j, 0), so for primitives w_i = c_i f_i / Σ c_j f_j.
// Paper note: eq. 3 divides by the iso level L, which normalises only on the surface of a sum
// of unit-strength primitives; dividing by the sum is identical there and exact everywhere.
// Negative-strength children carve the surface but lend no attributes. Nested sums are one
// sum, for the shares too: the terms are those of the sum flattened through nested sums and
// affine transforms (as the compiled field flattens it).
#pragma once

#include "blobtex/blobtree/composite.h"
#include "blobtex/blobtree/node_type.h"

namespace blobtex {

class SumBlend final : public CompositeNode {
  public:
    static const NodeType& Description();
    explicit SumBlend(std::vector<std::unique_ptr<Node>> children)
        : CompositeNode("blend", NodeRole::Sum, std::move(children)) {}
    std::unique_ptr<Node> WithChildren(std::vector<std::unique_ptr<Node>> children) const override {
        return std::make_unique<SumBlend>(std::move(children));
    }
    double Value(const Vec3& p) const noexcept override;
    FieldSample Sample(const Vec3& p) const noexcept override;
    void AccumulateWeights(const Vec3& p, double scale,
                           std::vector<PrimitiveWeight>& out) const override;
    RegionBound Bound(const Ball& region) const noexcept override;
    RegionBound BoundAlong(const Vec3& a, const Vec3& b) const noexcept override;
    RegionBound BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept override;
};

}  // namespace blobtex
