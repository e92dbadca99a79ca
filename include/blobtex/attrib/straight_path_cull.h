// The §4.2 cull ("interval analysis", DESIGN.md §1): the trajectory of a point of primitive C
// is the straight radial path σ to C's L = 0 surface exactly when nothing but C contributes
// to its blend S along σ — then ∇F_S = ∇f_C there. "Nothing else" is the other subtrees
// hanging off the path from S down to C: each must vanish identically on σ. Primitives
// answer with the exact segment-meets-support test; any other subtree (CSG, transforms, warps
// below it) with its interval bound along σ, which must be exactly [0, 0]. A BVH over their
// supports picks the few that σ can reach.
#pragma once

#include <memory>
#include <vector>

#include "blobtex/blobtree/transform.h"
#include "blobtex/math/bvh.h"

namespace blobtex {

class StraightPathCull {
  public:
    // `pathFromBlend` is the chain of nodes from S (first) down to C (last).
    explicit StraightPathCull(const std::vector<const Node*>& pathFromBlend);

    // False when "the others vanish" does not make F_S = f_C along σ: the path from S to C
    // passes an intersection, a difference or a warp, or C has a negative strength (a union
    // or Ricci blend with 0 then hides C). The trajectory is then always integrated.
    bool Usable() const { return usable_; }

    // Whether every other subtree is identically zero on the segment [a, b] (S's space),
    // leaving out the primitives in `ignored` (hidden partners, when they are ignored).
    bool Misses(const Vec3& a, const Vec3& b,
                const std::vector<const Primitive*>* ignored = nullptr) const;

    size_t OtherCount() const { return others_.size(); }

  private:
    struct Other {
        const Node* node = nullptr;
        const Primitive* primitive = nullptr;  // when the node is one
        Affine localFromBlend;                 // S's space to the node's parent's space
        bool inBlendSpace = true;              // localFromBlend is the identity
    };
    bool OtherMisses(const Other& o, const Vec3& a, const Vec3& b) const;

    bool usable_ = true;
    std::vector<Other> others_;  // those that vanish outside their support box first
    size_t boundedCount_ = 0;
    std::unique_ptr<Bvh> bvh_;  // over the others' supports (S's space), when there are many
};

}  // namespace blobtex
