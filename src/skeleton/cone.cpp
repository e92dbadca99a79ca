#include "blobtex/skeleton/cone.h"

#include <algorithm>
#include <cmath>

#include "blobtex/skeleton/segment_geometry.h"

namespace blobtex {

ConeSkeleton::ConeSkeleton(const Vec3& from, const Vec3& to, double radiusFrom, double radiusTo)
    : from_(from),
      to_(to),
      radiusFrom_(radiusFrom),
      radiusTo_(radiusTo),
      length_(glm::length(to - from)),
      axis_((to - from) / glm::length(to - from)) {}

SkeletonQuery ConeSkeleton::Closest(const Vec3& p) const noexcept {
    SkeletonQuery q;
    const double tRaw = glm::dot(p - from_, axis_) / length_;
    q.param = std::clamp(tRaw, 0.0, 1.0);
    q.closest = from_ + q.param * (to_ - from_);
    q.distance = glm::length(p - q.closest);
    q.supportRadius = radiusFrom_ + (radiusTo_ - radiusFrom_) * q.param;
    // R(t(p)) with t clamped: ∇R = R'(t) ∇t inside the slab, 0 where t is clamped.
    if (tRaw > 0 && tRaw < 1)
        q.supportRadiusGradient = ((radiusTo_ - radiusFrom_) / length_) * axis_;
    return q;
}

double ConeSkeleton::MinSupportRadius() const noexcept { return std::min(radiusFrom_, radiusTo_); }
double ConeSkeleton::MaxSupportRadius() const noexcept { return std::max(radiusFrom_, radiusTo_); }
double ConeSkeleton::SupportRadiusSlope() const noexcept {
    return std::abs(radiusTo_ - radiusFrom_) / length_;
}

Box ConeSkeleton::SupportBox() const {
    Box b = Box::Around(from_, radiusFrom_);
    b.Extend(Box::Around(to_, radiusTo_));
    return b;
}

bool ConeSkeleton::SegmentMeetsSupport(const Vec3& a, const Vec3& b) const noexcept {
    return detail::SegmentMeetsSegmentSupport(a, b, from_, to_, radiusFrom_, radiusTo_);
}

Interval ConeSkeleton::DistanceRange(const Vec3& a, const Vec3& b) const noexcept {
    return {detail::SegmentSegmentDistance(a, b, from_, to_), std::max(Distance(a), Distance(b))};
}

}  // namespace blobtex
