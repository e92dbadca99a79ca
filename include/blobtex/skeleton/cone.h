// A cone skeleton (§4.1.3): a segment whose support radius varies linearly from radiusFrom
// at `from` to radiusTo at `to`. With t the clamped projection parameter of the query point,
// r its distance to the segment point at t, and R(t) = R0 + (R1 - R0) t, the field is
// f(r; R(t)); inside the slab 0 < t < 1, ∇R = (R1 - R0)/l · axis, outside it is 0.
// Texture: eq. 6 with cap fractions d_i = (π/2 r_i)/(l + π r_i), or, with `arcLength`, both over
// the mean meridian l + π(r1 + r2)/2 so that v is uniform in arc length.
#pragma once

#include "blobtex/skeleton/skeleton.h"

namespace blobtex {

class ConeSkeleton final : public Skeleton {
  public:
    ConeSkeleton(const Vec3& from, const Vec3& to, double radiusFrom, double radiusTo,
                 bool arcLength = false);

    static const SkeletonType& Description();
    const SkeletonType& Type() const override { return Description(); }
    SkeletonQuery Closest(const Vec3& p) const noexcept override;
    double MinSupportRadius() const noexcept override;
    double MaxSupportRadius() const noexcept override;
    double SupportRadiusSlope() const noexcept override;
    SupportRadii SupportRadiiNear(const Vec3& a, const Vec3& b,
                                  double margin) const noexcept override;
    Box SupportBox() const override;
    bool SegmentMeetsSupport(const Vec3& a, const Vec3& b) const noexcept override;
    Interval DistanceRange(const Vec3& a, const Vec3& b) const noexcept override;
    std::unique_ptr<Parametrization> MakeParametrization(
        const ParametrizationInputs& inputs) const override;
    EnclosingShape Enclosure() const override;
    std::vector<Vec3> Outline() const override;

    const Vec3& From() const { return from_; }
    const Vec3& To() const { return to_; }
    double RadiusFrom() const { return radiusFrom_; }
    double RadiusTo() const { return radiusTo_; }

  private:
    Vec3 from_, to_;
    double radiusFrom_, radiusTo_;
    bool arcLength_;
    double length_;
    Vec3 axis_;  // unit, from → to
};

}  // namespace blobtex
