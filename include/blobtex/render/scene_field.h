// The model's field as the ray tracer sees it: the root split into *items* (the children of
// top-level sum blends, flattened; else the root itself) whose values add up to F, with a BVH
// over their supports. Along a ray only the items whose support the ray is crossing are
// evaluated; the rest are exactly zero there (DESIGN.md §4: "evaluate only the active set").
// An item whose field can be non-zero outside its box (intersection, difference) is always
// active.
#pragma once

#include <memory>
#include <vector>

#include "blobtex/blobtree/node.h"
#include "blobtex/math/bvh.h"

namespace blobtex {

class SceneField {
  public:
    SceneField(const Node& root, double iso);

    double Iso() const { return iso_; }
    const Box& Bounds() const { return bounds_; }
    // The diagonal of the bounds: the scale for tolerances.
    double Size() const { return size_; }
    size_t ItemCount() const { return items_.size(); }
    const Node& Item(uint32_t i) const { return *items_[i]; }
    const Bvh& GetBvh() const { return *bvh_; }
    // Items that are active everywhere (not in the BVH).
    const std::vector<uint32_t>& AlwaysActive() const { return alwaysActive_; }
    // A bound of |∇F| everywhere: Σ of the items' bounds over the whole scene (sphere tracing).
    double GlobalLipschitz() const { return globalLipschitz_; }
    // A typical item support size (median box diagonal), for the ray marcher's windows.
    double TypicalItemSize() const { return typicalItemSize_; }

    // F restricted to the active items (exact where the others are zero).
    double Value(const Vec3& p, const std::vector<uint32_t>& active) const noexcept;
    RegionBound BoundAlong(const Vec3& a, const Vec3& b,
                           const std::vector<uint32_t>& active) const noexcept;
    // F and ∇F at p, and the eq. 3 weights there (the same as AttributeWeights(root, p)),
    // evaluating each active item once where it is a primitive.
    FieldSample Shade(const Vec3& p, const std::vector<uint32_t>& active,
                      std::vector<PrimitiveWeight>& weights) const;
    // The ray's parameter interval inside item i's support, tightened from its box to the
    // exact sphere or capsule for point and line primitives; false if the ray misses it.
    bool ClipToSupport(uint32_t i, const Ray& ray, double* t0, double* t1) const noexcept;

  private:
    void Flatten(const Node& n);

    // The exact support of point and line primitives (a capsule with a == b for points).
    struct Capsule {
        bool exact = false;
        Vec3 a{0}, b{0};
        double radius = 0;
    };
    std::vector<Capsule> capsules_;
    std::vector<const Primitive*> primitiveItems_;  // null where the item is not a primitive

    double iso_;
    std::vector<const Node*> items_;
    std::vector<uint32_t> alwaysActive_;
    std::unique_ptr<Bvh> bvh_;
    Box bounds_;
    double size_ = 1;
    double globalLipschitz_ = 0;
    double typicalItemSize_ = 1;
};

}  // namespace blobtex
