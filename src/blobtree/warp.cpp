#include "blobtex/blobtree/warp.h"

#include <algorithm>
#include <cmath>

namespace blobtex {

namespace {
// The largest distance from the y axis over a ball.
double MaxAxisDistance(const Ball& b) { return std::hypot(b.center.x, b.center.z) + b.radius; }
// The largest |x| and |z| over a box, as a symmetric xz box.
double MaxRadial(const Box& b) {
    double r = 0;
    for (int i = 0; i < 8; ++i) {
        const Vec3 c = b.Corner(i);
        r = std::max(r, std::hypot(c.x, c.z));
    }
    return r;
}
// A stretch cap where a warp is singular (the bend's centre line): bounds stay finite.
constexpr double MaxStretch = 1e9;
}  // namespace

// --- twist ---------------------------------------------------------------------------------

Vec3 TwistWarp::Inverse(const Vec3& p) const noexcept {
    const double t = k_ * p.y, c = std::cos(t), s = std::sin(t);
    return {p.x * c + p.z * s, p.y, -p.x * s + p.z * c};
}

Mat3 TwistWarp::InverseJacobian(const Vec3& p) const noexcept {
    const double t = k_ * p.y, c = std::cos(t), s = std::sin(t);
    return Mat3(Vec3(c, 0, -s), Vec3(k_ * (-p.x * s + p.z * c), 1, k_ * (-p.x * c - p.z * s)),
                Vec3(s, 0, c));
}

double TwistWarp::InverseStretchBound(const Ball& region) const noexcept {
    return 1 + std::abs(k_) * MaxAxisDistance(region);
}

Box TwistWarp::ForwardBox(const Box& local) const {
    if (local.IsEmpty()) return local;
    const double r = MaxRadial(local);
    return {{-r, local.lo.y, -r}, {r, local.hi.y, r}};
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

Box TaperWarp::ForwardBox(const Box& local) const {
    if (local.IsEmpty()) return local;
    const double r = MaxRadial(local) * std::max(s0_, s1_);
    return {{-r, local.lo.y, -r}, {r, local.hi.y, r}};
}

// --- bend ----------------------------------------------------------------------------------
// Forward (rate k > 0): θ = k y, ρ = 1/k - x, world = (1/k - ρ cos θ, ρ sin θ, z).

Vec3 BendWarp::Inverse(const Vec3& pWorld) const noexcept {
    const Vec3 p = Mirrored(pWorld);
    const double dx = 1 / k_ - p.x;
    const double rho = std::hypot(dx, p.y);
    const double theta = std::atan2(p.y, dx);
    return Mirrored(Vec3(1 / k_ - rho, theta / k_, p.z));
}

Mat3 BendWarp::InverseJacobian(const Vec3& pWorld) const noexcept {
    const Vec3 p = Mirrored(pWorld);
    const double dx = 1 / k_ - p.x;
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
    const double rhoMin = std::hypot(1 / k_ - c.x, c.y) - region.radius;
    if (rhoMin * k_ * MaxStretch <= 1) return MaxStretch;
    return std::max(1.0, 1 / (k_ * rhoMin));
}

Box BendWarp::ForwardBox(const Box& localIn) const {
    if (localIn.IsEmpty()) return localIn;
    Box local;
    local.Extend(Mirrored(localIn.lo));
    local.Extend(Mirrored(localIn.hi));
    const double rho = std::max(std::abs(1 / k_ - local.lo.x), std::abs(1 / k_ - local.hi.x));
    Box world{{1 / k_ - rho, -rho, local.lo.z}, {1 / k_ + rho, rho, local.hi.z}};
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
