// The BlobTree node interface (docs/architecture.md). A node is a scalar field F over space with
// inside F > T. Every node answers, for a point: value, analytic gradient and attribute
// weights; for a region (a ball, so boxes and segments too): an interval bound of its value
// and a Lipschitz bound of its field; and it has a box outside which F ≤ 0.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "blobtex/math/affine.h"
#include "blobtex/math/box.h"
#include "blobtex/math/interval.h"

namespace blobtex {

class Primitive;
class Warp;

struct FieldSample {
    double value = 0;
    Vec3 gradient{0};  // ∇F: points inward (towards larger F)
};

// Both bounds of a node over one region, computed together (they share distance queries).
struct RegionBound {
    Interval value;
    double lipschitz = 0;
};

// One primitive's share in an attribute blend (eq. 3 as corrected in docs/maths.md).
struct PrimitiveWeight {
    const Primitive* primitive = nullptr;
    double weight = 0;
    Vec3 localPoint{0};  // the query point in the primitive's own space (through transforms)
};

// What a node does with its children: the one fact about a node type that the algorithms
// walking the tree (eq.-3 shares, the compiled field's flattening, the paths of eq. 7 and the
// §4.2 cull) need, so that none of them asks for a concrete type.
enum class NodeRole {
    Primitive,     // a leaf: a skeleton with a kernel
    Sum,           // F = Σ F_i (eq. 1); nested sums are one sum
    Blend,         // another blend of its children's fields (Ricci, controlled)
    Union,         // max(F_1, …): each child's field passes unchanged where it is the largest
    Intersection,  // min(F_1, …): inside where every child is
    Difference,    // min(F_1, 1 - F_2): inside the first child, outside the second's 1 - T
    SpaceChange,   // one child, seen in its own space (transform, warp)
    Compiled,      // a compiled group: opaque, evaluated as a whole
};

class Node {
  public:
    virtual ~Node() = default;

    // A short name of the node type, as in scene files ("blend", "point", ...).
    const std::string& Kind() const { return kind_; }
    NodeRole Role() const { return role_; }
    // The primitive this node is (a primitive, or a reference to one), else null.
    virtual const Primitive* AsPrimitive() const { return nullptr; }
    // Space changes: the child's point for p; ∇F(p) from the child's gradient g there
    // (Jᵀ g, J the Jacobian of p ↦ ToChild(p)); and that map when it is affine (transforms).
    virtual Vec3 ToChild(const Vec3& p) const noexcept { return p; }
    virtual Vec3 GradientFromChild(const Vec3& p, const Vec3& g) const noexcept {
        (void)p;
        return g;
    }
    virtual const Affine* AffineToChild() const noexcept { return nullptr; }
    // That map when it is a warp (twist, taper, bend).
    virtual const Warp* WarpToChild() const noexcept { return nullptr; }
    // For a blend whose field is the power sum (Σ max(F_i, 0)^n)^(1/n) of its children (Ricci):
    // n. The tracer solves such blends of point and line children exactly.
    virtual std::optional<double> PowerSumExponent() const noexcept { return std::nullopt; }
    // For a blend whose field is the largest, over groups of its children, of the group's sum
    // (controlled blending): the groups, as child indices. Empty for other nodes.
    virtual std::span<const std::vector<size_t>> SummedGroups() const noexcept { return {}; }
    virtual double Value(const Vec3& p) const noexcept = 0;
    virtual FieldSample Sample(const Vec3& p) const noexcept = 0;
    // Appends the primitives whose attributes are active at p with shares summing to `scale`
    // (nothing if no primitive contributes: F ≤ 0 there).
    virtual void AccumulateWeights(const Vec3& p, double scale,
                                   std::vector<PrimitiveWeight>& out) const = 0;
    // Over the ball: an interval containing F, and a bound of |∇F| (so |F(x) - F(y)| ≤ L |x - y|
    // for x, y in it), together: they share the distance queries.
    virtual RegionBound Bound(const Ball& region) const noexcept = 0;
    // Both bounds along the segment [a, b] (the ray marcher's question): F's range on it, and a
    // bound of |dF/ds| along it (s arc length), which |∇F| over it is one of. Primitives answer
    // from exact distance ranges, tighter than the segment's ball; warps from how fast they move
    // a point along the segment, not their largest stretch.
    virtual RegionBound BoundAlong(const Vec3& a, const Vec3& b) const noexcept {
        return Bound(Ball::Bounding(a, b));
    }
    // Both bounds over the points within `radius` of the segment [a, b] (where a warp's image
    // of a segment lies: within its chord deviation of the chord): F's range there and a bound
    // of |∇F|. Primitives answer from their exact distance range along the segment, widened by
    // the radius (the distance is 1-Lipschitz), much tighter than the bound over the tube's
    // ball when the segment is long.
    virtual RegionBound BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept {
        const Ball segment = Ball::Bounding(a, b);
        return Bound(Ball{segment.center, segment.radius + radius});
    }
    // F ≤ 0 outside this box.
    virtual Box SupportBox() const = 0;
    // Whether F is exactly 0 (not just ≤ 0) outside SupportBox(), so a sum may skip this
    // child there. False for intersection and difference, whose value can be negative.
    virtual bool VanishesOutsideSupport() const = 0;
    virtual void ForEachChild(const std::function<void(const Node&)>& visit) const = 0;
    // A node of the same type and parameters over other children (as many, in ForEachChild's
    // order), or null for nodes without children. The compiled field rebuilds the nodes it
    // cannot flatten over compiled children with it.
    virtual std::unique_ptr<Node> WithChildren(
        std::vector<std::unique_ptr<Node>> children) const = 0;

    Interval ValueBound(const Ball& region) const noexcept { return Bound(region).value; }
    double LipschitzBound(const Ball& region) const noexcept { return Bound(region).lipschitz; }
    Interval ValueBound(const Box& box) const noexcept { return ValueBound(Ball::Bounding(box)); }
    double LipschitzBound(const Vec3& a, const Vec3& b) const noexcept {
        return LipschitzBound(Ball::Bounding(a, b));
    }

  protected:
    Node(std::string kind, NodeRole role) : kind_(std::move(kind)), role_(role) {}

  private:
    std::string kind_;
    NodeRole role_;
};

}  // namespace blobtex
