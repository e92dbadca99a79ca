// A point skeleton: spherical support of radius R around its centre (§4.1.1).
#pragma once

#include "blobtex/skeleton/skeleton.h"

namespace blobtex {

class PointSkeleton final : public Skeleton {
  public:
    PointSkeleton(const Vec3& center, double radius) : center_(center), radius_(radius) {}

    static const SkeletonType& Description();
    const SkeletonType& Type() const override { return Description(); }
    SkeletonQuery Closest(const Vec3& p) const noexcept override;
    double MinSupportRadius() const noexcept override { return radius_; }
    double MaxSupportRadius() const noexcept override { return radius_; }
    Box SupportBox() const override { return Box::Around(center_, radius_); }
    bool SegmentMeetsSupport(const Vec3& a, const Vec3& b) const noexcept override;
    Interval DistanceRange(const Vec3& a, const Vec3& b) const noexcept override;
    std::unique_ptr<Parametrization> MakeParametrization(
        const ParametrizationInputs& inputs) const override;
    EnclosingShape Enclosure() const override;
    std::vector<Vec3> Outline() const override;
    std::optional<CapsuleForm> Capsule() const override;

    const Vec3& Center() const { return center_; }

  private:
    Vec3 center_;
    double radius_;
};

}  // namespace blobtex
