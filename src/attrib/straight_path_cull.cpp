#include "blobtex/attrib/straight_path_cull.h"

#include <algorithm>

#include "blobtex/blobtree/primitive.h"

namespace blobtex {

namespace {

// Below this many others a plain loop beats the BVH.
constexpr size_t BvhThreshold = 8;

// The box around `box` (in some local space) seen from the space `localFromOuter` maps out of.
Box OuterBox(const Box& box, const Affine& localFromOuter) {
    return TransformBox(box, localFromOuter.Inverse());
}

}  // namespace

StraightPathCull::Siblings::Siblings(const Node& node, const Affine& localFromBlend,
                                     bool inBlendSpace)
    : localFromBlend_(localFromBlend), inBlendSpace_(inBlendSpace) {
    std::vector<Box> boxes;
    std::vector<Other> bounded, unbounded;
    node.ForEachChild([&](const Node& child) {
        const Other o{&child, child.AsPrimitive()};
        if (child.VanishesOutsideSupport()) {
            bounded.push_back(o);
            boxes.push_back(OuterBox(child.SupportBox(), localFromBlend));
        } else {
            unbounded.push_back(o);  // may be negative anywhere: always asked
        }
    });
    // Children with supports first (indices match `boxes`), then the rest.
    others_ = std::move(bounded);
    if (others_.size() > BvhThreshold) bvh_ = std::make_unique<Bvh>(boxes);
    boundedCount_ = others_.size();
    others_.insert(others_.end(), unbounded.begin(), unbounded.end());
}

bool StraightPathCull::Siblings::OtherMisses(const Other& o, const Vec3& a, const Vec3& b) const {
    const Vec3 la = inBlendSpace_ ? a : localFromBlend_.Apply(a);
    const Vec3 lb = inBlendSpace_ ? b : localFromBlend_.Apply(b);
    if (o.primitive) return !o.primitive->GetSkeleton().SegmentMeetsSupport(la, lb);
    const Interval v = o.node->BoundAlong(la, lb).value;
    return v.lo >= 0 && v.hi <= 0;  // exactly zero all along
}

bool StraightPathCull::Siblings::Miss(const Vec3& a, const Vec3& b, const Node* skip,
                                      const std::vector<const Primitive*>* ignored) const {
    const auto skipped = [&](const Other& o) {
        return o.node == skip ||
               (ignored && o.primitive &&
                std::find(ignored->begin(), ignored->end(), o.primitive) != ignored->end());
    };
    for (size_t i = boundedCount_; i < others_.size(); ++i)
        if (!skipped(others_[i]) && !OtherMisses(others_[i], a, b)) return false;
    const double length = glm::length(b - a);
    if (!bvh_ || !(length > 0)) {
        for (size_t i = 0; i < boundedCount_; ++i)
            if (!skipped(others_[i]) && !OtherMisses(others_[i], a, b)) return false;
        return true;
    }
    const Ray ray{a, (b - a) / length};
    thread_local std::vector<Bvh::Crossing> crossings;
    crossings.clear();
    bvh_->Query(ray, 1.0 / ray.direction, 0, length, crossings);
    for (const Bvh::Crossing& c : crossings) {
        const Other& o = others_[c.item];
        if (!skipped(o) && !OtherMisses(o, a, b)) return false;
    }
    return true;
}

StraightPathCull::StraightPathCull(const std::vector<const Node*>& pathFromBlend) {
    SiblingCache cache;
    *this = StraightPathCull(pathFromBlend, cache);
}

StraightPathCull::StraightPathCull(const std::vector<const Node*>& pathFromBlend,
                                   SiblingCache& cache) {
    const Primitive* c = pathFromBlend.back()->AsPrimitive();
    usable_ = c && c->Strength() > 0;
    Affine localFromBlend;
    bool identity = true;
    for (size_t k = 0; k + 1 < pathFromBlend.size() && usable_; ++k) {
        const Node* n = pathFromBlend[k];
        if (const Affine* down = n->AffineToChild()) {
            localFromBlend = Compose(*down, localFromBlend);
            identity = false;
            continue;
        }
        const NodeRole role = n->Role();
        const bool passes =
            role == NodeRole::Sum || role == NodeRole::Blend || role == NodeRole::Union;
        if (!passes) {  // intersection, difference, warp
            usable_ = false;
            break;
        }
        std::shared_ptr<const Siblings>& shared = cache[{pathFromBlend.front(), n}];
        if (!shared) shared = std::make_shared<const Siblings>(*n, localFromBlend, identity);
        levels_.push_back({shared, pathFromBlend[k + 1]});
    }
}

size_t StraightPathCull::OtherCount() const {
    size_t n = 0;
    for (const Level& l : levels_) n += l.siblings->Count() - 1;
    return n;
}

bool StraightPathCull::Misses(const Vec3& a, const Vec3& b,
                              const std::vector<const Primitive*>* ignored) const {
    for (const Level& l : levels_)
        if (!l.siblings->Miss(a, b, l.skip, ignored)) return false;
    return true;
}

}  // namespace blobtex
