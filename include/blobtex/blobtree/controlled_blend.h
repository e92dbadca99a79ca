// Controlled blending (Guy & Wyvill, the paper's [8]): children blend (sum) only with their
// neighbours in a blend graph; elsewhere they meet as a union.
//
// Paper note: [8] sums the most contributing child with its neighbours, which jumps where
// that child changes between two non-neighbours with different neighbourhoods. We take
// F = max over the maximal cliques K of the graph of Σ_{i∈K} F_i: continuous, a plain sum when
// the graph is complete, a union when it has no edges, and children joined only through a
// third (a chain a–b–c) never blend with each other. Attributes come from the active clique.
#pragma once

#include <utility>

#include "blobtex/blobtree/composite.h"
#include "blobtex/blobtree/node_type.h"

namespace blobtex {

class ControlledBlend final : public CompositeNode {
  public:
    static const NodeType& Description();
    static constexpr size_t MaxChildren = 64;
    // edges: pairs of child indices (each < children.size(), no self-loops); at most
    // MaxChildren children.
    ControlledBlend(std::vector<std::unique_ptr<Node>> children,
                    const std::vector<std::pair<size_t, size_t>>& edges);
    double Value(const Vec3& p) const noexcept override;
    FieldSample Sample(const Vec3& p) const noexcept override;
    void AccumulateWeights(const Vec3& p, double scale,
                           std::vector<PrimitiveWeight>& out) const override;
    RegionBound Bound(const Ball& region) const noexcept override;
    RegionBound BoundAlong(const Vec3& a, const Vec3& b) const noexcept override;
    RegionBound BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept override;
    const std::vector<std::vector<size_t>>& Cliques() const { return cliques_; }
    std::span<const std::vector<size_t>> SummedGroups() const noexcept override { return cliques_; }
    std::unique_ptr<Node> WithChildren(std::vector<std::unique_ptr<Node>> children) const override {
        return std::make_unique<ControlledBlend>(std::move(children), edges_);
    }

  private:
    // F's bound from the children's bounds over the same region.
    template <class ChildBound>
    RegionBound Combine(const ChildBound& childBound) const noexcept;
    std::vector<std::pair<size_t, size_t>> edges_;
    // The clique with the largest sum of values (one per child).
    size_t ActiveClique(const double* values) const noexcept;
    std::vector<std::vector<size_t>> cliques_;
    // Outside its box a child's F is exactly 0 (everywhere is inside for a child that can be
    // negative): most of a long chain's children are skipped with one box test.
    std::vector<Box> zeroOutside_;
    double ChildValue(size_t i, const Vec3& p) const noexcept;
};

}  // namespace blobtex
