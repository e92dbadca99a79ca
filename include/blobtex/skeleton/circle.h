// A circle skeleton (§4.1.5): radius a in the plane through `center` with unit `normal`;
// toroidal support of radius R. Closest().param is the in-plane angle in [0, 2π) from the
// seam direction (the seam vector made perpendicular to the normal). On the axis, where every
// circle point is closest, the seam point is taken.
#pragma once

#include <cmath>

#include "blobtex/skeleton/skeleton.h"

namespace blobtex {

// An interval containing the distances from the points of [a, b] to the ring's circle.
Interval RingDistanceRange(const RingForm& ring, const Vec3& a, const Vec3& b) noexcept;
// The circle point closest to p (the seam's for a point on the axis), its distance and the
// support radius: Skeleton::Nearest for a ring.
inline SkeletonQuery RingNearest(const RingForm& ring, const Vec3& p) noexcept {
    const Vec3 w = p - ring.center;
    const Vec3 m = w - glm::dot(w, ring.normal) * ring.normal;
    const double rho = std::sqrt(glm::dot(m, m));
    SkeletonQuery q;
    q.closest =
        ring.center + (rho > 0 ? (ring.circleRadius / rho) * m : ring.circleRadius * ring.seam);
    q.distance = glm::length(p - q.closest);
    q.supportRadius = ring.radius;
    return q;
}

class CircleSkeleton final : public Skeleton {
  public:
    // Precondition: normal and seam are non-zero and not parallel (the parser checks).
    CircleSkeleton(const Vec3& center, const Vec3& normal, double circleRadius, double radius,
                   const Vec3& seam = Vec3(1, 0, 0));

    static const SkeletonType& Description();
    const SkeletonType& Type() const override { return Description(); }
    SkeletonQuery Closest(const Vec3& p) const noexcept override;
    SkeletonQuery Nearest(const Vec3& p) const noexcept override;
    double MinSupportRadius() const noexcept override { return radius_; }
    double MaxSupportRadius() const noexcept override { return radius_; }
    Box SupportBox() const override;
    bool SegmentMeetsSupport(const Vec3& a, const Vec3& b) const noexcept override;
    Interval DistanceRange(const Vec3& a, const Vec3& b) const noexcept override;
    std::unique_ptr<Parametrization> MakeParametrization(
        const ParametrizationInputs& inputs) const override;
    EnclosingShape Enclosure() const override;
    std::vector<Vec3> Outline() const override;
    std::optional<RingForm> Ring() const override {
        return RingForm{center_, normal_, e1_, circleRadius_, radius_};
    }

    const Vec3& Center() const { return center_; }
    const Vec3& Normal() const { return normal_; }
    double CircleRadius() const { return circleRadius_; }

  private:
    bool Inside(const Vec3& p) const noexcept;
    Vec3 center_, normal_;
    Vec3 e1_, e2_;  // in-plane frame: e1 along the seam, e2 = normal × e1
    double circleRadius_, radius_;
};

}  // namespace blobtex
