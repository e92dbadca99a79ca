// An affine transform of a subtree: F(p) = G(localFromWorld p), ∇F = Aᵀ ∇G with A the linear
// part of localFromWorld. Bounds map a ball to a ball of radius ρ‖A‖₂.
#pragma once

#include <memory>

#include "blobtex/blobtree/node.h"
#include "blobtex/blobtree/node_type.h"

namespace blobtex {

// A transform's keys (translate, rotate, scale; all optional) as the map world = translate ·
// rotate · scale · local.
Affine WorldFromLocalOf(const TypeArgs& args);

class TransformNode final : public Node {
  public:
    static const NodeType& Description();
    // Precondition: worldFromLocal is invertible.
    TransformNode(const Affine& worldFromLocal, std::unique_ptr<Node> child);
    Vec3 ToChild(const Vec3& p) const noexcept override { return localFromWorld_.Apply(p); }
    Vec3 GradientFromChild(const Vec3&, const Vec3& g) const noexcept override {
        return glm::transpose(localFromWorld_.linear) * g;
    }
    const Affine* AffineToChild() const noexcept override { return &localFromWorld_; }
    double Value(const Vec3& p) const noexcept override;
    FieldSample Sample(const Vec3& p) const noexcept override;
    void AccumulateWeights(const Vec3& p, double scale,
                           std::vector<PrimitiveWeight>& out) const override;
    RegionBound Bound(const Ball& region) const noexcept override;
    // Affine maps keep a segment a segment: the child answers for the mapped one.
    RegionBound BoundAlong(const Vec3& a, const Vec3& b) const noexcept override;
    RegionBound BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept override;
    Box SupportBox() const override;
    bool VanishesOutsideSupport() const override { return child_->VanishesOutsideSupport(); }
    void ForEachChild(const std::function<void(const Node&)>& visit) const override {
        visit(*child_);
    }
    const Affine& WorldFromLocal() const { return worldFromLocal_; }
    std::unique_ptr<Node> WithChildren(std::vector<std::unique_ptr<Node>> children) const override {
        return std::make_unique<TransformNode>(worldFromLocal_, std::move(children.at(0)));
    }
    const Affine& LocalFromWorld() const { return localFromWorld_; }

  private:
    Affine worldFromLocal_, localFromWorld_;
    double localStretch_;  // ‖linear part of localFromWorld‖₂
    std::unique_ptr<Node> child_;
};

}  // namespace blobtex
