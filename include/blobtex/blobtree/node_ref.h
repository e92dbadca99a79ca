// A node that stands for another one it does not own: the compiled field rebuilds a subtree
// (a union, a warp, ...) over compiled children, and the children it leaves alone are
// referenced from the original tree through this.
#pragma once

#include "blobtex/blobtree/node.h"

namespace blobtex {

class NodeRef final : public Node {
  public:
    explicit NodeRef(const Node& target) : Node(target.Kind(), target.Role()), target_(target) {}

    const Primitive* AsPrimitive() const override { return target_.AsPrimitive(); }
    Vec3 ToChild(const Vec3& p) const noexcept override { return target_.ToChild(p); }
    Vec3 GradientFromChild(const Vec3& p, const Vec3& g) const noexcept override {
        return target_.GradientFromChild(p, g);
    }
    const Affine* AffineToChild() const noexcept override { return target_.AffineToChild(); }
    std::optional<double> PowerSumExponent() const noexcept override {
        return target_.PowerSumExponent();
    }
    std::span<const std::vector<size_t>> SummedGroups() const noexcept override {
        return target_.SummedGroups();
    }
    double Value(const Vec3& p) const noexcept override { return target_.Value(p); }
    FieldSample Sample(const Vec3& p) const noexcept override { return target_.Sample(p); }
    void AccumulateWeights(const Vec3& p, double scale,
                           std::vector<PrimitiveWeight>& out) const override {
        target_.AccumulateWeights(p, scale, out);
    }
    RegionBound Bound(const Ball& region) const noexcept override { return target_.Bound(region); }
    RegionBound BoundAlong(const Vec3& a, const Vec3& b) const noexcept override {
        return target_.BoundAlong(a, b);
    }
    RegionBound BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept override {
        return target_.BoundNear(a, b, radius);
    }
    Box SupportBox() const override { return target_.SupportBox(); }
    bool VanishesOutsideSupport() const override { return target_.VanishesOutsideSupport(); }
    void ForEachChild(const std::function<void(const Node&)>& visit) const override {
        target_.ForEachChild(visit);
    }
    std::unique_ptr<Node> WithChildren(std::vector<std::unique_ptr<Node>> children) const override {
        return target_.WithChildren(std::move(children));
    }

  private:
    const Node& target_;
};

}  // namespace blobtex
