// Barr's global deformations (twist, taper, bend) as BlobTree nodes. A warp W maps the child's
// local space to world space; the node evaluates the child at W⁻¹(p), and gradients follow the
// chain rule ∇F = J_{W⁻¹}ᵀ ∇G(W⁻¹ p). Bounds map a ball of radius ρ around c to a ball of radius
// ρ·sup‖J_{W⁻¹}‖₂ around W⁻¹(c) (the mean value theorem along segments in the ball).
// All three act about the local y axis; wrap them in a transform for other axes.
#pragma once

#include <memory>

#include "blobtex/blobtree/node.h"
#include "blobtex/blobtree/node_type.h"

namespace blobtex {

class Warp {
  public:
    virtual ~Warp() = default;
    virtual std::string Kind() const = 0;
    virtual Vec3 Inverse(const Vec3& p) const noexcept = 0;
    // Columns are ∂W⁻¹/∂p_x, ∂W⁻¹/∂p_y, ∂W⁻¹/∂p_z.
    virtual Mat3 InverseJacobian(const Vec3& p) const noexcept = 0;
    // An upper bound of ‖J_{W⁻¹}‖₂ over the ball.
    virtual double InverseStretchBound(const Ball& region) const noexcept = 0;
    // An upper bound of |J_{W⁻¹}(p) u| over p on the segment [a, b], u its unit direction: how
    // fast W⁻¹ carries a point moving along the segment (at most InverseStretchBound of any
    // ball around it, and much less for a ray across a twist's axis than along it).
    virtual double InverseStretchAlong(const Vec3& a, const Vec3& b) const noexcept = 0;
    // How far W⁻¹ along the segment [a, b] strays from the chord W⁻¹(a) → W⁻¹(b), at equal
    // parameters: an upper bound δ from the second derivative (linear interpolation errs by at
    // most max|f''|/8) and the derivative's jumps (|Δf'|/4 each); +∞ where no chord stands for
    // the segment (the bend's cut). Both errors vanish at the ends: at parameter u the curve is
    // within 4δ·u(1 - u) of the chord (max|f''| u(1 - u)/2, and |Δf'| min(u(1 - u_k), u_k(1 - u))
    // for a jump at u_k).
    virtual double ChordDeviation(const Vec3& a, const Vec3& b) const noexcept = 0;
    // A box containing W(local).
    virtual Box ForwardBox(const Box& local) const = 0;
    // A box containing W of the capsule of the segment [a, b] (local), as tight as the warp
    // can make it from the segment itself (its box's, unless the warp knows better).
    virtual Box ForwardBoxOfCapsule(const Vec3& a, const Vec3& b, double radius) const;
};

// How W⁻¹ carries the segment [a, b] (in the warp's outer space), for bounds of G∘W⁻¹ along it
// from bounds of G in the child's space. The segment's image is a curve within δ =
// ChordDeviation of the chord between the images of a and b, so a bound of G over the points
// within δ of that chord holds along it; where no chord stands for the curve (δ = ∞), or the
// tube's ball would be wider than the image of the segment's ball (radius ρ·sup‖J_{W⁻¹}‖), a
// bound over that image does. Along the segment |dF/ds| ≤ L_G · InverseStretchAlong.
struct WarpedSegment {
    Vec3 from{0}, to{0};  // the chord: the images of a and b
    double deviation = 0;
    bool overTube = true;  // else over `image`
    Ball image;
    double stretchAlong = 1;

    WarpedSegment(const Warp& warp, const Vec3& a, const Vec3& b) noexcept;
    // `tube(from, to, δ)` bounds G within δ of the chord (δ = 0: along the chord itself),
    // `ball(image)` over a ball.
    template <class TubeBound, class BallBound>
    RegionBound Bound(const TubeBound& tube, const BallBound& ball) const noexcept {
        RegionBound r = overTube ? tube(from, to, deviation) : ball(image);
        r.lipschitz *= stretchAlong;
        return r;
    }
};

// Twist: rotates each slice y = const about the y axis by rate·y radians.
class TwistWarp final : public Warp {
  public:
    static const NodeType& Description();  // the node that warps its child by this
    explicit TwistWarp(double radiansPerUnit) : k_(radiansPerUnit) {}
    std::string Kind() const override { return "twist"; }
    Vec3 Inverse(const Vec3& p) const noexcept override;
    Mat3 InverseJacobian(const Vec3& p) const noexcept override;
    double InverseStretchBound(const Ball& region) const noexcept override;
    double InverseStretchAlong(const Vec3& a, const Vec3& b) const noexcept override;
    double ChordDeviation(const Vec3& a, const Vec3& b) const noexcept override;
    Box ForwardBox(const Box& local) const override;
    Box ForwardBoxOfCapsule(const Vec3& a, const Vec3& b, double radius) const override;

  private:
    double k_;
};

// Taper: scales x and z by s(y), linear from scaleFrom at y = from to scaleTo at y = to and
// constant beyond. Precondition: from < to, both scales > 0.
class TaperWarp final : public Warp {
  public:
    static const NodeType& Description();  // the node that warps its child by this
    TaperWarp(double from, double to, double scaleFrom, double scaleTo)
        : y0_(from), y1_(to), s0_(scaleFrom), s1_(scaleTo) {}
    std::string Kind() const override { return "taper"; }
    Vec3 Inverse(const Vec3& p) const noexcept override;
    Mat3 InverseJacobian(const Vec3& p) const noexcept override;
    double InverseStretchBound(const Ball& region) const noexcept override;
    double InverseStretchAlong(const Vec3& a, const Vec3& b) const noexcept override;
    double ChordDeviation(const Vec3& a, const Vec3& b) const noexcept override;
    Box ForwardBox(const Box& local) const override;
    Box ForwardBoxOfCapsule(const Vec3& a, const Vec3& b, double radius) const override;

  private:
    double Scale(double y) const noexcept;
    double ScaleSlope(double y) const noexcept;
    double y0_, y1_, s0_, s1_;
};

// Bend: bends the y axis into a circular arc of curvature `rate` (radians per unit length)
// in the xy plane, towards +x for rate > 0 (towards -x for rate < 0). The local y range
// (-π/|rate|, π/|rate|] fills the whole circle; beyond it the child is not seen.
// Precondition: rate ≠ 0.
class BendWarp final : public Warp {
  public:
    static const NodeType& Description();  // the node that warps its child by this
    explicit BendWarp(double rate) : k_(std::abs(rate)), radius_(1 / k_), mirror_(rate < 0) {}
    std::string Kind() const override { return "bend"; }
    Vec3 Inverse(const Vec3& p) const noexcept override;
    Mat3 InverseJacobian(const Vec3& p) const noexcept override;
    double InverseStretchBound(const Ball& region) const noexcept override;
    double InverseStretchAlong(const Vec3& a, const Vec3& b) const noexcept override;
    double ChordDeviation(const Vec3& a, const Vec3& b) const noexcept override;
    Box ForwardBox(const Box& local) const override;

  private:
    Vec3 Mirrored(const Vec3& p) const noexcept { return mirror_ ? Vec3(-p.x, p.y, p.z) : p; }
    double LeastCentreDistance(const Vec3& a, const Vec3& b) const noexcept;
    double k_;
    double radius_;  // 1/k, the bend's radius: kept, as its inverse is a division in every map
    bool mirror_;
};

class WarpNode final : public Node {
  public:
    WarpNode(std::shared_ptr<const Warp> warp, std::unique_ptr<Node> child)
        : Node(warp->Kind(), NodeRole::SpaceChange),
          warp_(std::move(warp)),
          child_(std::move(child)) {}
    Vec3 ToChild(const Vec3& p) const noexcept override { return warp_->Inverse(p); }
    const Warp* WarpToChild() const noexcept override { return warp_.get(); }
    Vec3 GradientFromChild(const Vec3& p, const Vec3& g) const noexcept override {
        return glm::transpose(warp_->InverseJacobian(p)) * g;
    }
    double Value(const Vec3& p) const noexcept override;
    FieldSample Sample(const Vec3& p) const noexcept override;
    void AccumulateWeights(const Vec3& p, double scale,
                           std::vector<PrimitiveWeight>& out) const override;
    RegionBound Bound(const Ball& region) const noexcept override;
    RegionBound BoundAlong(const Vec3& a, const Vec3& b) const noexcept override;
    RegionBound BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept override;
    Box SupportBox() const override { return warp_->ForwardBox(child_->SupportBox()); }
    bool VanishesOutsideSupport() const override { return child_->VanishesOutsideSupport(); }
    void ForEachChild(const std::function<void(const Node&)>& visit) const override {
        visit(*child_);
    }
    const Warp& GetWarp() const { return *warp_; }
    std::unique_ptr<Node> WithChildren(std::vector<std::unique_ptr<Node>> children) const override {
        return std::make_unique<WarpNode>(warp_, std::move(children.at(0)));
    }

  private:
    std::shared_ptr<const Warp> warp_;  // shared with rebuilt copies
    std::unique_ptr<Node> child_;
};

}  // namespace blobtex
