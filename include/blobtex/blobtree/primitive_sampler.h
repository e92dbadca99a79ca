// A primitive's field and gradient, sampled without virtual calls where that is possible: the
// primitive's capsule term (capsule_term.h) for point and line skeletons with a cubic-profile
// kernel, its ring term (ring_term.h) for circles with one. The eq.-7 trajectories sample C and its
// partners a few dozen times per mapping, so this inner loop matters; other primitives go through
// Primitive::Sample. Results equal Primitive::Sample's up to rounding.
#pragma once

#include <optional>

#include "blobtex/blobtree/capsule_term.h"
#include "blobtex/blobtree/primitive.h"
#include "blobtex/blobtree/ring_term.h"

namespace blobtex {

class PrimitiveSampler {
  public:
    PrimitiveSampler() = default;
    explicit PrimitiveSampler(const Primitive& primitive)
        : primitive_(&primitive),
          capsule_(MakeCapsuleTerm(primitive, Affine{}, 1)),
          ring_(capsule_ ? std::nullopt : MakeRingTerm(primitive, Affine{}, 1)) {}

    const Primitive* primitive() const { return primitive_; }
    // Whether Sample is computed here (else it is Primitive::Sample, which counts itself).
    bool Inline() const { return capsule_.has_value() || ring_.has_value(); }

    // c·f and its gradient at p (the primitive's own space). Does not count evaluations.
    FieldSample Sample(const Vec3& p) const noexcept {
        if (capsule_) return capsule_->Sample(p);
        return ring_ ? ring_->Sample(p) : primitive_->Sample(p);
    }
    // The skeleton query at p (the primitive's own space), as Skeleton::Closest gives it.
    SkeletonQuery Closest(const Vec3& p) const noexcept {
        return capsule_ ? capsule_->Closest(p) : primitive_->GetSkeleton().Closest(p);
    }
    // The same without the parameter, as Skeleton::Nearest gives it.
    SkeletonQuery Nearest(const Vec3& p) const noexcept {
        if (capsule_) return capsule_->Closest(p);
        return ring_ ? ring_->Nearest(p) : primitive_->GetSkeleton().Nearest(p);
    }

  private:
    const Primitive* primitive_ = nullptr;
    std::optional<CapsuleTerm> capsule_;
    std::optional<RingTerm> ring_;
};

}  // namespace blobtex
