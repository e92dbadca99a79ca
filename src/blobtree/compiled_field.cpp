#include "blobtex/blobtree/compiled_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "blobtex/blobtree/compiled_sum.h"
#include "blobtex/blobtree/eq3_shares.h"
#include "blobtex/blobtree/node_ref.h"
#include "blobtex/blobtree/point_batch.h"
#include "blobtex/blobtree/primitive.h"
#include "blobtex/blobtree/sum_terms.h"
#include "blobtex/blobtree/warp.h"
#include "blobtex/skeleton/circle.h"
#include "blobtex/skeleton/segment_geometry.h"

namespace blobtex {

namespace {

// Per-thread scratch lists, one per nesting level: a compiled sum below a CSG item evaluates
// its own field while the outer field is still iterating its lists. No allocation once warm.
template <class T>
class Scratch {
  public:
    Scratch() {
        Levels& l = Pool();
        if (l.depth == l.lists.size()) l.lists.push_back(std::make_unique<std::vector<T>>());
        list_ = l.lists[l.depth++].get();
        list_->clear();
    }
    ~Scratch() { --Pool().depth; }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    std::vector<T>& operator*() { return *list_; }

  private:
    struct Levels {
        std::vector<std::unique_ptr<std::vector<T>>> lists;
        size_t depth = 0;
    };
    static Levels& Pool() {
        thread_local Levels levels;
        return levels;
    }
    std::vector<T>* list_;
};

// The poly-lines met in a loop over items: each keeps what its segments gave so far, merged
// (the largest value, or the least for a negative strength). Allocated only when one is met.
template <class T>
class PieceMerge {
  public:
    struct Entry {
        uint32_t group;
        T kept;
        size_t term;  // the position in the active list of the segment that gave `kept`
    };
    template <class Merge>
    void Add(uint32_t group, const T& x, size_t term, const Merge& merge) {
        if (!list_) list_.emplace();
        for (Entry& e : **list_) {
            if (e.group == group) {
                merge(e, x, term);
                return;
            }
        }
        (**list_).push_back({group, x, term});
    }
    template <class Visit>
    void ForEach(const Visit& visit) {
        if (list_)
            for (const Entry& e : **list_) visit(e);
    }

  private:
    std::optional<Scratch<Entry>> list_;
};

// Whether a poly-line's segments are better items of their own than the poly-line one item
// with its own BVH: each point is inside about 2R/ℓ segments' supports (ℓ their mean length),
// all evaluated at each step, and each cuts the ray's spans. Measured on helices of 25 to 200
// vertices: split, 2.5× faster at 2R/ℓ = 1, 1.5× at 2, even at 4, 2× slower at 9.
bool WorthSplitting(const std::vector<CapsuleForm>& pieces) {
    if (pieces.size() < 2) return false;
    double length = 0;
    for (const CapsuleForm& p : pieces) length += glm::length(p.to - p.from);
    return 2 * pieces[0].radius * static_cast<double>(pieces.size()) <= 6 * length;
}

// A sum below a node the flat form cannot express is compiled into a group of its own once it
// has this many terms (below that, its plain loop is as fast as a BVH query).
constexpr size_t GroupThreshold = 8;

// Whether the node is a sum (through affine transforms).
bool IsSum(const Node& n) {
    const Node* m = &n;
    while (m->AffineToChild()) m->ForEachChild([&](const Node& c) { m = &c; });
    return m->Role() == NodeRole::Sum;
}

// The uniform scale σ of a similarity (Aᵀ A = σ² I), or 0 when A is not one. Folding a
// capsule needs distances to scale uniformly: r_world = r_local / σ.
double SimilarityScale(const Mat3& a) {
    const Mat3 ata = glm::transpose(a) * a;
    const double s2 = (ata[0][0] + ata[1][1] + ata[2][2]) / 3;
    if (!(s2 > 0)) return 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (std::abs(ata[i][j] - (i == j ? s2 : 0.0)) > 1e-12 * s2) return 0;
    return std::sqrt(s2);
}

// Value and Lipschitz bounds of a capsule or ring term over a range of distances to its
// skeleton (for a capsule along [a, b], exact: the distance to a convex skeleton is convex along
// a segment, so its maximum is at an end).
template <class Term>
RegionBound CapsuleBoundOverDistances(const Term& c, double dLo, double dHi) noexcept {
    if (dLo >= c.radius) return {Interval(0), 0};
    const auto value = [&](double r) {
        const double s = r * r * c.invRSq;
        return s >= 1 ? 0.0 : c.k[0] + s * (c.k[1] + s * (c.k[2] + s * c.k[3]));
    };
    const auto slope = [&](double r) {  // |d(c f)/dr| = |h'(s)| 2r/R²
        const double s = r * r * c.invRSq;
        if (s >= 1) return 0.0;
        return std::abs((c.k[1] + s * (2 * c.k[2] + s * (3 * c.k[3]))) * 2 * r * c.invRSq);
    };
    const double v0 = value(dHi), v1 = value(dLo);  // f decreases with r; c < 0 flips it
    RegionBound out{Interval(std::min(v0, v1), std::max(v0, v1)), c.lipschitz};
    // |f'| rises up to the peak distance and falls after it.
    if (dHi <= c.peak) out.lipschitz = std::min(c.lipschitz, slope(dHi) * (1 + 1e-12));
    if (dLo >= c.peak) out.lipschitz = std::min(c.lipschitz, slope(dLo) * (1 + 1e-12));
    return out;
}

// The least of d0 + s·u - 4δ·u(1 - u) over u in [0, 1]: the distance along a chord from its
// end (d0, slope s there: a lower bound, the distance being convex) less the most a curve within
// 4δ·u(1 - u) of the chord can come closer.
double LeastNearChordEnd(double d0, double s, double deviation) noexcept {
    const double u = (4 * deviation - s) / (8 * deviation);
    if (!(u > 0)) return d0;
    if (u >= 1) return d0 + s;
    return d0 - (4 * deviation - s) * (4 * deviation - s) / (16 * deviation);
}

// Over a curve from a to b within 4δ·u(1 - u) of [a, b] at parameter u (on it for δ = 0): the
// distance is within δ of the segment's range, and near each end within the profile of its
// tangent there — a ray leaving a surface is not held back by the deviation it has not yet
// made.
RegionBound CapsuleBound(const CompiledField::CapsuleTerm& c, const Vec3& a, const Vec3& b,
                         double deviation = 0) noexcept {
    double dLo = detail::SegmentSegmentDistance(a, b, c.a, c.a + c.ab) - deviation;
    if (dLo >= c.radius) return {Interval(0), 0};
    const SkeletonQuery qa = c.Closest(a), qb = c.Closest(b);
    if (deviation > 0) {
        if (qa.distance > 0)
            dLo = std::max(
                dLo, LeastNearChordEnd(qa.distance, glm::dot(b - a, a - qa.closest) / qa.distance,
                                       deviation));
        if (qb.distance > 0)
            dLo = std::max(
                dLo, LeastNearChordEnd(qb.distance, glm::dot(a - b, b - qb.closest) / qb.distance,
                                       deviation));
        if (dLo >= c.radius) return {Interval(0), 0};
    }
    return CapsuleBoundOverDistances(c, std::max(0.0, dLo),
                                     std::max(qa.distance, qb.distance) + deviation);
}

// The same for a ring along [a, b], from the range of distances to its circle.
RegionBound RingBound(const RingTerm& ring, const Vec3& a, const Vec3& b) noexcept {
    const Interval d = RingDistanceRange(ring.Form(), a, b);
    return CapsuleBoundOverDistances(ring, std::max(0.0, d.lo), d.hi);
}

}  // namespace

CompiledField::CompiledField(const Node& root, double iso, FieldEvaluator evaluator)
    : iso_(iso), evaluator_(evaluator) {
    affines_.push_back({});  // index 0: the identity
    warps_.push_back({});    // index 0: no warp
    groups_.push_back({});   // index 0: no group
    rings_.push_back({});    // index 0: no ring
    Flatten(root);
    std::vector<Box> boxes;
    boxes.reserve(items_.size());
    for (const Item& item : items_) {
        const Box b = ItemBox(item);
        bounds_.Extend(b);
        // Items that can be non-zero outside their box are always active, not in the BVH.
        boxes.push_back(item.node->VanishesOutsideSupport() ? b : Box::Empty());
    }
    bvh_ = Bvh(boxes);
    // Items in the order of the BVH's leaves: the items one ray or point meets are then close
    // in memory (in file order each would be a cache miss, and the cost per ray grew with n).
    std::vector<uint32_t> order = bvh_.LeafOrder();
    for (uint32_t i = 0; i < items_.size(); ++i)
        if (boxes[i].IsEmpty()) order.push_back(i);  // the always-active ones, at the end
    Reorder(order);
    bvh_.RenumberInLeafOrder();
    std::vector<double> sizes;
    sizes.reserve(items_.size());
    const size_t inBvh = bvh_.LeafOrder().size();
    for (uint32_t i = 0; i < items_.size(); ++i) {
        if (i >= inBvh && !items_[i].node->VanishesOutsideSupport()) alwaysActive_.push_back(i);
        if (i < inBvh || !items_[i].node->VanishesOutsideSupport()) everyItem_.push_back(i);
        const Box b = ItemBox(items_[i]);
        if (!b.IsEmpty()) sizes.push_back(2 * b.HalfDiagonal());
    }
    size_ = bounds_.IsEmpty() ? 1.0 : std::max(2 * bounds_.HalfDiagonal(), 1e-12);
    if (!sizes.empty()) {
        std::nth_element(sizes.begin(), sizes.begin() + static_cast<long>(sizes.size() / 2),
                         sizes.end());
        typicalItemSize_ = sizes[sizes.size() / 2];
    }
    const Vec3 all = bounds_.IsEmpty() ? Vec3(0) : bounds_.Center();
    const double allRadius = bounds_.IsEmpty() ? 0 : bounds_.HalfDiagonal();
    // A poly-line is as Lipschitz as its worst segment, not their sum.
    std::vector<double> groupLipschitz(groups_.size(), 0.0);
    for (const Item& item : items_) {
        double l;
        if (item.kind == ItemKind::Capsule) {
            l = capsules_[item.index].lipschitz;
        } else if (item.warp != 0) {
            l = BoundItemOver(item, Ball{all, allRadius}).lipschitz;
        } else if (item.kind == ItemKind::AffineCapsule) {
            l = capsules_[item.index].lipschitz * affines_[item.affine].stretch;
        } else {
            const FoldedAffine& f = affines_[item.affine];
            l = f.stretch *
                item.node->LipschitzBound(Ball{f.localFromWorld.Apply(all), allRadius * f.stretch});
        }
        if (item.group == 0) {
            globalLipschitz_ += l;
        } else {
            groupLipschitz[item.group] = std::max(groupLipschitz[item.group], l);
        }
    }
    for (double l : groupLipschitz) globalLipschitz_ += l;
}

void CompiledField::Reorder(const std::vector<uint32_t>& order) {
    std::vector<Item> items;
    std::vector<CapsuleTerm> capsules;
    items.reserve(items_.size());
    capsules.reserve(capsules_.size());
    for (uint32_t i : order) {
        Item item = items_[i];
        if (IsInlined(item)) {
            capsules.push_back(capsules_[item.index]);
            item.index = static_cast<uint32_t>(capsules.size() - 1);
        }
        items.push_back(item);
    }
    items_ = std::move(items);
    capsules_ = std::move(capsules);
}

void CompiledField::Flatten(const Node& root) {
    // Tree evaluation keeps transforms and warps as items: the reference walks the tree as
    // written.
    const OpenSpaceChanges open =
        evaluator_ == FieldEvaluator::Compiled ? OpenSpaceChanges::Yes : OpenSpaceChanges::No;
    struct Space {
        uint32_t affine = UINT32_MAX, warp = 0;
    };
    std::vector<Space> spaces = {{0, 0}};  // space 0, the root's: the identity
    rootIsSum_ = ForEachSumTerm(root, open, [&](const SumTerm& t) {
        if (t.space >= spaces.size()) spaces.resize(t.space + 1);
        Space& space = spaces[t.space];
        if (space.affine == UINT32_MAX) {  // F(p) = G(M p): the term's items see the composed map
            const Affine& a = t.localFromSum;
            affines_.push_back({a, a.Inverse(), SpectralNorm(a.linear), SimilarityScale(a.linear)});
            space.affine = static_cast<uint32_t>(affines_.size() - 1);
            if (t.warp) space.warp = WarpIndex(*t.warp, t.warpFromSum);
        }
        AddItem(*t.node, space.affine, space.warp);
    });
}

std::unique_ptr<Node> CompiledField::CompileSubtree(const Node& n) const {
    if (n.AsPrimitive()) return nullptr;
    if (IsSum(n) && SumTermCount(n) >= GroupThreshold)
        return std::make_unique<CompiledSum>(n, iso_);
    // Anything else — a small sum too — is rebuilt only if something below it compiles.
    std::vector<std::unique_ptr<Node>> children;
    bool compiled = false;
    n.ForEachChild([&](const Node& c) {
        std::unique_ptr<Node> k = CompileSubtree(c);
        compiled |= k != nullptr;
        children.push_back(k ? std::move(k) : std::make_unique<NodeRef>(c));
    });
    return compiled ? n.WithChildren(std::move(children)) : nullptr;
}

uint32_t CompiledField::WarpIndex(const Warp& warp, const Affine& warpFromWorld) {
    // Spaces below one warp share its entry: a loop over items maps a point through it once.
    for (uint32_t i = 1; i < warps_.size(); ++i)
        if (warps_[i].warp == &warp && warps_[i].warpFromWorld.linear == warpFromWorld.linear &&
            warps_[i].warpFromWorld.offset == warpFromWorld.offset)
            return i;
    warps_.push_back(
        {&warp, warpFromWorld, warpFromWorld.Inverse(), SpectralNorm(warpFromWorld.linear)});
    return static_cast<uint32_t>(warps_.size() - 1);
}

void CompiledField::AddItem(const Node& n, uint32_t affine, uint32_t warp) {
    Item item;
    item.node = &n;
    item.warp = warp;
    if (evaluator_ == FieldEvaluator::Compiled) {
        // A subtree keeps its structure; its large sums become compiled groups.
        if (std::unique_ptr<Node> compiled = CompileSubtree(n)) {
            item.node = compiled.get();
            subtrees_.push_back(std::move(compiled));
        }
    }
    item.affine = affine;
    item.primitive = n.AsPrimitive();
    item.kind = item.primitive ? ItemKind::Primitive : ItemKind::Subtree;
    if (evaluator_ == FieldEvaluator::Compiled && item.primitive) {
        // A point or line is one capsule term; a poly-line one per segment, grouped.
        const Skeleton& skeleton = item.primitive->GetSkeleton();
        std::vector<CapsuleForm> pieces = skeleton.CapsulePieces();
        if (!WorthSplitting(pieces)) pieces.clear();
        if (pieces.empty())
            if (const std::optional<CapsuleForm> c = skeleton.Capsule()) pieces.push_back(*c);
        // Folded into the space the item is seen in (a similarity), else kept in its own
        // (AffineCapsule; not below a warp).
        const FoldedAffine& f = affines_[affine];
        const bool folded = f.similarity != 0, own = !folded && warp == 0;
        const Affine& map = folded ? f.worldFromLocal : Affine{};
        if (!pieces.empty() && (folded || own) &&
            MakeCapsuleTerm(*item.primitive, pieces[0], map, folded ? f.similarity : 1.0)) {
            item.kind = own ? ItemKind::AffineCapsule
                            : (warp != 0 ? ItemKind::WarpedCapsule : ItemKind::Capsule);
            if (pieces.size() > 1) {
                item.group = static_cast<uint32_t>(groups_.size());
                groups_.push_back({item.primitive->Strength() > 0});
            }
            for (const CapsuleForm& piece : pieces) {
                item.index = static_cast<uint32_t>(capsules_.size());
                capsules_.push_back(
                    *MakeCapsuleTerm(*item.primitive, piece, map, folded ? f.similarity : 1.0));
                items_.push_back(item);
            }
            return;
        }
        if (folded && warp == 0)
            if (const std::optional<RingTerm> r =
                    MakeRingTerm(*item.primitive, map, f.similarity)) {
                item.ring = static_cast<uint32_t>(rings_.size());
                rings_.push_back(*r);
            }
    }
    items_.push_back(item);
}

Box CompiledField::ItemBox(const Item& item) const {
    const Box seen = SeenBox(item);
    if (item.warp == 0 || seen.IsEmpty()) return seen;
    const FoldedWarp& w = warps_[item.warp];
    if (item.kind == ItemKind::WarpedCapsule) {
        const CapsuleTerm& c = capsules_[item.index];
        return TransformBox(w.warp->ForwardBoxOfCapsule(c.a, c.a + c.ab, c.radius),
                            w.worldFromWarp);
    }
    return TransformBox(w.warp->ForwardBox(seen), w.worldFromWarp);
}

Box CompiledField::SeenBox(const Item& item) const {
    if (IsCapsuleWhereSeen(item)) {
        const CapsuleTerm& c = capsules_[item.index];
        Box b;
        b.Extend(c.a);
        b.Extend(c.a + c.ab);
        return b.Expanded(c.radius);
    }
    if (item.kind == ItemKind::AffineCapsule) {
        // The segment's image, widened by the image of the support ball: an ellipsoid whose
        // extent along world axis i is R·|row i of the map|.
        const CapsuleTerm& c = capsules_[item.index];
        const Affine& w = affines_[item.affine].worldFromLocal;
        Box b;
        b.Extend(w.Apply(c.a));
        b.Extend(w.Apply(c.a + c.ab));
        const Mat3 m = glm::transpose(w.linear);  // its columns are the rows of the map
        const Vec3 reach = c.radius * Vec3(glm::length(m[0]), glm::length(m[1]), glm::length(m[2]));
        return {b.lo - reach, b.hi + reach};
    }
    const Box local = item.node->SupportBox();
    if (item.affine == 0 || local.IsEmpty()) return local;
    return TransformBox(local, affines_[item.affine].worldFromLocal);
}

Vec3 CompiledField::LocalPoint(const Item& item, const Vec3& p, WarpedPoint& last) const noexcept {
    const Vec3& q = SeenPoint(item, p, last);
    return item.affine == 0 ? q : affines_[item.affine].localFromWorld.Apply(q);
}

const Vec3& CompiledField::SeenPoint(const Item& item, const Vec3& p,
                                     WarpedPoint& last) const noexcept {
    if (item.warp == 0) return p;
    if (last.warp != item.warp) {
        const FoldedWarp& w = warps_[item.warp];
        last = {item.warp, w.warp->Inverse(w.warpFromWorld.Apply(p))};
    }
    return last.point;
}

FieldSample CompiledField::SampleSeen(const Item& item, const Vec3& q) const noexcept {
    if (IsCapsuleWhereSeen(item)) return capsules_[item.index].Sample(q);
    if (item.affine == 0) return item.node->Sample(q);
    const FoldedAffine& f = affines_[item.affine];
    FieldSample s = item.kind == ItemKind::AffineCapsule
                        ? capsules_[item.index].Sample(f.localFromWorld.Apply(q))
                        : item.node->Sample(f.localFromWorld.Apply(q));
    s.gradient = glm::transpose(f.localFromWorld.linear) * s.gradient;  // chain rule
    return s;
}

FieldSample CompiledField::SampleItem(const Item& item, const Vec3& p,
                                      WarpedPoint& last) const noexcept {
    if (item.kind == ItemKind::Capsule) return capsules_[item.index].Sample(p);
    if (item.ring != 0) return rings_[item.ring].Sample(p);
    FieldSample s = SampleSeen(item, SeenPoint(item, p, last));
    if (item.warp != 0 && s.gradient != Vec3(0)) {  // ∇F = Bᵀ J_{W⁻¹}(B p)ᵀ ∇G
        const FoldedWarp& w = warps_[item.warp];
        if (!last.hasJacobian) {
            last.jacobian = w.warp->InverseJacobian(w.warpFromWorld.Apply(p));
            last.hasJacobian = true;
        }
        s.gradient =
            glm::transpose(w.warpFromWorld.linear) * (glm::transpose(last.jacobian) * s.gradient);
    }
    return s;
}

double CompiledField::ValueSeen(const Item& item, const Vec3& q) const noexcept {
    if (IsCapsuleWhereSeen(item)) return capsules_[item.index].Value(q);
    if (item.affine == 0) return item.node->Value(q);
    const Vec3 local = affines_[item.affine].localFromWorld.Apply(q);
    if (item.kind == ItemKind::AffineCapsule) return capsules_[item.index].Value(local);
    return item.node->Value(local);
}

double CompiledField::ValueItem(const Item& item, const Vec3& p, WarpedPoint& last) const noexcept {
    if (item.kind == ItemKind::Capsule) return capsules_[item.index].Value(p);
    if (item.ring != 0) return rings_[item.ring].Value(p);  // in world space
    return ValueSeen(item, SeenPoint(item, p, last));
}

RegionBound CompiledField::BoundSeenAlong(const Item& item, const Vec3& a, const Vec3& b,
                                          double deviation) const noexcept {
    if (IsCapsuleWhereSeen(item)) return CapsuleBound(capsules_[item.index], a, b, deviation);
    // Within `near` of [la, lb] in the node's own space (near > 0 only under warps).
    const auto bound = [&](const Vec3& la, const Vec3& lb, double near) {
        if (item.kind == ItemKind::AffineCapsule)
            return CapsuleBound(capsules_[item.index], la, lb, near);
        return near > 0 ? item.node->BoundNear(la, lb, near) : item.node->BoundAlong(la, lb);
    };
    if (item.affine == 0) return bound(a, b, deviation);
    // Affine maps keep a segment a segment and widen a tube by at most ‖A‖₂; |∇F| = |Aᵀ ∇G| ≤
    // ‖A‖₂ |∇G|.
    const FoldedAffine& f = affines_[item.affine];
    RegionBound r =
        bound(f.localFromWorld.Apply(a), f.localFromWorld.Apply(b), deviation * f.stretch);
    r.lipschitz *= f.stretch;
    return r;
}

RegionBound CompiledField::BoundSeenOver(const Item& item, const Ball& region) const noexcept {
    if (item.ring != 0) {  // in world space; the distance is 1-Lipschitz too
        const RingTerm& r = rings_[item.ring];
        const double d = r.Nearest(region.center).distance;
        return CapsuleBoundOverDistances(r, std::max(0.0, d - region.radius), d + region.radius);
    }
    if (IsCapsuleWhereSeen(item)) {
        // The distance is 1-Lipschitz: over the ball it is within ρ of the centre's.
        const CapsuleTerm& c = capsules_[item.index];
        const double d = c.Distance(region.center);
        return CapsuleBoundOverDistances(c, std::max(0.0, d - region.radius), d + region.radius);
    }
    if (item.affine == 0) return item.node->Bound(region);
    const FoldedAffine& f = affines_[item.affine];
    const Ball local{f.localFromWorld.Apply(region.center), region.radius * f.stretch};
    RegionBound b;
    if (item.kind == ItemKind::AffineCapsule) {
        const CapsuleTerm& c = capsules_[item.index];
        const double d = c.Distance(local.center);
        b = CapsuleBoundOverDistances(c, std::max(0.0, d - local.radius), d + local.radius);
    } else {
        b = item.node->Bound(local);
    }
    b.lipschitz *= f.stretch;
    return b;
}

RegionBound CompiledField::BoundItemOver(const Item& item, const Ball& region) const noexcept {
    if (item.warp == 0) return BoundSeenOver(item, region);
    // The ball through B, then W⁻¹: a ball of radius ρ‖B‖ sup‖J_{W⁻¹}‖ around the centre's image.
    const FoldedWarp& w = warps_[item.warp];
    const Ball outer{w.warpFromWorld.Apply(region.center), region.radius * w.stretch};
    const double stretch = w.warp->InverseStretchBound(outer);
    RegionBound b =
        BoundSeenOver(item, Ball{w.warp->Inverse(outer.center), outer.radius * stretch});
    b.lipschitz *= stretch * w.stretch;
    return b;
}

RegionBound CompiledField::BoundItem(const Item& item, const Vec3& a, const Vec3& b,
                                     const WarpedSegment* warped) const noexcept {
    if (item.kind == ItemKind::Capsule) return CapsuleBound(capsules_[item.index], a, b);
    if (item.ring != 0) return RingBound(rings_[item.ring], a, b);  // in world space
    if (item.warp == 0) return BoundSeenAlong(item, a, b, 0);
    RegionBound r =
        warped->Bound([&](const Vec3& la, const Vec3& lb,
                          double deviation) { return BoundSeenAlong(item, la, lb, deviation); },
                      [&](const Ball& image) { return BoundSeenOver(item, image); });
    r.lipschitz *= warps_[item.warp].stretch;  // B keeps segments segments
    return r;
}

// A poly-line's value and gradient are its nearest segment's: the one with the largest value
// (the least, for a negative strength).
template <class Merge>
void CompiledField::AddPieceSample(const Item& item, const FieldSample& s, size_t term,
                                   Merge& pieces) const {
    const bool takesMax = groups_[item.group].takesMax;
    pieces.Add(item.group, s, term, [&](auto& e, const FieldSample& x, size_t k) {
        if (takesMax ? x.value > e.kept.value : x.value < e.kept.value) e.kept = x, e.term = k;
    });
}

double CompiledField::Value(const Vec3& p, const std::vector<uint32_t>& active) const noexcept {
    double f = 0;
    uint64_t inlined = 0;
    WarpedPoint last;
    PieceMerge<double> pieces;
    for (size_t k = 0; k < active.size(); ++k) {
        const Item& item = items_[active[k]];
        inlined += EvaluatedHere(item);
        const double v = ValueItem(item, p, last);
        if (item.group == 0) {
            f += v;
        } else {
            const bool takesMax = groups_[item.group].takesMax;
            pieces.Add(item.group, v, k, [&](auto& e, double x, size_t) {
                e.kept = takesMax ? std::max(e.kept, x) : std::min(e.kept, x);
            });
        }
    }
    pieces.ForEach([&](const auto& e) { f += e.kept; });
    ThreadEvaluationCounters().fields += inlined;  // the others count themselves
    return f;
}

// A poly-line's bound from its segments': the largest (least) of functions lies between the
// largest (least) of their lower and of their upper bounds, and is as Lipschitz as the worst.
void CompiledField::MergePieceBound(const Item& item, RegionBound& kept,
                                    const RegionBound& next) const noexcept {
    if (groups_[item.group].takesMax) {
        kept.value = Interval(std::max(kept.value.lo, next.value.lo),
                              std::max(kept.value.hi, next.value.hi));
    } else {
        kept.value = Interval(std::min(kept.value.lo, next.value.lo),
                              std::min(kept.value.hi, next.value.hi));
    }
    kept.lipschitz = std::max(kept.lipschitz, next.lipschitz);
}

// Σ over the terms of the items' bounds, a poly-line's from its segments'.
template <class BoundOf>
RegionBound CompiledField::SumOfBounds(const std::vector<uint32_t>& active,
                                       const BoundOf& boundOf) const noexcept {
    RegionBound sum;
    uint64_t inlined = 0;
    PieceMerge<RegionBound> pieces;
    for (size_t k = 0; k < active.size(); ++k) {
        const Item& item = items_[active[k]];
        inlined += EvaluatedHere(item);
        const RegionBound bound = boundOf(item);
        if (item.group == 0) {
            sum.value += bound.value;
            sum.lipschitz += bound.lipschitz;
        } else {
            pieces.Add(item.group, bound, k, [&](auto& e, const RegionBound& x, size_t) {
                MergePieceBound(item, e.kept, x);
            });
        }
    }
    pieces.ForEach([&](const auto& e) {
        sum.value += e.kept.value;
        sum.lipschitz += e.kept.lipschitz;
    });
    ThreadEvaluationCounters().bounds += inlined;
    return sum;
}

RegionBound CompiledField::BoundAlong(const Vec3& a, const Vec3& b,
                                      const std::vector<uint32_t>& active) const noexcept {
    uint32_t lastWarp = 0;  // the items below one warp share its image of [a, b]
    std::optional<WarpedSegment> warped;
    return SumOfBounds(active, [&](const Item& item) {
        if (item.warp != 0 && item.warp != lastWarp) {
            const FoldedWarp& w = warps_[item.warp];
            warped.emplace(*w.warp, w.warpFromWorld.Apply(a), w.warpFromWorld.Apply(b));
            lastWarp = item.warp;
        }
        return BoundItem(item, a, b, warped ? &*warped : nullptr);
    });
}

// F and ∇F over the terms, telling `onTerm(value, position in active)` each term's value: an
// item, or a poly-line for its nearest segment.
template <class OnTerm>
FieldSample CompiledField::SumOfSamples(const Vec3& p, const std::vector<uint32_t>& active,
                                        WarpedPoint& last, const OnTerm& onTerm) const {
    FieldSample sum;
    uint64_t inlined = 0;
    PieceMerge<FieldSample> pieces;
    for (size_t k = 0; k < active.size(); ++k) {
        const Item& item = items_[active[k]];
        inlined += EvaluatedHere(item);
        const FieldSample s = SampleItem(item, p, last);
        if (item.group == 0) {
            sum.value += s.value;
            sum.gradient += s.gradient;
            onTerm(s.value, k);
        } else {
            AddPieceSample(item, s, k, pieces);
        }
    }
    pieces.ForEach([&](const auto& e) {
        sum.value += e.kept.value;
        sum.gradient += e.kept.gradient;
        onTerm(e.kept.value, e.term);
    });
    ThreadEvaluationCounters().fields += inlined;
    return sum;
}

FieldSample CompiledField::SampleWithShares(const Vec3& p, const std::vector<uint32_t>& active,
                                            std::vector<PrimitiveWeight>& weights) const {
    weights.clear();
    // The terms of the sum: each item, or each poly-line for its segments (`terms` holds the
    // position in `active` of the item standing for each).
    Scratch<double> scratch;
    std::vector<double>& values = *scratch;
    Scratch<uint32_t> termScratch;
    std::vector<uint32_t>& terms = *termScratch;
    WarpedPoint last;
    const FieldSample sum = SumOfSamples(p, active, last, [&](double value, size_t term) {
        values.push_back(value);
        terms.push_back(static_cast<uint32_t>(term));
    });
    if (!rootIsSum_) {  // one item, the root itself: it hands out its own weights
        if (!active.empty()) {
            const Item& item = items_[active[0]];
            item.node->AccumulateWeights(LocalPoint(item, p, last), 1.0, weights);
        }
        return sum;
    }
    // Eq. 3 over the terms; a subtree splits its share.
    GiveEq3Shares(values.data(), values.size(), 1.0, [&](size_t k, double share) {
        const Item& item = items_[active[terms[k]]];
        const Vec3 local = LocalPoint(item, p, last);
        if (item.primitive) {
            weights.push_back({item.primitive, share, local});
        } else {
            item.node->AccumulateWeights(local, share, weights);
        }
    });
    return sum;
}

void CompiledField::ActiveAt(const Vec3& p, std::vector<uint32_t>& active) const {
    active = alwaysActive_;
    bvh_.Containing(p, active);
}

double CompiledField::Value(const Vec3& p) const {
    Scratch<uint32_t> scratch;
    ActiveAt(p, *scratch);
    return Value(p, *scratch);
}

void CompiledField::Values(const double* xyz, size_t n, double* out) const {
    static_assert(ValuesBatch == PointBatch::Capacity);
    // A batch whose box meets more items than this is evaluated point by point, each point
    // looking up its own few items.
    constexpr size_t MaxShared = 32;
    Scratch<uint32_t> scratch, others;
    std::vector<uint32_t>& rest = *others;
    // A small model's items are all evaluated over every batch (those a point is outside add
    // exact zeros): no box, no look-up.
    const bool few = everyItem_.size() <= MaxShared;
    PointBatch batch;
    for (size_t begin = 0; begin < n; begin += ValuesBatch) {
        const size_t m = std::min(ValuesBatch, n - begin);
        batch.Gather(xyz + 3 * begin, m, !few);
        double* o = out + begin;
        if (!few) ActiveOver(batch.box, *scratch);
        const std::vector<uint32_t>& active = few ? everyItem_ : *scratch;
        if (active.size() > MaxShared) {
            for (size_t i = 0; i < m; ++i) o[i] = Value(Vec3(batch.x[i], batch.y[i], batch.z[i]));
            continue;
        }
        rest.clear();
        uint64_t inlined = 0;
        for (uint32_t k : active) {
            const Item& item = items_[k];
            if (item.kind == ItemKind::Capsule && item.group == 0) {
                if (inlined == 0)
                    SetCapsuleValues(capsules_[item.index], batch, o);
                else
                    AddCapsuleValues(capsules_[item.index], batch, o);
                inlined += m;
            } else {
                rest.push_back(k);
            }
        }
        if (inlined == 0) std::fill(o, o + m, 0.0);
        ThreadEvaluationCounters().fields += inlined;
        if (!rest.empty())
            for (size_t i = 0; i < m; ++i)
                o[i] += Value(Vec3(batch.x[i], batch.y[i], batch.z[i]), rest);
    }
}

FieldSample CompiledField::Sample(const Vec3& p, const std::vector<uint32_t>& active) const {
    WarpedPoint last;
    return SumOfSamples(p, active, last, [](double, size_t) {});
}

FieldSample CompiledField::Sample(const Vec3& p) const {
    Scratch<uint32_t> scratch;
    ActiveAt(p, *scratch);
    return Sample(p, *scratch);
}

FieldSample CompiledField::SampleWithShares(const Vec3& p,
                                            std::vector<PrimitiveWeight>& weights) const {
    Scratch<uint32_t> scratch;
    ActiveAt(p, *scratch);
    return SampleWithShares(p, *scratch, weights);
}

void CompiledField::ActiveOver(const Box& box, std::vector<uint32_t>& active) const {
    active = alwaysActive_;
    bvh_.Overlapping(box, active);
}

RegionBound CompiledField::BoundAlong(const Vec3& a, const Vec3& b) const {
    Scratch<uint32_t> scratch;
    Box box;
    box.Extend(a);
    box.Extend(b);
    ActiveOver(box, *scratch);
    return BoundAlong(a, b, *scratch);
}

RegionBound CompiledField::Bound(const Ball& region) const {
    Scratch<uint32_t> scratch;
    ActiveOver(Box::Around(region.center, region.radius), *scratch);
    return SumOfBounds(*scratch, [&](const Item& item) { return BoundItemOver(item, region); });
}

namespace {
// The ray's interval inside the ball |x - c| < R, if any (any direction length: a ray mapped
// into an item's own space keeps its parameter).
bool RayBall(const Ray& ray, const Vec3& c, double R, double* t0, double* t1) {
    const Vec3 oc = ray.origin - c;
    const double a = glm::dot(ray.direction, ray.direction);
    const double b = glm::dot(oc, ray.direction);
    const double disc = b * b - a * (glm::dot(oc, oc) - R * R);
    if (disc <= 0) return false;
    const double h = std::sqrt(disc);
    *t0 = (-b - h) / a;
    *t1 = (-b + h) / a;
    return true;
}

// The ray's interval inside the cylinder of the given radius about c's segment, cut by the
// planes `radius` beyond its ends (a ball for a point): a superset of that capsule's, for a
// third of the work.
bool ClipToCappedCylinder(const CapsuleTerm& c, double radius, const Ray& ray, double* t0,
                          double* t1) {
    if (c.IsPoint()) {
        double s0, s1;
        if (!RayBall(ray, c.a, radius, &s0, &s1)) return false;
        *t0 = std::max(*t0, s0);
        *t1 = std::min(*t1, s1);
        return *t0 < *t1;
    }
    // Along the axis: w·ab/|ab| in [-radius, |ab| + radius], w = x - a.
    const Vec3 w0 = ray.origin - c.a;
    const double l = std::sqrt(LengthSquared(c.ab));
    const double du = glm::dot(ray.direction, c.ab) / l, wu = glm::dot(w0, c.ab) / l;
    if (du != 0) {
        double e0 = (-radius - wu) / du, e1 = (l + radius - wu) / du;
        if (e0 > e1) std::swap(e0, e1);
        *t0 = std::max(*t0, e0);
        *t1 = std::min(*t1, e1);
    } else if (wu <= -radius || wu >= l + radius) {
        return false;
    }
    // Across it: |w - (w·u)u|² < radius², a quadratic in t.
    const Vec3 u = c.ab / l;
    const Vec3 dp = ray.direction - du * u, wp = w0 - wu * u;
    const double A = glm::dot(dp, dp), B = glm::dot(wp, dp), C = glm::dot(wp, wp) - radius * radius;
    if (A > 1e-300) {
        const double disc = B * B - A * C;
        if (disc <= 0) return false;
        const double h = std::sqrt(disc);
        *t0 = std::max(*t0, (-B - h) / A);
        *t1 = std::min(*t1, (-B + h) / A);
    } else if (C >= 0) {
        return false;  // parallel to the axis, outside the cylinder
    }
    return *t0 < *t1;
}
}  // namespace

bool CompiledField::ClipToSupport(uint32_t i, const Ray& ray, double* t0,
                                  double* t1) const noexcept {
    if (items_[i].kind == ItemKind::WarpedCapsule)
        return ClipToWarpedCapsule(items_[i], ray, t0, t1);
    if (items_[i].ring != 0) return rings_[items_[i].ring].ClipToHull(ray, t0, t1);
    const CapsuleView view = CapsuleOf(i);
    const CapsuleTerm* c = view.term;
    if (!c) return true;
    if (view.localFromWorld) {  // the ray in the term's own space: the same parameter t
        const Affine& m = *view.localFromWorld;
        return ClipToCapsule(c, Ray{m.Apply(ray.origin), m.linear * ray.direction}, t0, t1);
    }
    return ClipToCapsule(c, ray, t0, t1);
}

// W⁻¹ carries the ray's stretch [lo, hi] to a curve that stays within δ, the warp's chord
// deviation there, of the chord between the images of its ends, point for point (at the same
// parameter t): where the chord is farther than R + δ from the skeleton, the curve is farther
// than R. So the chord clipped to the capsule of radius R + δ (to a capped cylinder around it,
// cheaper) holds the support: most rays that reach a warped item's box miss its support, and
// this sees it at once (the twist's clips at 0.7 of the instructions sphere tracing took). What is
// left, sphere tracing narrows: the clearance g(t) = dist(W⁻¹(B ray(t)), skeleton) - R moves at
// most as fast as W⁻¹ carries the ray's point (the distance is 1-Lipschitz), so stepping by g/speed
// from either end never passes the support; cut short near the surface of the support or after a
// few steps (what is left is still a valid interval, only wider).
bool CompiledField::ClipToWarpedCapsule(const Item& item, const Ray& ray, double* t0,
                                        double* t1) const noexcept {
    double lo = *t0, hi = *t1;
    if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) return lo < hi;
    const FoldedWarp& w = warps_[item.warp];
    const CapsuleTerm& c = capsules_[item.index];
    const Vec3 o = w.warpFromWorld.Apply(ray.origin), d = w.warpFromWorld.linear * ray.direction;
    const double nearEnough = 0.1 * c.radius;
    {
        const Vec3 a = o + lo * d, b = o + hi * d;
        const double deviation = w.warp->ChordDeviation(a, b);
        if (!std::isfinite(deviation)) return true;  // W⁻¹ jumps (a bend's cut)
        const Vec3 from = w.warp->Inverse(a);
        const Vec3 velocity = (w.warp->Inverse(b) - from) / (hi - lo);
        if (!ClipToCappedCylinder(c, c.radius + deviation, Ray{from - lo * velocity, velocity}, &lo,
                                  &hi))
            return false;
        *t0 = lo;
        *t1 = hi;
        if (deviation <= nearEnough) return true;
    }
    const Vec3 a = o + lo * d, b = o + hi * d;
    const double speed = w.warp->InverseStretchAlong(a, b) * glm::length(d);
    if (!(speed > 0)) return true;
    const auto clearance = [&](double t) {
        return c.Distance(w.warp->Inverse(o + t * d)) - c.radius;
    };
    // Tighter clips paid for their steps on the node benchmark's twist, bend and taper (6 steps
    // to 0.2 R: 2-3.5 % more instructions than 10 steps to 0.1 R; 16 steps to 0.05 R: the same).
    constexpr int MaxSteps = 10;
    // Both ends step in one loop: their chains of dependent evaluations overlap, and a ray
    // that misses stops where the two clear stretches meet.
    double s = lo, e = hi;
    bool sDone = false, eDone = false;
    for (int k = 0; k < MaxSteps && !(sDone && eDone); ++k) {
        if (!sDone) {
            const double g = clearance(s);
            if (g <= nearEnough)
                sDone = true;
            else
                s += g / speed;
        }
        if (!eDone) {
            const double g = clearance(e);
            if (g <= nearEnough)
                eDone = true;
            else
                e -= g / speed;
        }
        if (!(s < e)) return false;  // [lo, s) and (e, hi] are clear: clear all along
    }
    *t0 = s;
    *t1 = e;
    return true;
}

bool CompiledField::HasSpanTerms(const std::vector<uint32_t>& active) const noexcept {
    return std::all_of(active.begin(), active.end(), [&](uint32_t i) {
        return IsInlined(items_[i]) || rings_[items_[i].ring].chordBounds;
    });
}

bool CompiledField::SpanTerms(const Ray& ray, double t0, double t1,
                              const std::vector<uint32_t>& active, std::vector<SpanTerm>& terms,
                              SpanAllowance* allowance, RegionBound* bound) const {
    terms.clear();
    *allowance = {};
    *bound = {};
    const double infinity = std::numeric_limits<double>::infinity();
    const double span = t1 - t0;
    if (!(span > 0)) return false;
    const Vec3 a = ray.At(t0), b = ray.At(t1);
    uint32_t lastWarp = 0;  // the terms below one warp share its chord
    std::optional<WarpedSegment> warped;
    Ray chord;
    // A poly-line's bound is its segments' largest (MergePieceBound), summed at the end.
    PieceMerge<RegionBound> pieces;
    const auto addBound = [&](const Item& item, const RegionBound& r, size_t k) {
        if (item.group == 0) {
            bound->value += r.value;
            bound->lipschitz += r.lipschitz;
        } else {
            pieces.Add(item.group, r, k, [&](auto& e, const RegionBound& x, size_t) {
                MergePieceBound(item, e.kept, x);
            });
        }
    };
    for (size_t k = 0; k < active.size(); ++k) {
        const Item& item = items_[active[k]];
        if (rings_[item.ring].chordBounds) {  // its chord after the bound, if that asks
            addBound(item, BoundItem(item, a, b, nullptr), k);
            continue;
        }
        if (!IsInlined(item)) return false;
        const CapsuleTerm& c = capsules_[item.index];
        if (item.kind != ItemKind::WarpedCapsule) {  // its term after the bound, too
            addBound(item, BoundItem(item, a, b, nullptr), k);
            continue;
        }
        if (item.warp != lastWarp) {
            const FoldedWarp& w = warps_[item.warp];
            warped.emplace(*w.warp, w.warpFromWorld.Apply(a), w.warpFromWorld.Apply(b));
            if (!std::isfinite(warped->deviation)) return false;
            const Vec3 velocity = (warped->to - warped->from) / span;
            chord = Ray{warped->from - t0 * velocity, velocity};
            lastWarp = item.warp;
        }
        // The item's bound as BoundAlong gives it; its gradient bound in the warp's child space
        // holds between each point of the image and the chord's point of the same t (both in
        // the tube, or both in the image's ball).
        const double deviation = warped->deviation;
        RegionBound r = warped->overTube ? CapsuleBound(c, warped->from, warped->to, deviation)
                                         : BoundSeenOver(item, warped->image);
        allowance->above += 4 * deviation * r.lipschitz;
        allowance->below += 4 * deviation * r.lipschitz;
        r.lipschitz *= warped->stretchAlong * warps_[item.warp].stretch;
        addBound(item, r, k);
        terms.push_back({&c, chord, t0, t1, item.group});  // [t0, t1]: to be clipped below
    }
    pieces.ForEach([&](const auto& e) {
        bound->value += e.kept.value;
        bound->lipschitz += e.kept.lipschitz;
    });
    ThreadEvaluationCounters().bounds += static_cast<uint64_t>(std::count_if(
        active.begin(), active.end(), [&](uint32_t i) { return EvaluatedHere(items_[i]); }));
    if (bound->value.hi < iso_) {  // no root: the caller needs no terms
        terms.clear();
        return true;
    }
    // The terms seen along the ray itself (or its affine image): most spans need none, their
    // bound alone being below T.
    for (uint32_t i : active) {
        const Item& item = items_[i];
        if (item.kind != ItemKind::Capsule && item.kind != ItemKind::AffineCapsule) continue;
        Ray seen = ray;
        if (item.kind == ItemKind::AffineCapsule) {
            const Affine& m = affines_[item.affine].localFromWorld;
            seen = Ray{m.Apply(ray.origin), m.linear * ray.direction};
        }
        terms.push_back({&capsules_[item.index], seen, -infinity, infinity, item.group});
    }
    for (uint32_t i : active) {
        const RingTerm& ring = rings_[items_[i].ring];
        if (!ring.chordBounds) continue;
        RingTerm::Chord below;
        if (!ring.ChordAlong(ray, t0, t1, &below)) return false;
        if (!(below.lo < below.hi)) continue;  // 0 all along
        allowance->below += below.allowance;
        SpanTerm term{nullptr, ray, below.lo, below.hi, 0, ring.k, {}, t0};
        std::copy(below.q, below.q + 3, term.q);
        terms.push_back(term);
    }
    // Off the chord's stretch inside the support a warped term adds nothing to the sum (its
    // true image may still be inside: the allowance covers that). A chord whose ends are
    // inside is inside all along (the distance is convex along it).
    size_t kept = 0;
    for (SpanTerm term : terms) {
        if (term.term && std::isfinite(term.lo)) {  // a warped capsule's chord
            const CapsuleTerm& c = *term.term;
            if (std::max(c.Distance(term.ray.At(t0)), c.Distance(term.ray.At(t1))) < c.radius) {
                term.lo = -infinity;
                term.hi = infinity;
            } else if (!ClipToCapsule(&c, term.ray, &term.lo, &term.hi)) {
                continue;
            }
        }
        terms[kept++] = term;
    }
    terms.resize(kept);
    return true;
}

// The capsule lies inside the infinite cylinder of radius R about its axis, and that cylinder's
// surface between the end planes is the capsule's; beyond an end plane the capsule is the ball
// at that end (its points there are within R of that end). So the ray's entry into the cylinder
// is the capsule's when it falls between the planes, else the capsule's entry is the ball's on
// that side (a ray that misses that ball misses the capsule: its stretch inside the cylinder
// never reaches the plane); the same for the exit. One quadratic, and a ball's only for a ray
// that enters or leaves through a cap (the hull of both balls' and the cylinder's intervals
// cost twice as much).
bool CompiledField::ClipToCapsule(const CapsuleTerm* c, const Ray& ray, double* t0,
                                  double* t1) noexcept {
    const double R = c->radius;
    double lo, hi;
    if (c->IsPoint()) {
        if (!RayBall(ray, c->a, R, &lo, &hi)) return false;
    } else {
        // The axial parameter s(t) = s0 + t·sd, 0 at a and 1 at b, and the offset from the axis.
        const Vec3 w0 = ray.origin - c->a;
        const double sd = glm::dot(ray.direction, c->ab) * c->invAbLengthSq,
                     s0 = glm::dot(w0, c->ab) * c->invAbLengthSq;
        const Vec3 dp = ray.direction - sd * c->ab, wp = w0 - s0 * c->ab;
        const double A = glm::dot(dp, dp), B = glm::dot(wp, dp), C = glm::dot(wp, wp) - R * R;
        const double infinity = std::numeric_limits<double>::infinity();
        double c0 = -infinity, c1 = infinity;  // the ray inside the infinite cylinder
        if (A > 1e-24 * LengthSquared(ray.direction)) {
            const double disc = B * B - A * C;
            if (disc <= 0) return false;
            const double h = std::sqrt(disc);
            c0 = (-B - h) / A;
            c1 = (-B + h) / A;
        } else if (C >= 0) {
            return false;  // along the axis, outside the cylinder
        }
        // Which part each end of that stretch is in: -1 beyond a, 1 beyond b, 0 between.
        const auto part = [&](double t) {
            const double s = std::isfinite(t) ? s0 + t * sd : (t * sd > 0 ? infinity : -infinity);
            return !(s >= 0) ? -1 : (s > 1 ? 1 : 0);  // s = NaN (sd = 0, t = ∞): s0 decides
        };
        const int entry = sd == 0 ? (s0 < 0 ? -1 : (s0 > 1 ? 1 : 0)) : part(c0);
        const int exit = sd == 0 ? entry : part(c1);
        double b0[2], b1[2];  // the balls' intervals, at a and at b, when asked for
        bool asked[2] = {false, false}, met[2] = {false, false};
        const auto ball = [&](int side) {
            const int k = side > 0;
            if (!asked[k]) {
                asked[k] = true;
                met[k] = RayBall(ray, k ? c->a + c->ab : c->a, R, &b0[k], &b1[k]);
            }
            return met[k];
        };
        lo = c0;
        hi = c1;
        if (entry != 0) {
            if (!ball(entry)) return false;
            lo = b0[entry > 0];
        }
        if (exit != 0) {
            if (!ball(exit)) return false;
            hi = b1[exit > 0];
        }
    }
    *t0 = std::max(*t0, lo);
    *t1 = std::min(*t1, hi);
    return *t0 < *t1;
}

}  // namespace blobtex
