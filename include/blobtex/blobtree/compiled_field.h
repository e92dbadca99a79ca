// The BlobTree compiled once into a flat form for the hot loops: the ray tracer, the eq.-7
// trajectories, probes and (later) the mesher all evaluate this, not the tree.
//
// Compilation walks the tree once. Every maximal sum (eq. 1 is associative, and so are the
// eq.-3 shares) is flattened into one list of *items* whose values add up to F. Affine
// transforms on the way are folded into the items below them:
// - a point or line primitive with a polynomial profile (soft, cubic kernels) under rigid or
//   uniformly scaled transforms becomes a *capsule term* in world space — centre or end points
//   moved, support radius scaled — stored with its kernel coefficients (strength folded in) in
//   one contiguous array, and evaluated inline: no virtual call, no allocation; a poly-line
//   becomes one per segment, grouped: its field is the largest of theirs (the kernel of the
//   least distance), one term of the sum;
// - a circle with such a profile, under the same transforms, keeps its primitive's item but is
//   evaluated inline through its *ring term* in world space, which also bounds it by
//   polynomials along rays (ring_term.h);
// - any other primitive is a *primitive item* evaluated through its own skeleton, with the
//   folded affine map applied to the query point (and the chain rule to the gradient);
// - a node the flat form cannot express (CSG, Ricci, controlled blends) is a *subtree item*:
//   the node rebuilt over compiled children, its blends of 8 or more terms each a CompiledSum
//   (a compiled field of its own), the rest referenced from the tree.
// Warps are opened too (one on each path, the sum terms' rule): the items below one are seen
// through it — their maps start in the warp's child space — and each keeps its own support box
// (the warp of its box) and its own bounds along rays (its exact distance range along the
// chord of the ray's image, widened by the chord's deviation), so a warped blend is traced like
// a plain one, item by item; a point or line blob below it is a *warped capsule*, inline.
// A BVH over the items' support boxes gives, for a ray or a point, the few items that can be
// non-zero there; items whose field can be non-zero outside their box (intersection,
// difference) are always active.
//
// One evaluator gives value, gradient and eq.-3 shares in one pass (SampleWithShares); one gives
// value and Lipschitz bounds along a segment (BoundAlong); PolynomialSpans reads the capsule terms.
// All of them count primitive evaluations in ThreadEvaluationCounters(), the one counter.
//
// FieldEvaluator::Tree builds the same items without folding anything (every item is a node of
// the tree, evaluated through it): the reference the compiled form is tested against.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "blobtex/blobtree/capsule_term.h"
#include "blobtex/blobtree/node.h"
#include "blobtex/blobtree/ring_term.h"
#include "blobtex/blobtree/transform.h"
#include "blobtex/math/bvh.h"

namespace blobtex {

struct WarpedSegment;

enum class FieldEvaluator { Compiled, Tree };

class CompiledField {
  public:
    CompiledField(const Node& root, double iso,
                  FieldEvaluator evaluator = FieldEvaluator::Compiled);

    // Capsule: a point or line blob in world space. AffineCapsule: one seen through an affine
    // map that is not a similarity (a non-uniform scale, a shear), kept in its own space with
    // the map, so that it still has a polynomial form along rays and an exact support.
    // WarpedCapsule: one below a warp, in the warp's child space.
    enum class ItemKind : uint8_t { Capsule, AffineCapsule, WarpedCapsule, Primitive, Subtree };

    using CapsuleTerm = blobtex::CapsuleTerm;  // a point or line blob in world space

    double Iso() const { return iso_; }
    FieldEvaluator Evaluator() const { return evaluator_; }
    const Box& Bounds() const { return bounds_; }
    // The diagonal of the bounds: the scale for tolerances.
    double Size() const { return size_; }
    size_t ItemCount() const { return items_.size(); }
    ItemKind Kind(uint32_t i) const { return items_[i].kind; }
    // The tree node an item stands for (a primitive or a subtree, below the folded transforms).
    const Node& ItemNode(uint32_t i) const { return *items_[i].node; }
    // The capsule term of item i, or null when it is not one (in world space).
    const CapsuleTerm* Capsule(uint32_t i) const {
        return items_[i].kind == ItemKind::Capsule ? &capsules_[items_[i].index] : nullptr;
    }
    // Item i's capsule term in world space or in its own space, with the map from world to
    // that space (null for world space); both null when the item is neither.
    struct CapsuleView {
        const CapsuleTerm* term = nullptr;
        const Affine* localFromWorld = nullptr;
    };
    CapsuleView CapsuleOf(uint32_t i) const {
        const Item& item = items_[i];
        if (item.kind == ItemKind::Capsule) return {&capsules_[item.index], nullptr};
        if (item.kind == ItemKind::AffineCapsule)
            return {&capsules_[item.index], &affines_[item.affine].localFromWorld};
        return {};
    }
    size_t CapsuleCount() const { return capsules_.size(); }
    // The poly-line item i is a segment of (0: none), and whether that poly-line's field is
    // the largest of its segments' (positive strength) rather than the least.
    uint32_t PieceGroup(uint32_t i) const { return items_[i].group; }
    bool PieceGroupTakesMax(uint32_t group) const { return groups_[group].takesMax; }
    // Subtree items rebuilt over compiled groups.
    size_t CompiledSubtreeCount() const { return subtrees_.size(); }
    const Bvh& GetBvh() const { return bvh_; }
    // Items that are active everywhere (not in the BVH).
    const std::vector<uint32_t>& AlwaysActive() const { return alwaysActive_; }
    // A bound of |∇F| everywhere: Σ of the items' bounds over the whole scene (sphere tracing).
    double GlobalLipschitz() const { return globalLipschitz_; }
    // A typical item support size (median box diagonal), for the ray marcher's windows.
    double TypicalItemSize() const { return typicalItemSize_; }

    // --- over a given active set (exact where the other items are zero) ----------------
    double Value(const Vec3& p, const std::vector<uint32_t>& active) const noexcept;
    FieldSample Sample(const Vec3& p, const std::vector<uint32_t>& active) const;
    RegionBound BoundAlong(const Vec3& a, const Vec3& b,
                           const std::vector<uint32_t>& active) const noexcept;
    // F, ∇F and the eq.-3 weights at p (the same as AttributeWeights(root, p)) in one pass.
    FieldSample SampleWithShares(const Vec3& p, const std::vector<uint32_t>& active,
                                 std::vector<PrimitiveWeight>& weights) const;

    // --- anywhere: the active set from the BVH ------------------------------------------
    // The items that can be non-zero at p.
    void ActiveAt(const Vec3& p, std::vector<uint32_t>& active) const;
    double Value(const Vec3& p) const;
    // F at n points given as x, y, z triples (out[i] = Value(point i), up to the order of the
    // sum's terms): the items that can reach the batch's box are found once, and the capsule
    // terms in world space are evaluated over all the points in one loop each, which the
    // compiler vectorises. For the array queries (query/point_queries.h); a batch spread over
    // many items (points scattered through a large model) is evaluated point by point.
    void Values(const double* xyz, size_t n, double* out) const;
    static constexpr size_t ValuesBatch = 256;  // the batches start at multiples of this
    FieldSample Sample(const Vec3& p) const;
    FieldSample SampleWithShares(const Vec3& p, std::vector<PrimitiveWeight>& weights) const;
    // The items that can be non-zero somewhere in the box.
    void ActiveOver(const Box& box, std::vector<uint32_t>& active) const;
    // Bounds of F along [a, b] and over a ball, from the items that can reach them.
    RegionBound BoundAlong(const Vec3& a, const Vec3& b) const;
    RegionBound Bound(const Ball& region) const;
    // Whether F is exactly 0 outside Bounds() (no item is always active).
    bool VanishesOutsideBounds() const { return alwaysActive_.empty(); }

    // The ray's parameter interval inside item i's support, tightened from its box to the
    // exact sphere or capsule for capsule terms (and to a safe sub-interval for warped ones);
    // false if the ray misses it.
    bool ClipToSupport(uint32_t i, const Ray& ray, double* t0, double* t1) const noexcept;

    // One term as a ray meets it over a span, with the ray's own parameter t. A capsule term
    // in the space it is stored in: the ray itself, its image through the term's affine map,
    // or, below a warp, the chord joining the images of the span's ends. A ring term (`term`
    // null): its s = r²/R² bounded below by the quadratic ring.q in t - qFrom
    // (RingTerm::ChordAlong), with the ring's cubic `k`. [lo, hi] is where the term counts
    // (inside its support; everywhere, for a term the span is known to be inside). `group`:
    // the poly-line a capsule term is a segment of (0: none), whose field is the largest of
    // its segments'.
    struct SpanTerm {
        const CapsuleTerm* term = nullptr;
        Ray ray;
        double lo = 0, hi = 0;
        uint32_t group = 0;
        const double* k = nullptr;  // a ring term's cubic
        double q[3] = {0, 0, 0};
        double qFrom = 0;
        // The term's bound at t (its value, for a capsule term on the ray itself), counted
        // or not.
        double Value(double t) const noexcept {
            if (term) return term->Value(ray.At(t));
            const double u = t - qFrom, s = q[0] + u * (q[1] + u * q[2]);
            return s >= 1 ? 0.0 : k[0] + s * (k[1] + s * (k[2] + s * k[3]));
        }
    };
    // How far a span's terms may be from F, in multiples of u(1 - u), u = (t - t0)/(t1 - t0):
    //   Σ_terms - below·u(1 - u) ≤ F(ray(t)) ≤ Σ_terms + above·u(1 - u).
    struct SpanAllowance {
        double above = 0, below = 0;
    };
    // Over [t0, t1] of the ray, given the active items are all F is there: their terms, and
    // the allowance of their sum Σ_terms c·f(term ray(t)), a poly-line's segments taken as the
    // largest of them. A warp's image of the segment stays within 4δ·u(1 - u) of its chord (δ:
    // the warp's chord deviation), so a term seen on the chord is off by at most L·4δ·u(1 - u)
    // either way, L bounding its gradient within δ of the chord: Σ 4Lδ over the warped terms
    // is in both. A ring's term is above its field on its own; its allowance is only below.
    // (Both 0 with neither: the sum is then F itself.) False when an active item has no term, or a
    // warp has no chord there (across a bend's cut), or the span grazes a ring's axis. `bound` is
    // what BoundAlong gives over the segment (the same computation: the chords are its warps'
    // images); where it is below T, no terms are listed (F < T on the segment: nothing to
    // solve).
    bool SpanTerms(const Ray& ray, double t0, double t1, const std::vector<uint32_t>& active,
                   std::vector<SpanTerm>& terms, SpanAllowance* allowance,
                   RegionBound* bound) const;
    // Whether SpanTerms can answer for these items (capsule and ring terms).
    bool HasSpanTerms(const std::vector<uint32_t>& active) const noexcept;

  private:
    struct Item {
        ItemKind kind = ItemKind::Subtree;
        uint32_t index = 0;  // into capsules_ for capsule terms
        uint32_t warp = 0;   // into warps_: the warp the item is seen through (0: none)
        uint32_t group = 0;  // into groups_: the poly-line the item is a segment of (0: none)
        // Into affines_: from world (or the warp's child space) to the node's own (0: identity).
        uint32_t affine = 0;
        // Into rings_: a circle primitive's ring term, evaluated inline (0: none).
        uint32_t ring = 0;
        const Node* node = nullptr;
        const Primitive* primitive = nullptr;  // the node, when it is a primitive
    };
    struct FoldedAffine {
        Affine localFromWorld, worldFromLocal;
        double stretch = 1;     // ‖linear part of localFromWorld‖₂
        double similarity = 1;  // its uniform scale when it is a similarity, else 0
    };
    // p ↦ W⁻¹(warpFromWorld p): the space the items below a warp start from.
    struct FoldedWarp {
        const Warp* warp = nullptr;
        Affine warpFromWorld, worldFromWarp;
        double stretch = 1;  // ‖linear part of warpFromWorld‖₂
    };
    // The last warp a loop over items mapped a point through, kept for the next item below it.
    struct WarpedPoint {
        uint32_t warp = 0;
        Vec3 point{0};
        bool hasJacobian = false;
        Mat3 jacobian{1.0};  // of W⁻¹ at warpFromWorld p
    };
    // Capsule terms, in world space or their own, are evaluated inline (counted here, not by a
    // primitive), and their index is into capsules_.
    static bool IsInlined(const Item& item) {
        return item.kind == ItemKind::Capsule || item.kind == ItemKind::AffineCapsule ||
               item.kind == ItemKind::WarpedCapsule;
    }
    // Evaluated and bounded here (inline), so counted here too: the others are their nodes',
    // which count themselves.
    static bool EvaluatedHere(const Item& item) { return IsInlined(item) || item.ring != 0; }
    // A capsule term in the space the item is seen in (world, or its warp's child space): no
    // map of its own to apply.
    static bool IsCapsuleWhereSeen(const Item& item) {
        return item.kind == ItemKind::Capsule || item.kind == ItemKind::WarpedCapsule;
    }
    // The ray's interval inside a capsule term's support, intersected into [t0, t1].
    static bool ClipToCapsule(const CapsuleTerm* c, const Ray& ray, double* t0,
                              double* t1) noexcept;
    // The same for a warped capsule: a sub-interval of [t0, t1] outside which it is zero.
    bool ClipToWarpedCapsule(const Item& item, const Ray& ray, double* t0,
                             double* t1) const noexcept;
    void Flatten(const Node& root);
    void Reorder(const std::vector<uint32_t>& order);
    // A copy of a subtree whose large sums are compiled groups (CompiledSum), or null when it
    // has none: the item then evaluates the tree itself.
    std::unique_ptr<Node> CompileSubtree(const Node& n) const;
    uint32_t WarpIndex(const Warp& warp, const Affine& warpFromWorld);
    void AddItem(const Node& n, uint32_t affine, uint32_t warp);
    // The point the item's own map starts from: p itself, or its image through the item's warp.
    const Vec3& SeenPoint(const Item& item, const Vec3& p, WarpedPoint& last) const noexcept;
    // The point in the item's own space (its node's).
    Vec3 LocalPoint(const Item& item, const Vec3& p, WarpedPoint& last) const noexcept;
    FieldSample SampleItem(const Item& item, const Vec3& p, WarpedPoint& last) const noexcept;
    double ValueItem(const Item& item, const Vec3& p, WarpedPoint& last) const noexcept;
    // The item's own map and field from the space it is seen in (world or the warp's child).
    FieldSample SampleSeen(const Item& item, const Vec3& q) const noexcept;
    double ValueSeen(const Item& item, const Vec3& q) const noexcept;
    // `warped`: [a, b] through the item's warp, when it has one.
    RegionBound BoundItem(const Item& item, const Vec3& a, const Vec3& b,
                          const WarpedSegment* warped) const noexcept;
    // In the space the item is seen in: along [a, b], within `deviation` of it, over a ball.
    RegionBound BoundSeenAlong(const Item& item, const Vec3& a, const Vec3& b,
                               double deviation) const noexcept;
    RegionBound BoundSeenOver(const Item& item, const Ball& region) const noexcept;
    RegionBound BoundItemOver(const Item& item, const Ball& region) const noexcept;
    Box ItemBox(const Item& item) const;
    Box SeenBox(const Item& item) const;
    // Folding one segment of a poly-line into what the loop has of it (`pieces`).
    template <class Merge>
    void AddPieceSample(const Item& item, const FieldSample& s, size_t term, Merge& pieces) const;
    void MergePieceBound(const Item& item, RegionBound& kept,
                         const RegionBound& next) const noexcept;
    template <class BoundOf>
    RegionBound SumOfBounds(const std::vector<uint32_t>& active,
                            const BoundOf& boundOf) const noexcept;
    template <class OnTerm>
    FieldSample SumOfSamples(const Vec3& p, const std::vector<uint32_t>& active, WarpedPoint& last,
                             const OnTerm& onTerm) const;

    double iso_;
    FieldEvaluator evaluator_;
    bool rootIsSum_ = false;  // else the one item is the root (below its transforms)
    std::vector<Item> items_;
    std::vector<CapsuleTerm> capsules_;
    std::vector<std::unique_ptr<Node>> subtrees_;  // the compiled copies items point to
    std::vector<FoldedAffine> affines_;
    std::vector<FoldedWarp> warps_;
    std::vector<RingTerm> rings_;
    // A poly-line's segments are items of their own (own boxes, exact clips, capsule terms);
    // its field, a term of the sum, is the largest of theirs (the least for a negative
    // strength: the kernel of the least distance).
    struct PolylineGroup {
        bool takesMax = true;
    };
    std::vector<PolylineGroup> groups_;
    std::vector<uint32_t> alwaysActive_;
    std::vector<uint32_t> everyItem_;  // every item that can be non-zero somewhere
    Bvh bvh_;
    Box bounds_;
    double size_ = 1;
    double globalLipschitz_ = 0;
    double typicalItemSize_ = 1;
};

}  // namespace blobtex
