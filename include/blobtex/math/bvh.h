// A bounding volume hierarchy over boxes (the supports of the scene's field items), for
// "which supports does this stretch of ray cross" and "where does the ray next enter one".
#pragma once

#include <cstdint>
#include <vector>

#include "blobtex/math/ray.h"

namespace blobtex {

class Bvh {
  public:
    Bvh() = default;  // no items
    // Items are the indices of `boxes`; empty boxes are never returned.
    explicit Bvh(const std::vector<Box>& boxes);

    struct Crossing {
        uint32_t item;
        double t0, t1;  // the ray inside the item's box, clipped to the query range
    };
    // Appends every item whose box the ray crosses within [tMin, tMax].
    void Query(const Ray& ray, const Vec3& invDirection, double tMin, double tMax,
               std::vector<Crossing>& out) const;
    // The smallest t ≥ tMin at which the ray is inside some item's box (within tMax), or
    // +infinity.
    double NextEntry(const Ray& ray, const Vec3& invDirection, double tMin, double tMax) const;

    // Appends every item whose (closed) box contains p.
    void Containing(const Vec3& p, std::vector<uint32_t>& out) const;
    // Appends every item whose (closed) box overlaps `box`.
    void Overlapping(const Box& box, std::vector<uint32_t>& out) const;

    const Box& Bounds() const;
    // The items with non-empty boxes in leaf order (nearby items are neighbours): reordering
    // data by it makes the items a query returns close in memory too.
    const std::vector<uint32_t>& LeafOrder() const { return order_; }
    // Renames the items so that item k is LeafOrder()[k] (the empty ones follow, in their
    // order): for a caller that has reordered its data the same way.
    void RenumberInLeafOrder();

  private:
    struct BvhNode {
        Box box;
        uint32_t first = 0;  // leaf: first index into order_; inner: right child
        uint32_t count = 0;  // leaf: item count; inner: 0
    };
    struct BuildEntry {
        Box box;
        Vec3 center;
        uint32_t index;
    };
    static size_t NodeCount(size_t n);
    void Build(std::vector<BuildEntry>& entries, size_t begin, size_t end, uint32_t index);

    std::vector<BvhNode> nodes_;
    std::vector<uint32_t> order_;
    std::vector<Box> leafBoxes_;  // leafBoxes_[i] is the box of item order_[i]
};

}  // namespace blobtex
