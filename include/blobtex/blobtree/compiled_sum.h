// A sum (through transforms) compiled into a group: the node a subtree the flat form cannot
// express (a union, a warp, a Ricci blend, ...) gets in place of a large blend child, so that
// evaluating it costs the few terms near the point (a BVH query) instead of a loop over all of
// them. Values, gradients and eq.-3 shares are the sum's own (the compiled field's, which
// agree with the tree to rounding).
#pragma once

#include "blobtex/blobtree/compiled_field.h"

namespace blobtex {

class CompiledSum final : public Node {
  public:
    // `sum` must outlive this (its primitives are evaluated in place).
    CompiledSum(const Node& sum, double iso)
        : Node(sum.Kind(), NodeRole::Compiled), sum_(sum), field_(sum, iso) {}

    double Value(const Vec3& p) const noexcept override { return field_.Value(p); }
    FieldSample Sample(const Vec3& p) const noexcept override { return field_.Sample(p); }
    void AccumulateWeights(const Vec3& p, double scale,
                           std::vector<PrimitiveWeight>& out) const override;
    RegionBound Bound(const Ball& region) const noexcept override { return field_.Bound(region); }
    RegionBound BoundAlong(const Vec3& a, const Vec3& b) const noexcept override {
        return field_.BoundAlong(a, b);
    }
    Box SupportBox() const override { return field_.Bounds(); }
    bool VanishesOutsideSupport() const override { return field_.VanishesOutsideBounds(); }
    void ForEachChild(const std::function<void(const Node&)>& visit) const override {
        sum_.ForEachChild(visit);
    }
    std::unique_ptr<Node> WithChildren(std::vector<std::unique_ptr<Node>>) const override {
        return nullptr;  // a compiled leaf
    }

  private:
    const Node& sum_;
    CompiledField field_;
};

}  // namespace blobtex
