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

const SkeletonType& PointSkeleton::Description() {
    static const SkeletonType type{
        .name = "point",
        .summary = "a point; spherical support",
        .keys = {{"center", KeyKind::Point, true, "the point", ""},
                 {"radius", KeyKind::Positive, true, "the support radius R", ""}},
        .build = [](const TypeArgs& a) -> std::unique_ptr<Skeleton> {
            return std::make_unique<PointSkeleton>(a.Vector("center"), a.Number("radius"));
        }};
    return type;
}

namespace {
// World axes about the centre (§4.1.1): u = atan2(z, x)/2π, v = acos(-y/|d|)/π.
// The poles stay on the world y axis; the seam (made perpendicular to y) turns u about it, as
// it does for a vertical line.
class PointMapping final : public Parametrization {
  public:
    PointMapping(const Vec3& c, const Vec3& seam)
        : c_(c), frame_(detail::AxisFrame(Vec3(0, 1, 0), seam)) {}
    Uv Map(const Vec3& p) const noexcept override {
        const Vec3 d = p - c_;
        return detail::SphericalUv(
            {glm::dot(d, frame_.x), glm::dot(d, frame_.y), glm::dot(d, frame_.z)});
    }

  private:
    Vec3 c_;
    detail::Frame frame_;
};
}  // namespace

std::unique_ptr<Parametrization> PointSkeleton::MakeParametrization(
    const ParametrizationInputs& inputs) const {
    return std::make_unique<PointMapping>(center_, inputs.seam);
}

EnclosingShape PointSkeleton::Enclosure() const {
    return {.sphere = true, .center = center_, .radius = radius_};
}

std::vector<Vec3> PointSkeleton::Outline() const { return {center_}; }

std::optional<CapsuleForm> PointSkeleton::Capsule() const {
    return CapsuleForm{center_, center_, radius_};
}

}  // namespace blobtex
