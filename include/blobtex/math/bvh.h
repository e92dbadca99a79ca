// A bounding volume hierarchy over boxes (the supports of the scene's field items), for
// "which supports does this stretch of ray cross" and "where does the ray next enter one".
#pragma once

#include <cstdint>
#include <utility>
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
    // Whether `test(item)` holds for some item whose box overlaps `box` (stops at the first).
    template <class Test>
    bool AnyOverlapping(const Box& box, const Test& test) const;
    // The item nearest to a query, by `distanceSq(item)`, its squared distance to the item,
    // which must be no less than `boxDistanceSq(box)` for the item's box (branch and bound:
    // subtrees whose box is farther than the best so far are never opened). Only items nearer
    // than sqrt(limitSq) are considered. Returns {item, its squared distance}, or
    // {NoItem, limitSq} when there is none. Of items equally near, the lowest-numbered: the
    // answer does not depend on the tree's shape or the order it is searched in.
    static constexpr uint32_t NoItem = UINT32_MAX;
    template <class BoxBound, class DistanceSq>
    std::pair<uint32_t, double> Nearest(const BoxBound& boxDistanceSq, const DistanceSq& distanceSq,
                                        double limitSq) const;
    // The same for a point query: the box bound is the point's squared distance to the box.
    template <class DistanceSq>
    std::pair<uint32_t, double> Nearest(const Vec3& p, const DistanceSq& distanceSq,
                                        double limitSq) const {
        return Nearest([&](const Box& b) { return BoxDistanceSq(b, p); }, distanceSq, limitSq);
    }
    // The squared distance from p to a box, and between two boxes (0 where they overlap).
    static double BoxDistanceSq(const Box& b, const Vec3& p) {
        const Vec3 d = glm::max(glm::max(b.lo - p, p - b.hi), Vec3(0));
        return LengthSquared(d);
    }
    static double BoxDistanceSq(const Box& a, const Box& b) {
        const Vec3 d = glm::max(glm::max(a.lo - b.hi, b.lo - a.hi), Vec3(0));
        return LengthSquared(d);
    }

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
    static size_t SplitOffLarge(std::vector<BuildEntry>& entries);
    void Build(std::vector<BuildEntry>& entries, size_t begin, size_t end, uint32_t index);

    std::vector<BvhNode> nodes_;
    std::vector<uint32_t> order_;
    std::vector<Box> leafBoxes_;  // leafBoxes_[i] is the box of item order_[i]
};

template <class BoxBound, class DistanceSq>
std::pair<uint32_t, double> Bvh::Nearest(const BoxBound& boxDistanceSq,
                                         const DistanceSq& distanceSq, double limitSq) const {
    std::pair<uint32_t, double> best{NoItem, limitSq};
    if (nodes_.empty()) return best;
    struct Entry {
        uint32_t node;
        double distanceSq;
    };
    Entry stack[64];
    int top = 0;
    stack[top++] = {0, boxDistanceSq(nodes_[0].box)};
    // Whether a box this far cannot hold the answer. Once there is a best, one as far may
    // still hold an equally near item with a lower number.
    const auto beyond = [&](double boxSq) {
        return best.first != NoItem ? boxSq > best.second : boxSq >= best.second;
    };
    while (top > 0) {
        const Entry e = stack[--top];
        if (beyond(e.distanceSq)) continue;
        const BvhNode& node = nodes_[e.node];
        if (node.count > 0) {
            for (uint32_t i = node.first; i < node.first + node.count; ++i) {
                if (beyond(boxDistanceSq(leafBoxes_[i]))) continue;
                const double d = distanceSq(order_[i]);
                if (d < best.second ||
                    (d == best.second && best.first != NoItem && order_[i] < best.first))
                    best = {order_[i], d};
            }
            continue;
        }
        // The nearer child is opened first, so it tightens the bound for the farther one.
        const uint32_t left = e.node + 1, right = node.first;
        const double l = boxDistanceSq(nodes_[left].box), r = boxDistanceSq(nodes_[right].box);
        const bool leftFirst = l <= r;
        stack[top++] = leftFirst ? Entry{right, r} : Entry{left, l};
        stack[top++] = leftFirst ? Entry{left, l} : Entry{right, r};
    }
    return best;
}

template <class Test>
bool Bvh::AnyOverlapping(const Box& box, const Test& test) const {
    if (nodes_.empty() || box.IsEmpty()) return false;
    const auto overlaps = [&](const Box& b) {
        return b.lo.x <= box.hi.x && box.lo.x <= b.hi.x && b.lo.y <= box.hi.y &&
               box.lo.y <= b.hi.y && b.lo.z <= box.hi.z && box.lo.z <= b.hi.z;
    };
    uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const uint32_t index = stack[--top];
        const BvhNode& node = nodes_[index];
        if (!overlaps(node.box)) continue;
        if (node.count > 0) {
            for (uint32_t i = node.first; i < node.first + node.count; ++i)
                if (overlaps(leafBoxes_[i]) && test(order_[i])) return true;
        } else {
            stack[top++] = node.first;
            stack[top++] = index + 1;
        }
    }
    return false;
}

}  // namespace blobtex
