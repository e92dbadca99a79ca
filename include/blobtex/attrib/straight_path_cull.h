// The §4.2 cull ("interval analysis", docs/maths.md): the trajectory of a point of primitive C
// is the straight radial path σ to C's L = 0 surface exactly when nothing but C contributes
// to its blend S along σ — then ∇F_S = ∇f_C there. "Nothing else" is the other subtrees
// hanging off the path from S down to C: each must vanish identically on σ. Primitives
// answer with the exact segment-meets-support test; any other subtree (CSG, transforms, warps
// below it) with its interval bound along σ, which must be exactly [0, 0]. A BVH over their
// supports picks the few that σ can reach.
#pragma once

#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "blobtex/blobtree/node.h"
#include "blobtex/math/bvh.h"

namespace blobtex {

class StraightPathCull {
  public:
    // The children of one node on the path, seen from S's space, with a BVH over those that
    // vanish outside their support. Built once per node and shared by every primitive whose
    // path passes it, so the cull of n primitives costs O(n) memory, not O(n²).
    class Siblings {
      public:
        Siblings(const Node& node, const Affine& localFromBlend, bool inBlendSpace);
        // Whether every child but `skip` is identically zero on [a, b] (S's space), leaving
        // out the primitives in `ignored`.
        bool Miss(const Vec3& a, const Vec3& b, const Node* skip,
                  const std::vector<const Primitive*>* ignored) const;
        size_t Count() const { return others_.size(); }

      private:
        struct Other {
            const Node* node = nullptr;
            const Primitive* primitive = nullptr;  // when the node is one
        };
        bool OtherMisses(const Other& o, const Vec3& a, const Vec3& b) const;

        Affine localFromBlend_;      // S's space to the node's (its children's parent's) space
        bool inBlendSpace_;          // localFromBlend_ is the identity
        std::vector<Other> others_;  // those that vanish outside their support box first
        size_t boundedCount_ = 0;
        std::unique_ptr<Bvh> bvh_;  // over the bounded children's supports (S's space)
    };
    // Siblings per (S, node): primitives of one blend share them.
    using SiblingCache =
        std::map<std::pair<const Node*, const Node*>, std::shared_ptr<const Siblings>>;

    // `pathFromBlend` is the chain of nodes from S (first) down to C (last). The siblings of
    // each node on it come from (and go into) `cache`.
    StraightPathCull(const std::vector<const Node*>& pathFromBlend, SiblingCache& cache);
    explicit StraightPathCull(const std::vector<const Node*>& pathFromBlend);

    // False when "the others vanish" does not make F_S = f_C along σ: the path from S to C
    // passes an intersection, a difference or a warp, or C has a negative strength (a union
    // or Ricci blend with 0 then hides C). The trajectory is then always integrated.
    bool Usable() const { return usable_; }

    // Whether every other subtree is identically zero on the segment [a, b] (S's space),
    // leaving out the primitives in `ignored` (hidden partners, when they are ignored).
    bool Misses(const Vec3& a, const Vec3& b,
                const std::vector<const Primitive*>* ignored = nullptr) const;

    size_t OtherCount() const;

  private:
    struct Level {
        std::shared_ptr<const Siblings> siblings;
        const Node* skip = nullptr;  // the next node on the path (C's side)
    };
    bool usable_ = true;
    std::vector<Level> levels_;
};

}  // namespace blobtex
