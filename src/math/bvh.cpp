#include "blobtex/math/bvh.h"

#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <limits>

namespace blobtex {

namespace {
constexpr uint32_t LeafSize = 4;
// Subtrees at least this large are built in parallel with their sibling.
constexpr size_t ParallelBuildSize = 16384;
}  // namespace

Bvh::Bvh(const std::vector<Box>& boxes) {
    // The build works on contiguous entries (box, centre, index), partitioned in place, so each
    // level reads memory in order instead of jumping through the boxes by index.
    std::vector<BuildEntry> entries;  // empty boxes are left out: no query can meet them
    entries.reserve(boxes.size());
    for (uint32_t i = 0; i < boxes.size(); ++i)
        if (!boxes[i].IsEmpty()) entries.push_back({boxes[i], boxes[i].Center(), i});
    // Boxes far larger than the typical one (a ring's around its whole torus, beside the many
    // small ones of what winds through it) are split off at the root: in the median split they
    // would inflate every node on their way down to a leaf, and each query would descend all
    // of those.
    const size_t large = SplitOffLarge(entries);
    if (large > 0 && large < entries.size()) {
        const size_t small = entries.size() - large;
        nodes_.resize(1 + NodeCount(small) + NodeCount(large));
        const uint32_t right = 1 + static_cast<uint32_t>(NodeCount(small));
        Build(entries, 0, small, 1);
        Build(entries, small, entries.size(), right);
        nodes_[0].box = nodes_[1].box;
        nodes_[0].box.Extend(nodes_[right].box);
        nodes_[0].first = right;
        nodes_[0].count = 0;
    } else if (!entries.empty()) {
        nodes_.resize(NodeCount(entries.size()));
        Build(entries, 0, entries.size(), 0);
    }
    // The boxes in leaf order beside the item indices: a leaf's boxes are read in sequence.
    order_.reserve(entries.size());
    leafBoxes_.reserve(entries.size());
    for (const BuildEntry& e : entries) {
        order_.push_back(e.index);
        leafBoxes_.push_back(e.box);
    }
}

// Moves the entries whose box diagonal exceeds LargeBox times the median's to the end (in
// their order); how many.
size_t Bvh::SplitOffLarge(std::vector<BuildEntry>& entries) {
    constexpr double LargeBox = 3;
    if (entries.size() <= 2 * LeafSize) return 0;
    std::vector<double> sizes;
    sizes.reserve(entries.size());
    for (const BuildEntry& e : entries) sizes.push_back(e.box.HalfDiagonal());
    std::nth_element(sizes.begin(), sizes.begin() + static_cast<long>(sizes.size() / 2),
                     sizes.end());
    const double limit = LargeBox * sizes[sizes.size() / 2];
    const auto firstLarge =
        std::stable_partition(entries.begin(), entries.end(),
                              [&](const BuildEntry& e) { return e.box.HalfDiagonal() <= limit; });
    return static_cast<size_t>(entries.end() - firstLarge);
}

// The number of nodes the build makes for n entries: the median split fixes the tree's shape,
// so each subtree's nodes can be placed before it is built (and the halves built in parallel).
size_t Bvh::NodeCount(size_t n) {
    if (n <= LeafSize) return 1;
    return 1 + NodeCount(n / 2) + NodeCount(n - n / 2);
}

// Median split on the longest axis of the centres' bounds: O(n log n), balanced, and good
// enough for blob supports, which are similar in size. Node `index` and its subtree occupy
// nodes_[index, index + NodeCount(end - begin)).
void Bvh::Build(std::vector<BuildEntry>& entries, size_t begin, size_t end, uint32_t index) {
    Box bounds, centerBounds;
    for (size_t i = begin; i < end; ++i) {
        bounds.Extend(entries[i].box);
        centerBounds.Extend(entries[i].center);
    }
    nodes_[index].box = bounds;
    if (end - begin <= LeafSize) {
        nodes_[index].first = static_cast<uint32_t>(begin);
        nodes_[index].count = static_cast<uint32_t>(end - begin);
        return;
    }
    const Vec3 extent = centerBounds.Extent();
    const int axis =
        extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    const size_t mid = (begin + end) / 2;
    std::nth_element(
        entries.begin() + static_cast<long>(begin), entries.begin() + static_cast<long>(mid),
        entries.begin() + static_cast<long>(end), [axis](const BuildEntry& a, const BuildEntry& b) {
            return a.center[axis] < b.center[axis];
        });
    const uint32_t left = index + 1;  // the left child follows its parent
    const uint32_t right = left + static_cast<uint32_t>(NodeCount(mid - begin));
    nodes_[index].first = right;
    nodes_[index].count = 0;
    if (end - begin >= ParallelBuildSize) {
        tbb::parallel_invoke([&] { Build(entries, begin, mid, left); },
                             [&] { Build(entries, mid, end, right); });
    } else {
        Build(entries, begin, mid, left);
        Build(entries, mid, end, right);
    }
}

void Bvh::RenumberInLeafOrder() {
    for (uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
}

const Box& Bvh::Bounds() const {
    static const Box empty;
    return nodes_.empty() ? empty : nodes_[0].box;
}

void Bvh::Query(const Ray& ray, const Vec3& inv, double tMin, double tMax,
                std::vector<Crossing>& out) const {
    if (nodes_.empty()) return;
    uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const BvhNode& node = nodes_[stack[--top]];
        double t0, t1;
        if (!IntersectBox(node.box, ray.origin, inv, tMin, tMax, &t0, &t1)) continue;
        if (node.count > 0) {
            for (uint32_t i = node.first; i < node.first + node.count; ++i) {
                const uint32_t item = order_[i];
                if (IntersectBox(leafBoxes_[i], ray.origin, inv, tMin, tMax, &t0, &t1))
                    out.push_back({item, t0, t1});
            }
        } else {
            const uint32_t self = static_cast<uint32_t>(&node - nodes_.data());
            stack[top++] = node.first;
            stack[top++] = self + 1;
        }
    }
}

double Bvh::NextEntry(const Ray& ray, const Vec3& inv, double tMin, double tMax) const {
    double best = std::numeric_limits<double>::infinity();
    if (nodes_.empty()) return best;
    double t0, t1;
    if (!IntersectBox(nodes_[0].box, ray.origin, inv, tMin, tMax, &t0, &t1)) return best;
    // Front to back: of two children the nearer is taken first, so the first box found is
    // already close and prunes the farther subtrees by their entry.
    struct Entry {
        uint32_t node;
        double t0;
    };
    Entry stack[64];
    int top = 0;
    stack[top++] = {0, t0};
    while (top > 0) {
        const Entry e = stack[--top];
        if (e.t0 >= best) continue;
        const BvhNode& node = nodes_[e.node];
        if (node.count > 0) {
            for (uint32_t i = node.first; i < node.first + node.count; ++i)
                if (IntersectBox(leafBoxes_[i], ray.origin, inv, tMin, std::min(tMax, best), &t0,
                                 &t1))
                    best = std::min(best, t0);
            if (best <= tMin) return best;  // inside a box already: nothing comes earlier
            continue;
        }
        const uint32_t left = e.node + 1, right = node.first;
        double l0, r0;
        const double limit = std::min(tMax, best);
        const bool hitLeft = IntersectBox(nodes_[left].box, ray.origin, inv, tMin, limit, &l0, &t1);
        const bool hitRight =
            IntersectBox(nodes_[right].box, ray.origin, inv, tMin, limit, &r0, &t1);
        if (hitLeft && hitRight) {
            const bool leftFirst = l0 <= r0;
            stack[top++] = leftFirst ? Entry{right, r0} : Entry{left, l0};  // the farther
            stack[top++] = leftFirst ? Entry{left, l0} : Entry{right, r0};
        } else if (hitLeft) {
            stack[top++] = {left, l0};
        } else if (hitRight) {
            stack[top++] = {right, r0};
        }
    }
    return best;
}

void Bvh::Overlapping(const Box& box, std::vector<uint32_t>& out) const {
    AnyOverlapping(box, [&](uint32_t item) {
        out.push_back(item);
        return false;
    });
}

void Bvh::Containing(const Vec3& p, std::vector<uint32_t>& out) const {
    Overlapping(Box{p, p}, out);
}

}  // namespace blobtex
