// A line-segment skeleton from `from` to `to`: capsule support of radius R (§4.1.2).
#pragma once

#include "blobtex/skeleton/skeleton.h"

namespace blobtex {

class LineSkeleton final : public Skeleton {
  public:
    // Precondition: from != to (the scene parser rejects zero-length lines).
    LineSkeleton(const Vec3& from, const Vec3& to, double radius)
        : from_(from), to_(to), radius_(radius) {}

    static const SkeletonType& Description();
    const SkeletonType& Type() const override { return Description(); }
    SkeletonQuery Closest(const Vec3& p) const noexcept override;
    double MinSupportRadius() const noexcept override { return radius_; }
    double MaxSupportRadius() const noexcept override { return radius_; }
    Box SupportBox() const override;
    bool SegmentMeetsSupport(const Vec3& a, const Vec3& b) const noexcept override;
    Interval DistanceRange(const Vec3& a, const Vec3& b) const noexcept override;
    std::unique_ptr<Parametrization> MakeParametrization(
        const ParametrizationInputs& inputs) const override;
    EnclosingShape Enclosure() const override;
    std::vector<Vec3> Outline() const override;
    std::optional<CapsuleForm> Capsule() const override;

    const Vec3& From() const { return from_; }
    const Vec3& To() const { return to_; }

  private:
    Vec3 from_, to_;
    double radius_;
};

}  // namespace blobtex
