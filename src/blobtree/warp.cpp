#include "blobtex/blobtree/warp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "blobtex/math/trig.h"

namespace blobtex {

namespace {
// The largest distance from the y axis over a ball.
double MaxAxisDistance(const Ball& b) { return Norm2(b.center.x, b.center.z) + b.radius; }
// The largest |x| and |z| over a box, as a symmetric xz box.
double MaxRadial(const Box& b) {
    double r = 0;
    for (int i = 0; i < 8; ++i) {
        const Vec3 c = b.Corner(i);
        r = std::max(r, Norm2(c.x, c.z));
    }
    return r;
}
// A stretch cap where a warp is singular (the bend's centre line): bounds stay finite.
constexpr double MaxStretch = 1e9;
// The largest distance from the y axis along a segment (at an end: the distance is convex).
double MaxAxisDistance(const Vec3& a, const Vec3& b) {
    return std::max(Norm2(a.x, a.z), Norm2(b.x, b.z));
}
// |J u| for a warp about the y axis whose J u has the y component u_y and an xz component of
// length at most xzGain |u_xz| + yGain |u_y|.
double AxialStretch(const Vec3& u, double xzGain, double yGain) {
    const double xz = xzGain * Norm2(u.x, u.z) + yGain * std::abs(u.y);
    return std::sqrt(u.y * u.y + xz * xz);
}
}  // namespace

Box Warp::ForwardBoxOfCapsule(const Vec3& a, const Vec3& b, double radius) const {
    Box local;
    local.Extend(a);
    local.Extend(b);
    return ForwardBox(local.Expanded(radius));
}

// --- twist ---------------------------------------------------------------------------------

Vec3 TwistWarp::Inverse(const Vec3& p) const noexcept {
    const auto [s, c] = SinCos(k_ * p.y);
    return {p.x * c + p.z * s, p.y, -p.x * s + p.z * c};
}

Mat3 TwistWarp::InverseJacobian(const Vec3& p) const noexcept {
    const auto [s, c] = SinCos(k_ * p.y);
    return Mat3(Vec3(c, 0, -s), Vec3(k_ * (-p.x * s + p.z * c), 1, k_ * (-p.x * c - p.z * s)),
                Vec3(s, 0, c));
}

double TwistWarp::InverseStretchBound(const Ball& region) const noexcept {
    return 1 + std::abs(k_) * MaxAxisDistance(region);
}

// J u = (R(-k y) u_xz + k u_y v, u_y) with |v| = ρ, the distance from the axis.
double TwistWarp::InverseStretchAlong(const Vec3& a, const Vec3& b) const noexcept {
    const double length = glm::length(b - a);
    if (!(length > 0)) return InverseStretchBound(Ball{a, 0});
    return AxialStretch((b - a) / length, 1, std::abs(k_) * MaxAxisDistance(a, b));
}

// f(t) = R(-k y(t)) p(t): |f''| ≤ 2|k| |D_y| |D_xz| + k² D_y² ρ. (The looser |D|² (|k| + k² ρ)
// made a camera ray's chords, nearly level, three times as wide as they are.)
double TwistWarp::ChordDeviation(const Vec3& a, const Vec3& b) const noexcept {
    const Vec3 d = b - a;
    const double dy = std::abs(d.y);
    return dy * (2 * std::abs(k_) * Norm2(d.x, d.z) + k_ * k_ * dy * MaxAxisDistance(a, b)) / 8;
}

Box TwistWarp::ForwardBox(const Box& local) const {
    if (local.IsEmpty()) return local;
    const double r = MaxRadial(local);
    return {{-r, local.lo.y, -r}, {r, local.hi.y, r}};
}

// A twist keeps each point's distance from the axis and its height: the capsule's image is
// within its largest distance from the axis (at an end of the segment, plus the radius).
Box TwistWarp::ForwardBoxOfCapsule(const Vec3& a, const Vec3& b, double radius) const {
    const double r = MaxAxisDistance(a, b) + radius;
    return {{-r, std::min(a.y, b.y) - radius, -r}, {r, std::max(a.y, b.y) + radius, r}};
}

// --- taper ---------------------------------------------------------------------------------

double TaperWarp::Scale(double y) const noexcept {
    const double t = std::clamp((y - y0_) / (y1_ - y0_), 0.0, 1.0);
    return s0_ + (s1_ - s0_) * t;
}

double TaperWarp::ScaleSlope(double y) const noexcept {
    return (y > y0_ && y < y1_) ? (s1_ - s0_) / (y1_ - y0_) : 0.0;
}

Vec3 TaperWarp::Inverse(const Vec3& p) const noexcept {
    const double s = Scale(p.y);
    return {p.x / s, p.y, p.z / s};
}

Mat3 TaperWarp::InverseJacobian(const Vec3& p) const noexcept {
    const double s = Scale(p.y), ds = ScaleSlope(p.y);
    return Mat3(Vec3(1 / s, 0, 0), Vec3(-p.x * ds / (s * s), 1, -p.z * ds / (s * s)),
                Vec3(0, 0, 1 / s));
}

double TaperWarp::InverseStretchBound(const Ball& region) const noexcept {
    const double sMin = std::min(s0_, s1_);
    const double slope = std::abs(s1_ - s0_) / (y1_ - y0_);
    return std::max(1.0, 1 / sMin) + slope * MaxAxisDistance(region) / (sMin * sMin);
}

// J u = (h u_x + x h' u_y, u_y, h u_z + z h' u_y) with h = 1/s: s is monotone in y, so its
// least value on the segment is at an end, and h' = -σ/s² only where the segment is inside
// the taper's range.
double TaperWarp::InverseStretchAlong(const Vec3& a, const Vec3& b) const noexcept {
    const double length = glm::length(b - a);
    if (!(length > 0)) return InverseStretchBound(Ball{a, 0});
    const double sMin = std::min(Scale(a.y), Scale(b.y));
    const double yLo = std::min(a.y, b.y), yHi = std::max(a.y, b.y);
    const double slope = (yHi <= y0_ || yLo >= y1_) ? 0.0 : std::abs(s1_ - s0_) / (y1_ - y0_);
    return AxialStretch((b - a) / length, 1 / sMin, slope * MaxAxisDistance(a, b) / (sMin * sMin));
}

// f = (x h(y), y, z h(y)) with h = 1/s: where s is linear (slope σ), h' = -σ/s², h'' = 2σ²/s³
// and |f''| ≤ 2|D_xz||D_y||h'| + ρ D_y² h'', both largest where s is least along the segment
// (at an end: s is monotone); at y = from and y = to, h' jumps by up to σ/s², so f' by up to
// ρ |D_y| σ/s² there. (With s's least value over the whole taper instead of the segment's, the
// node benchmark's camera rays got chords 2-3 times as wide.)
double TaperWarp::ChordDeviation(const Vec3& a, const Vec3& b) const noexcept {
    const double yLo = std::min(a.y, b.y), yHi = std::max(a.y, b.y);
    if (yHi <= y0_ || yLo >= y1_) return 0;  // s is constant along the segment: W⁻¹ is linear
    const double sMin = std::min(Scale(yLo), Scale(yHi)), sigma = std::abs(s1_ - s0_) / (y1_ - y0_);
    const double rho = MaxAxisDistance(a, b), dy = std::abs(b.y - a.y);
    const double slope = sigma / (sMin * sMin);  // the largest |h'|
    double deviation =
        dy * (2 * Norm2(b.x - a.x, b.z - a.z) * slope + 2 * dy * slope * sigma * rho / sMin) / 8;
    for (const auto& [kink, s] : {std::pair{y0_, s0_}, std::pair{y1_, s1_}})
        if (yLo < kink && kink < yHi) deviation += rho * dy * sigma / (s * s) / 4;
    return deviation;
}

Box TaperWarp::ForwardBox(const Box& local) const {
    if (local.IsEmpty()) return local;
    const double r = MaxRadial(local) * std::max(s0_, s1_);
    return {{-r, local.lo.y, -r}, {r, local.hi.y, r}};
}

// A taper scales each point's distance from the axis by s(y), largest at an end of the height
// range (s is monotone in y).
Box TaperWarp::ForwardBoxOfCapsule(const Vec3& a, const Vec3& b, double radius) const {
    const double yLo = std::min(a.y, b.y) - radius, yHi = std::max(a.y, b.y) + radius;
    const double r = (MaxAxisDistance(a, b) + radius) * std::max(Scale(yLo), Scale(yHi));
    return {{-r, yLo, -r}, {r, yHi, r}};
}

// --- bend ----------------------------------------------------------------------------------
// Forward (rate k > 0): θ = k y, ρ = 1/k - x, world = (1/k - ρ cos θ, ρ sin θ, z).

Vec3 BendWarp::Inverse(const Vec3& pWorld) const noexcept {
    const Vec3 p = Mirrored(pWorld);
    const double dx = radius_ - p.x;
    const double rho = Norm2(dx, p.y);
    const double theta = Atan2(p.y, dx);
    return Mirrored(Vec3(radius_ - rho, theta * radius_, p.z));
}

Mat3 BendWarp::InverseJacobian(const Vec3& pWorld) const noexcept {
    const Vec3 p = Mirrored(pWorld);
    const double dx = radius_ - p.x;
    const double rhoSq = std::max(dx * dx + p.y * p.y, 1e-300);
    const double rho = std::sqrt(rhoSq);
    Mat3 j(Vec3(dx / rho, p.y / (k_ * rhoSq), 0), Vec3(-p.y / rho, dx / (k_ * rhoSq), 0),
           Vec3(0, 0, 1));
    if (mirror_) {  // M J M with M = diag(-1, 1, 1)
        j[0] = Vec3(j[0].x, -j[0].y, -j[0].z);
        j[1].x = -j[1].x;
        j[2].x = -j[2].x;
    }
    return j;
}

double BendWarp::InverseStretchBound(const Ball& region) const noexcept {
    // The rows of J are orthogonal with norms 1, 1/(kρ), 1.
    const Vec3 c = Mirrored(region.center);
    const double rhoMin = Norm2(radius_ - c.x, c.y) - region.radius;
    if (rhoMin * k_ * MaxStretch <= 1) return MaxStretch;
    return std::max(1.0, 1 / (k_ * rhoMin));
}

// The least distance from the bend's centre (1/k, 0) to the segment, in the xy plane of the
// unmirrored warp.
double BendWarp::LeastCentreDistance(const Vec3& a, const Vec3& b) const noexcept {
    const double cx = radius_ - a.x, cy = -a.y, dx = b.x - a.x, dy = b.y - a.y;
    const double dd = dx * dx + dy * dy;
    const double s = dd > 0 ? std::clamp((cx * dx + cy * dy) / dd, 0.0, 1.0) : 0.0;
    return Norm2(cx - s * dx, cy - s * dy);
}

// J's rows are -e_ρ, e_θ/(kρ) and e_z: |J u|² ≤ u_z² + |u_xy|² max(1, 1/(kρ))².
double BendWarp::InverseStretchAlong(const Vec3& aWorld, const Vec3& bWorld) const noexcept {
    const double length = glm::length(bWorld - aWorld);
    if (!(length > 0)) return InverseStretchBound(Ball{aWorld, 0});
    const double rho = LeastCentreDistance(Mirrored(aWorld), Mirrored(bWorld));
    if (!(rho * k_ * MaxStretch > 1)) return MaxStretch;
    const Vec3 u = (bWorld - aWorld) / length;
    const double xy = Norm2(u.x, u.y) * std::max(1.0, 1 / (k_ * rho));
    return std::sqrt(u.z * u.z + xy * xy);
}

// f = (1/k - ρ, θ/k, z) in polar coordinates (ρ, θ) about the centre (1/k, 0): the Hessians of
// ρ and θ have norms 1/ρ and 1/ρ², so f'' = (-ρ'', θ''/k, 0) has |f''| ≤ |D_xy|² √(1/ρ² +
// 1/(kρ²)²) with ρ its least value on the segment (z passes through unchanged). θ jumps by 2π
// across the half-line y = 0, x > 1/k: no chord there.
double BendWarp::ChordDeviation(const Vec3& aWorld, const Vec3& bWorld) const noexcept {
    const Vec3 a = Mirrored(aWorld), b = Mirrored(bWorld);
    const double infinity = std::numeric_limits<double>::infinity();
    if ((a.y <= 0) != (b.y <= 0) || a.y == 0 || b.y == 0) {
        const double s = a.y / (a.y - b.y);  // where the segment meets y = 0 (if it does)
        if (!(std::abs(a.y - b.y) > 0) || a.x + s * (b.x - a.x) >= radius_) return infinity;
    }
    const double rho = LeastCentreDistance(a, b);
    if (!(rho * k_ * MaxStretch > 1)) return infinity;
    const double dxy = Norm2(b.x - a.x, b.y - a.y);
    return dxy * dxy * Norm2(1 / rho, 1 / (k_ * rho * rho)) / 8;
}

// The box's image is an annular sector, ρ ∈ [1/k - x_hi, 1/k - x_lo] and θ ∈ [k y_lo, k y_hi]
// (times its z range): its box holds the sector's four corners and the outer arc's points where
// θ passes a multiple of π/2. Only ρ ≥ 0 and θ ∈ [-π, π] are ever reached (W⁻¹ gives no
// others), so the sector is clipped to them: a box wider than that maps to at most the disc.
// (The box of the whole disc, as before, is 3× wider than the node benchmark's bent lines.)
Box BendWarp::ForwardBox(const Box& localIn) const {
    if (localIn.IsEmpty()) return localIn;
    Box local;
    local.Extend(Mirrored(localIn.lo));
    local.Extend(Mirrored(localIn.hi));
    const double rhoHi = std::max(radius_ - local.lo.x, 0.0);
    const double rhoLo = std::clamp(radius_ - local.hi.x, 0.0, rhoHi);
    const double thetaLo = std::clamp(k_ * local.lo.y, -Pi, Pi);
    const double thetaHi = std::clamp(k_ * local.hi.y, thetaLo, Pi);
    Box world;
    const auto add = [&](double rho, double cosTheta, double sinTheta) {
        world.Extend(Vec3(radius_ - rho * cosTheta, rho * sinTheta, local.lo.z));
    };
    for (const double theta : {thetaLo, thetaHi})
        for (const double rho : {rhoLo, rhoHi}) add(rho, std::cos(theta), std::sin(theta));
    constexpr double Quadrant = Pi / 2;
    constexpr double Cos[4] = {1, 0, -1, 0}, Sin[4] = {0, 1, 0, -1};
    for (int m = static_cast<int>(std::ceil(thetaLo / Quadrant));
         m <= static_cast<int>(std::floor(thetaHi / Quadrant)); ++m)
        add(rhoHi, Cos[(m % 4 + 4) % 4], Sin[(m % 4 + 4) % 4]);
    // The corners' sines and cosines are rounded: widen by more than their error.
    const double slack = 1e-12 * (radius_ + rhoHi);
    world.lo -= Vec3(slack, slack, 0);
    world.hi += Vec3(slack, slack, 0);
    world.hi.z = local.hi.z;
    Box out;
    out.Extend(Mirrored(world.lo));
    out.Extend(Mirrored(world.hi));
    return out;
}

// --- node ----------------------------------------------------------------------------------

double WarpNode::Value(const Vec3& p) const noexcept { return child_->Value(warp_->Inverse(p)); }

FieldSample WarpNode::Sample(const Vec3& p) const noexcept {
    FieldSample s = child_->Sample(warp_->Inverse(p));
    s.gradient = glm::transpose(warp_->InverseJacobian(p)) * s.gradient;
    return s;
}

void WarpNode::AccumulateWeights(const Vec3& p, double scale,
                                 std::vector<PrimitiveWeight>& out) const {
    child_->AccumulateWeights(warp_->Inverse(p), scale, out);
}

RegionBound WarpNode::Bound(const Ball& region) const noexcept {
    const double stretch = warp_->InverseStretchBound(region);
    RegionBound r = child_->Bound(Ball{warp_->Inverse(region.center), region.radius * stretch});
    r.lipschitz *= stretch;
    return r;
}

WarpedSegment::WarpedSegment(const Warp& warp, const Vec3& a, const Vec3& b) noexcept
    : from(warp.Inverse(a)),
      to(warp.Inverse(b)),
      deviation(warp.ChordDeviation(a, b)),
      stretchAlong(warp.InverseStretchAlong(a, b)) {
    const Ball segment = Ball::Bounding(a, b);
    const double tubeRadius = 0.5 * glm::length(to - from) + deviation;  // ∞ for δ = ∞
    // Every warp stretches by at least 1 somewhere in a ball: no need to ask when the tube's
    // ball is no wider than the segment's.
    if (tubeRadius <= segment.radius) return;
    const double imageRadius = segment.radius * warp.InverseStretchBound(segment);
    overTube = tubeRadius <= imageRadius;
    if (!overTube) image = Ball{warp.Inverse(segment.center), imageRadius};
}

// The child's segment bound where W⁻¹ is linear along the segment (δ = 0: a taper beyond its
// range, a twist of rate 0), else its bound over the tube of radius δ about the chord.
RegionBound WarpNode::BoundAlong(const Vec3& a, const Vec3& b) const noexcept {
    return WarpedSegment(*warp_, a, b)
        .Bound(
            [&](const Vec3& la, const Vec3& lb, double deviation) {
                return deviation == 0 ? child_->BoundAlong(la, lb)
                                      : child_->BoundNear(la, lb, deviation);
            },
            [&](const Ball& image) { return child_->Bound(image); });
}

// A point of the tube is within ρ of the segment, and W⁻¹ (stretching by at most s over the
// tube's ball, which holds both) puts it within s·ρ of that segment point's image, itself within
// δ of the chord: the tube of radius δ + s·ρ about the chord holds the tube's image. Where that
// is wider than the image of the tube's ball (or no chord stands for the segment), the ball.
RegionBound WarpNode::BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept {
    const Ball segment = Ball::Bounding(a, b);
    const Ball ball{segment.center, segment.radius + radius};
    const double stretch = warp_->InverseStretchBound(ball);
    const double deviation = warp_->ChordDeviation(a, b);
    const Vec3 from = warp_->Inverse(a), to = warp_->Inverse(b);
    const double near = deviation + stretch * radius;  // ∞ for δ = ∞
    RegionBound r = 0.5 * glm::length(to - from) + near <= ball.radius * stretch
                        ? child_->BoundNear(from, to, near)
                        : child_->Bound(Ball{warp_->Inverse(ball.center), ball.radius * stretch});
    r.lipschitz *= stretch;
    return r;
}

// The warp nodes' keys: the warp's own, then the child.
namespace {
std::vector<TypeKey> WarpKeys(std::vector<TypeKey> keys) {
    keys.push_back({"child", KeyKind::Child, true, "the node warped", ""});
    return keys;
}
std::unique_ptr<Node> MakeWarpNode(std::unique_ptr<Warp> warp, NodeArgs& a) {
    return std::make_unique<WarpNode>(std::move(warp), a.TakeChild("child"));
}
}  // namespace

const NodeType& TwistWarp::Description() {
    static const NodeType type{
        .name = "twist",
        .summary = "its child twisted: each slice y = const rotated about the y axis by rate·y",
        .keys = WarpKeys({{"rate", KeyKind::Number, true, "degrees per unit length", ""}}),
        .build = [](NodeArgs& a) -> std::unique_ptr<Node> {
            return MakeWarpNode(std::make_unique<TwistWarp>(a.Number("rate") * Pi / 180), a);
        }};
    return type;
}

const NodeType& TaperWarp::Description() {
    static const NodeType type{
        .name = "taper",
        .summary =
            "its child tapered: x and z scaled by s(y), linear from `scale_from` at y = `from` "
            "to `scale_to` at y = `to`, constant beyond",
        .keys = WarpKeys({{"from", KeyKind::Number, true, "where the taper starts (y)", ""},
                          {"to", KeyKind::Number, true, "where it ends (y), above `from`", ""},
                          {"scale_from", KeyKind::Positive, true, "s at `from`", ""},
                          {"scale_to", KeyKind::Positive, true, "s at `to`", ""}}),
        .build = [](NodeArgs& a) -> std::unique_ptr<Node> {
            if (!(a.Number("to") > a.Number("from"))) a.Fail("to", "expected taper 'to' > 'from'");
            return MakeWarpNode(
                std::make_unique<TaperWarp>(a.Number("from"), a.Number("to"),
                                            a.Number("scale_from"), a.Number("scale_to")),
                a);
        }};
    return type;
}

const NodeType& BendWarp::Description() {
    static const NodeType type{
        .name = "bend",
        .summary =
            "its child bent: the y axis becomes a circular arc of curvature `rate` in the xy "
            "plane, towards +x for positive rates",
        .keys =
            WarpKeys({{"rate", KeyKind::Number, true, "degrees per unit length, non-zero", ""}}),
        .build = [](NodeArgs& a) -> std::unique_ptr<Node> {
            const double rate = a.Number("rate") * Pi / 180;
            if (rate == 0) a.Fail("rate", "expected a non-zero bend 'rate'");
            return MakeWarpNode(std::make_unique<BendWarp>(rate), a);
        }};
    return type;
}

}  // namespace blobtex
