#include "blobtex/skeleton/cone.h"

#include <algorithm>
#include <cmath>

#include "blobtex/skeleton/segment_geometry.h"

namespace blobtex {

ConeSkeleton::ConeSkeleton(const Vec3& from, const Vec3& to, double radiusFrom, double radiusTo,
                           bool arcLength)
    : from_(from),
      to_(to),
      radiusFrom_(radiusFrom),
      radiusTo_(radiusTo),
      arcLength_(arcLength),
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

Skeleton::SupportRadii ConeSkeleton::SupportRadiiNear(const Vec3& a, const Vec3& b,
                                                      double margin) const noexcept {
    // t(p) is affine in p, so over the segment it spans [t(a), t(b)], widened by margin/l for
    // the points near it, then clamped as Closest clamps it; R(t) is affine in t, and ∇R is 0
    // where t is clamped (beyond either end).
    const double ta = glm::dot(a - from_, axis_) / length_;
    const double tb = glm::dot(b - from_, axis_) / length_;
    const double tLo = std::min(ta, tb) - margin / length_,
                 tHi = std::max(ta, tb) + margin / length_;
    if (!(tLo <= tHi)) return {{MinSupportRadius(), MaxSupportRadius()}, SupportRadiusSlope()};
    const double lo = std::clamp(tLo, 0.0, 1.0), hi = std::clamp(tHi, 0.0, 1.0);
    const double rLo = radiusFrom_ + (radiusTo_ - radiusFrom_) * lo;
    const double rHi = radiusFrom_ + (radiusTo_ - radiusFrom_) * hi;
    const bool inSlab = tLo < 1 && tHi > 0;
    return {{std::min(rLo, rHi), std::max(rLo, rHi)}, inSlab ? SupportRadiusSlope() : 0.0};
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

const SkeletonType& ConeSkeleton::Description() {
    static const SkeletonType type{
        .name = "cone",
        .summary =
            "a segment whose support radius varies linearly along it; the field is "
            "f(r; R(t)), t the clamped projection parameter",
        .keys = {{"from", KeyKind::Point, true, "one end", ""},
                 {"to", KeyKind::Point, true, "the other end (must differ)", ""},
                 {"radius_from", KeyKind::Positive, true, "R at `from`", ""},
                 {"radius_to", KeyKind::Positive, true, "R at `to`", ""},
                 {"arc_length", KeyKind::Flag, false,
                  "eq. 6's d_i over the mean meridian l + π(r1 + r2)/2, so that v is uniform "
                  "in arc length",
                  "false"}},
        .build = [](const TypeArgs& a) -> std::unique_ptr<Skeleton> {
            detail::RequireSegmentEndsApart(a, "cone");
            return std::make_unique<ConeSkeleton>(a.Vector("from"), a.Vector("to"),
                                                  a.Number("radius_from"), a.Number("radius_to"),
                                                  a.FlagOr("arc_length", false));
        }};
    return type;
}

std::unique_ptr<Parametrization> ConeSkeleton::MakeParametrization(
    const ParametrizationInputs& in) const {
    const double r1 = in.capRadius(radiusFrom_), r2 = in.capRadius(radiusTo_);
    double d1 = detail::CapFraction(r1, length_ + Pi * r1);  // eq. 6
    double d2 = detail::CapFraction(r2, length_ + Pi * r2);
    if (arcLength_) {
        const double meridian = length_ + Pi * (r1 + r2) / 2;
        d1 = detail::CapFraction(r1, meridian);
        d2 = detail::CapFraction(r2, meridian);
    }
    return detail::MakeCapsuleMapping(from_, to_, in.seam, d1, d2);
}

// A cylinder of radius max(R1, R2), extended by R1 and R2 beyond the ends.
EnclosingShape ConeSkeleton::Enclosure() const {
    return {.sphere = false,
            .from = from_ - radiusFrom_ * axis_,
            .to = to_ + radiusTo_ * axis_,
            .radius = std::max(radiusFrom_, radiusTo_)};
}

std::vector<Vec3> ConeSkeleton::Outline() const { return {from_, to_}; }

}  // namespace blobtex
