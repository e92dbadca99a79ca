#include "blobtex/blobtree/primitive.h"

#include <algorithm>
#include <cmath>

namespace blobtex {

Primitive::Primitive(std::string name, std::unique_ptr<Skeleton> skeleton,
                     std::shared_ptr<const Kernel> kernel, double strength, Attributes attributes)
    : Node(skeleton->TypeName(), NodeRole::Primitive),
      name_(std::move(name)),
      skeleton_(std::move(skeleton)),
      kernel_(std::move(kernel)),
      strength_(strength),
      attributes_(std::move(attributes)) {}

EvaluationCounters& ThreadEvaluationCounters() noexcept {
    static thread_local EvaluationCounters counters;
    return counters;
}

double Primitive::Value(const Vec3& p) const noexcept {
    ++ThreadEvaluationCounters().fields;
    const SkeletonQuery q = skeleton_->Nearest(p);
    const double s = LengthSquared(p - q.closest) / (q.supportRadius * q.supportRadius);
    return s >= 1 ? 0.0 : strength_ * kernel_->Profile(s);  // the same arithmetic as Sample()
}

FieldSample Primitive::Sample(const Vec3& p) const noexcept {
    ++ThreadEvaluationCounters().fields;
    const SkeletonQuery q = skeleton_->Nearest(p);
    const double R = q.supportRadius;
    const Vec3 offset = p - q.closest;
    const double rSq = LengthSquared(offset);
    const double s = rSq / (R * R);
    if (s >= 1) return {};
    // f = h(s), s = r²/R(p)²: ∇s = 2(p - q)/R² - 2 r²/R³ ∇R (the cone's R'(t)∇t term).
    const Vec3 gradS = (2 / (R * R)) * offset - (2 * rSq / (R * R * R)) * q.supportRadiusGradient;
    return {strength_ * kernel_->Profile(s), (strength_ * kernel_->ProfileDerivative(s)) * gradS};
}

void Primitive::AccumulateWeights(const Vec3& p, double scale,
                                  std::vector<PrimitiveWeight>& out) const {
    if (scale > 0 && Value(p) > 0) out.push_back({this, scale, p});
}

Interval Primitive::DistanceBound(const Ball& region) const noexcept {
    const double d = skeleton_->Distance(region.center);
    return {std::max(0.0, d - region.radius), d + region.radius};
}

RegionBound Primitive::Bound(const Ball& region) const noexcept {
    ++ThreadEvaluationCounters().bounds;
    const Interval d = DistanceBound(region);
    const Skeleton::SupportRadii radii =
        skeleton_->SupportRadiiNear(region.center, region.center, region.radius);
    return {ValueOverDistances(d, radii.range), LipschitzOverDistances(d, radii)};
}

RegionBound Primitive::BoundAlong(const Vec3& a, const Vec3& b) const noexcept {
    ++ThreadEvaluationCounters().bounds;
    const Interval d = skeleton_->DistanceRange(a, b);
    const Skeleton::SupportRadii radii = skeleton_->SupportRadiiNear(a, b, 0);
    return {ValueOverDistances(d, radii.range), LipschitzOverDistances(d, radii)};
}

RegionBound Primitive::BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept {
    ++ThreadEvaluationCounters().bounds;
    const Interval d = skeleton_->DistanceRange(a, b);
    const Interval near{std::max(0.0, d.lo - radius), d.hi + radius};
    const Skeleton::SupportRadii radii = skeleton_->SupportRadiiNear(a, b, radius);
    return {ValueOverDistances(near, radii.range), LipschitzOverDistances(near, radii)};
}

Interval Primitive::ValueOverDistances(Interval d, Interval radii) const noexcept {
    // f grows with R at fixed r, so the extreme radii give the extreme values.
    const Interval f{kernel_->ValueBound(d, radii.lo).lo, kernel_->ValueBound(d, radii.hi).hi};
    return strength_ * f;
}

double Primitive::LipschitzOverDistances(Interval d,
                                         const Skeleton::SupportRadii& radii) const noexcept {
    const double rLo = radii.range.lo, rHi = radii.range.hi;
    if (d.lo >= rHi) return 0;
    if (rLo == rHi && radii.slope == 0) return std::abs(strength_) * kernel_->SlopeBound(d, rLo);
    // f = h(r²/R²): ∂f/∂r = G(r/R)/R with G(x) = 2x h'(x²), so over r in d and R in the range
    // |∂f/∂r| ≤ max G over [d.lo/R_hi, d.hi/R_lo], / R_lo — the slope bound at R_lo over the
    // distances [d.lo R_lo/R_hi, d.hi]; and where R varies (a cone's slab; a segment across
    // its axis sees one R with ∇R ≠ 0), |∂f/∂R| |∇R| ≤ max|2s h'(s)| / R_lo · |∇R|.
    const double slope = kernel_->SlopeBound({d.lo * (rLo / rHi), d.hi}, rLo) +
                         kernel_->UnitRadiusSensitivity() / rLo * radii.slope;
    return std::abs(strength_) * slope;
}

double Primitive::SurfaceDistance(double iso, double R) const {
    return kernel_->IsoDistance(iso / strength_, R);
}

}  // namespace blobtex
