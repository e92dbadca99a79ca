#include "blobtex/skeleton/point.h"

#include "blobtex/skeleton/segment_geometry.h"

namespace blobtex {

SkeletonQuery PointSkeleton::Closest(const Vec3& p) const noexcept {
    SkeletonQuery q;
    q.closest = center_;
    q.distance = glm::length(p - center_);
    q.supportRadius = radius_;
    return q;
}

bool PointSkeleton::SegmentMeetsSupport(const Vec3& a, const Vec3& b) const noexcept {
    if (a == b) return LengthSquared(a - center_) < radius_ * radius_;
    const double t = detail::ClosestSegmentParameter(center_, a, b);
    return LengthSquared(a + t * (b - a) - center_) < radius_ * radius_;
}

Interval PointSkeleton::DistanceRange(const Vec3& a, const Vec3& b) const noexcept {
    return {detail::SegmentSegmentDistance(a, b, center_, center_),
            std::max(glm::length(a - center_), glm::length(b - center_))};
}

}  // namespace blobtex
