#include "blobtex/skeleton/circle.h"

#include <algorithm>
#include <cmath>

#include "blobtex/math/frame.h"
#include "blobtex/math/polynomial.h"
#include "blobtex/math/trig.h"

namespace blobtex {

CircleSkeleton::CircleSkeleton(const Vec3& center, const Vec3& normal, double circleRadius,
                               double radius, const Vec3& seam)
    : center_(center),
      normal_(glm::normalize(normal)),
      circleRadius_(circleRadius),
      radius_(radius) {
    e1_ = SeamPerpendicular(normal_, seam);
    e2_ = glm::cross(normal_, e1_);
}

SkeletonQuery CircleSkeleton::Closest(const Vec3& p) const noexcept {
    SkeletonQuery q = Nearest(p);
    const Vec3 w = p - center_;
    const double x = glm::dot(w, e1_), z = glm::dot(w, e2_);
    if (x != 0 || z != 0) {
        double angle = Atan2(z, x);  // the texture mappings ask at every trajectory step
        if (angle < 0) angle += 2 * Pi;
        q.param = angle;
    }
    return q;
}

// The angle was half of the circle's field evaluations (the ring scene: 6% of its render).
SkeletonQuery CircleSkeleton::Nearest(const Vec3& p) const noexcept {
    return RingNearest(*Ring(), p);
}

Box CircleSkeleton::SupportBox() const {
    // The circle's extent along world axis i is a·sqrt(1 - n_i²).
    const Vec3 half(circleRadius_ * std::sqrt(std::max(0.0, 1 - normal_.x * normal_.x)),
                    circleRadius_ * std::sqrt(std::max(0.0, 1 - normal_.y * normal_.y)),
                    circleRadius_ * std::sqrt(std::max(0.0, 1 - normal_.z * normal_.z)));
    return Box{center_ - half, center_ + half}.Expanded(radius_);
}

// The distance to the circle is √((ρ - a)² + h²), ρ the distance from the axis and h the height
// over the plane. Along [a, b], h is linear and ρ convex (the distance to a line): ρ ranges
// over [least distance from the axis line to the segment, the larger end's], h between its
// ends'. The distance is bounded by its least and largest values over that (ρ, h) box.
Interval RingDistanceRange(const RingForm& ring, const Vec3& a, const Vec3& b) noexcept {
    const Vec3& center = ring.center;
    const Vec3& normal = ring.normal;
    const double circleRadius = ring.circleRadius;
    const auto height = [&](const Vec3& p) { return glm::dot(p - center, normal); };
    const auto axisDistance = [&](const Vec3& p) {
        const Vec3 w = p - center;
        return glm::length(w - glm::dot(w, normal) * normal);
    };
    const double ha = height(a), hb = height(b);
    // The least ρ: the segment's distance to the axis line, in the plane's coordinates.
    const Vec3 d = b - a, wa = a - center;
    const Vec3 dp = d - glm::dot(d, normal) * normal, wp = wa - glm::dot(wa, normal) * normal;
    const double dd = glm::dot(dp, dp);
    const double s = dd > 0 ? std::clamp(-glm::dot(wp, dp) / dd, 0.0, 1.0) : 0.0;
    const double rhoLo = glm::length(wp + s * dp),
                 rhoHi = std::max(axisDistance(a), axisDistance(b));
    const double rhoOffLo = circleRadius < rhoLo   ? rhoLo - circleRadius
                            : circleRadius > rhoHi ? circleRadius - rhoHi
                                                   : 0.0;
    const double rhoOffHi =
        std::max(std::abs(rhoLo - circleRadius), std::abs(rhoHi - circleRadius));
    const double hLo = (ha <= 0) != (hb <= 0) ? 0.0 : std::min(std::abs(ha), std::abs(hb));
    const double hHi = std::max(std::abs(ha), std::abs(hb));
    return {Norm2(rhoOffLo, hLo) * (1 - 1e-15), Norm2(rhoOffHi, hHi) * (1 + 1e-15)};
}

Interval CircleSkeleton::DistanceRange(const Vec3& a, const Vec3& b) const noexcept {
    return RingDistanceRange(*Ring(), a, b);
}

bool CircleSkeleton::Inside(const Vec3& p) const noexcept {
    const Vec3 w = p - center_;
    const double h = glm::dot(w, normal_);
    const double rho = std::sqrt(std::max(0.0, glm::dot(w, w) - h * h));
    return (rho - circleRadius_) * (rho - circleRadius_) + h * h < radius_ * radius_;
}

bool CircleSkeleton::SegmentMeetsSupport(const Vec3& a, const Vec3& b) const noexcept {
    if (Inside(a) || Inside(b)) return true;
    if (a == b) return false;
    // Along x(s) = a + s d: Q(s) = |w|² + a² - R² and ρ²(s) are quadratics; the torus
    // boundary (ρ - a)² + h² = R² satisfies Q² - 4a²ρ² = 0, a quartic. Its roots cut [0, 1]
    // into pieces on which "inside" cannot change, so testing one point per piece is exact.
    const Vec3 d = b - a, w0 = a - center_;
    const double A = circleRadius_, R = radius_;
    const double hw = glm::dot(w0, normal_), hd = glm::dot(d, normal_);
    const double q0 = glm::dot(w0, w0) + A * A - R * R, q1 = 2 * glm::dot(w0, d),
                 q2 = glm::dot(d, d);
    const double p0 = glm::dot(w0, w0) - hw * hw, p1 = 2 * (glm::dot(w0, d) - hw * hd),
                 p2 = glm::dot(d, d) - hd * hd;
    const double k = 4 * A * A;
    const std::vector<double> quartic = {q0 * q0 - k * p0, 2 * q0 * q1 - k * p1,
                                         q1 * q1 + 2 * q0 * q2 - k * p2, 2 * q1 * q2, q2 * q2};
    std::vector<double> cuts = RealRootsIn(quartic, 0, 1);
    cuts.insert(cuts.begin(), 0.0);
    cuts.push_back(1.0);
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
        // Roots themselves lie on the boundary (closed), not in the open support.
        if (cuts[i + 1] > cuts[i] && Inside(a + (0.5 * (cuts[i] + cuts[i + 1])) * d)) return true;
    }
    return false;
}

const SkeletonType& CircleSkeleton::Description() {
    static const SkeletonType type{
        .name = "circle",
        .summary = "a circle; toroidal support",
        .keys = {{"center", KeyKind::Point, true, "the circle's centre", ""},
                 {"normal", KeyKind::Direction, true, "the normal of its plane", ""},
                 {"circle_radius", KeyKind::Positive, true, "the circle's radius a", ""},
                 {"radius", KeyKind::Positive, true, "the support radius R", ""},
                 {"seam", KeyKind::Direction, false,
                  "the in-plane angle's zero, made perpendicular to `normal`", "[1, 0, 0]"}},
        .build = [](const TypeArgs& a) -> std::unique_ptr<Skeleton> {
            return std::make_unique<CircleSkeleton>(a.Vector("center"), a.Vector("normal"),
                                                    a.Number("circle_radius"), a.Number("radius"),
                                                    a.VectorOr("seam", Vec3(1, 0, 0)));
        }};
    return type;
}

namespace {
// y = normal, x from the seam, z = x × y: u = the in-plane angle from x / 2π, v = the
// cross-section angle / 2π, 0 on the outer equator, increasing towards +y.
class CircleMapping final : public Parametrization {
  public:
    CircleMapping(const Vec3& c, const Vec3& normal, double a, const Vec3& seam)
        : c_(c), frame_(detail::AxisFrame(normal, seam)), a_(a) {}
    Uv Map(const Vec3& p) const noexcept override {
        const Vec3 w = p - c_;
        const double x = glm::dot(w, frame_.x), y = glm::dot(w, frame_.y),
                     z = glm::dot(w, frame_.z);
        return {detail::AngleU(x, z), detail::WrapUnit(Atan2(y, Norm2(x, z) - a_) / (2 * Pi))};
    }

  private:
    Vec3 c_;
    detail::Frame frame_;
    double a_;
};
}  // namespace

std::unique_ptr<Parametrization> CircleSkeleton::MakeParametrization(
    const ParametrizationInputs& in) const {
    return std::make_unique<CircleMapping>(center_, normal_, circleRadius_, in.seam);
}

// A sphere of radius a + R.
EnclosingShape CircleSkeleton::Enclosure() const {
    return {.sphere = true, .center = center_, .radius = circleRadius_ + radius_};
}

std::vector<Vec3> CircleSkeleton::Outline() const {
    constexpr int Steps = 64;
    std::vector<Vec3> pts;
    for (int i = 0; i <= Steps; ++i) {
        const double angle = 2 * Pi * i / Steps;
        pts.push_back(center_ + circleRadius_ * (std::cos(angle) * e1_ + std::sin(angle) * e2_));
    }
    return pts;
}

}  // namespace blobtex
