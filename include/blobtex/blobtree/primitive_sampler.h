// A primitive's field and gradient, sampled without virtual calls where that is possible:
// point and line skeletons with a kernel whose profile is a cubic in s = r²/R² (the soft-object
// kernel of eq. 2 and the cubic one). The eq.-7 trajectories sample C and its partners a few
// dozen times per mapping, so this inner loop matters; other primitives go through
// Primitive::Sample. Results equal Primitive::Sample's up to rounding.
#pragma once

#include <vector>

#include "blobtex/blobtree/primitive.h"

namespace blobtex {

class PrimitiveSampler {
  public:
    PrimitiveSampler() = default;
    explicit PrimitiveSampler(const Primitive& primitive);

    const Primitive* primitive() const { return primitive_; }
    // Whether Sample is computed here (else it is Primitive::Sample, which counts itself).
    bool Inline() const { return kind_ != Kind::Other; }

    // c·f and its gradient at p (the primitive's own space). Does not count evaluations.
    FieldSample Sample(const Vec3& p) const noexcept {
        Vec3 q;
        switch (kind_) {
            case Kind::Point:
                q = a_;
                break;
            case Kind::Line: {
                const double t = std::clamp(glm::dot(p - a_, ab_) * invAbLengthSq_, 0.0, 1.0);
                q = a_ + t * ab_;
                break;
            }
            default:
                return primitive_->Sample(p);
        }
        const Vec3 offset = p - q;
        const double s = LengthSquared(offset) * invRSq_;
        if (s >= 1) return {};
        const double value = k_[0] + s * (k_[1] + s * (k_[2] + s * k_[3]));
        const double slope = k_[1] + s * (2 * k_[2] + s * (3 * k_[3]));
        return {strength_ * value, (strength_ * slope * 2 * invRSq_) * offset};
    }

    // The skeleton query at p (the primitive's own space), as Skeleton::Closest gives it.
    SkeletonQuery Closest(const Vec3& p) const noexcept {
        SkeletonQuery q;
        switch (kind_) {
            case Kind::Point:
                q.closest = a_;
                break;
            case Kind::Line:
                q.param = std::clamp(glm::dot(p - a_, ab_) * invAbLengthSq_, 0.0, 1.0);
                q.closest = a_ + q.param * ab_;
                break;
            default:
                return primitive_->GetSkeleton().Closest(p);
        }
        q.distance = glm::length(p - q.closest);
        q.supportRadius = radius_;
        return q;
    }

  private:
    enum class Kind { Point, Line, Other };
    Kind kind_ = Kind::Other;
    const Primitive* primitive_ = nullptr;
    Vec3 a_{0}, ab_{0};
    double invAbLengthSq_ = 0, invRSq_ = 0, strength_ = 0, radius_ = 0;
    double k_[4] = {0, 0, 0, 0};
};

}  // namespace blobtex
