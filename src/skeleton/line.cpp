#include "blobtex/skeleton/line.h"

#include "blobtex/skeleton/segment_geometry.h"

namespace blobtex {

SkeletonQuery LineSkeleton::Closest(const Vec3& p) const noexcept {
    SkeletonQuery q;
    q.param = detail::ClosestSegmentParameter(p, from_, to_);
    q.closest = from_ + q.param * (to_ - from_);
    q.distance = glm::length(p - q.closest);
    q.supportRadius = radius_;
    return q;
}

Box LineSkeleton::SupportBox() const {
    Box b;
    b.Extend(from_);
    b.Extend(to_);
    return b.Expanded(radius_);
}

bool LineSkeleton::SegmentMeetsSupport(const Vec3& a, const Vec3& b) const noexcept {
    return detail::SegmentMeetsSegmentSupport(a, b, from_, to_, radius_, radius_);
}

Interval LineSkeleton::DistanceRange(const Vec3& a, const Vec3& b) const noexcept {
    return {detail::SegmentSegmentDistance(a, b, from_, to_), std::max(Distance(a), Distance(b))};
}

}  // namespace blobtex
