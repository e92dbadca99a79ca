// CSG on fields: union max(F_1, …), intersection min(F_1, …), difference min(F_1, 1 - F_2).
// Through these nodes the attributes of the active child (the one that sets F) pass.
// Gradients are those of the active child (one-sided where two children tie).
#pragma once

#include "blobtex/blobtree/composite.h"
#include "blobtex/blobtree/node_type.h"

namespace blobtex {

enum class CsgOp { Union, Intersection, Difference };

class CsgNode final : public CompositeNode {
  public:
    static const NodeType& Description(CsgOp op);
    // Precondition: Difference has exactly two children; the others at least one.
    CsgNode(CsgOp op, std::vector<std::unique_ptr<Node>> children);
    double Value(const Vec3& p) const noexcept override;
    FieldSample Sample(const Vec3& p) const noexcept override;
    void AccumulateWeights(const Vec3& p, double scale,
                           std::vector<PrimitiveWeight>& out) const override;
    RegionBound Bound(const Ball& region) const noexcept override;
    RegionBound BoundAlong(const Vec3& a, const Vec3& b) const noexcept override;
    RegionBound BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept override;
    Box SupportBox() const override;
    // min(F_1, …) and min(F_1, 1 - F_2) can be negative outside the support box.
    bool VanishesOutsideSupport() const override {
        return op_ == CsgOp::Union && CompositeNode::VanishesOutsideSupport();
    }
    CsgOp Op() const { return op_; }
    std::unique_ptr<Node> WithChildren(std::vector<std::unique_ptr<Node>> children) const override {
        return std::make_unique<CsgNode>(op_, std::move(children));
    }

  private:
    RegionBound Combine(RegionBound r, const RegionBound& c) const noexcept;
    // The child that sets F at p, and whether its field enters negated (1 - F_2).
    size_t ActiveChild(const Vec3& p, bool* negated) const noexcept;
    CsgOp op_;
};

}  // namespace blobtex
