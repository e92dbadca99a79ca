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

const SkeletonType& LineSkeleton::Description() {
    static const SkeletonType type{
        .name = "line",
        .summary = "a segment; capsule support",
        .keys = {{"from", KeyKind::Point, true, "one end", ""},
                 {"to", KeyKind::Point, true, "the other end (must differ)", ""},
                 {"radius", KeyKind::Positive, true, "the support radius R", ""}},
        .build = [](const TypeArgs& a) -> std::unique_ptr<Skeleton> {
            detail::RequireSegmentEndsApart(a, "line");
            return std::make_unique<LineSkeleton>(a.Vector("from"), a.Vector("to"),
                                                  a.Number("radius"));
        }};
    return type;
}

// Eqs. 4-5 (§4.1.2). Paper note: eq. 5 prints d = (π/2 r)/(1 + π r); the meridian has length
// l + π r, so d = (π/2 r)/(l + π r) makes v uniform in arc length (docs/maths.md).
std::unique_ptr<Parametrization> LineSkeleton::MakeParametrization(
    const ParametrizationInputs& in) const {
    const double r = in.capRadius(radius_);
    const double d = detail::CapFraction(r, glm::length(to_ - from_) + Pi * r);
    return detail::MakeCapsuleMapping(from_, to_, in.seam, d, d);
}

// A cylinder of radius R from `from` - R·y to `to` + R·y.
EnclosingShape LineSkeleton::Enclosure() const {
    const Vec3 y = glm::normalize(to_ - from_);
    return {
        .sphere = false, .from = from_ - radius_ * y, .to = to_ + radius_ * y, .radius = radius_};
}

std::vector<Vec3> LineSkeleton::Outline() const { return {from_, to_}; }

std::optional<CapsuleForm> LineSkeleton::Capsule() const {
    return CapsuleForm{from_, to_, radius_};
}

}  // namespace blobtex
