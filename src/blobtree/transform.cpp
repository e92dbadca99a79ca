#include "blobtex/blobtree/transform.h"

namespace blobtex {

TransformNode::TransformNode(const Affine& worldFromLocal, std::unique_ptr<Node> child)
    : Node("transform", NodeRole::SpaceChange),
      worldFromLocal_(worldFromLocal),
      localFromWorld_(worldFromLocal.Inverse()),
      localStretch_(SpectralNorm(localFromWorld_.linear)),
      child_(std::move(child)) {}

double TransformNode::Value(const Vec3& p) const noexcept {
    return child_->Value(localFromWorld_.Apply(p));
}

FieldSample TransformNode::Sample(const Vec3& p) const noexcept {
    FieldSample s = child_->Sample(localFromWorld_.Apply(p));
    s.gradient = glm::transpose(localFromWorld_.linear) * s.gradient;  // chain rule
    return s;
}

void TransformNode::AccumulateWeights(const Vec3& p, double scale,
                                      std::vector<PrimitiveWeight>& out) const {
    child_->AccumulateWeights(localFromWorld_.Apply(p), scale, out);
}

// The ball maps into one of radius ρ‖A‖₂; |∇F| = |Aᵀ ∇F_child| ≤ ‖A‖₂ |∇F_child|.
RegionBound TransformNode::Bound(const Ball& region) const noexcept {
    RegionBound r =
        child_->Bound(Ball{localFromWorld_.Apply(region.center), region.radius * localStretch_});
    r.lipschitz *= localStretch_;
    return r;
}

RegionBound TransformNode::BoundAlong(const Vec3& a, const Vec3& b) const noexcept {
    RegionBound r = child_->BoundAlong(localFromWorld_.Apply(a), localFromWorld_.Apply(b));
    r.lipschitz *= localStretch_;  // |∇F| = |Aᵀ ∇F_child| ≤ ‖A‖₂ |∇F_child|
    return r;
}

// The tube maps into the one of radius ρ‖A‖₂ about the segment's image.
RegionBound TransformNode::BoundNear(const Vec3& a, const Vec3& b, double radius) const noexcept {
    RegionBound r = child_->BoundNear(localFromWorld_.Apply(a), localFromWorld_.Apply(b),
                                      radius * localStretch_);
    r.lipschitz *= localStretch_;
    return r;
}

Box TransformNode::SupportBox() const {
    return TransformBox(child_->SupportBox(), worldFromLocal_);
}

const NodeType& TransformNode::Description() {
    static const NodeType type{
        .name = "transform",
        .summary = "its child moved: world = translate · rotate · scale · local",
        .keys = {{"translate", KeyKind::Point, false, "the offset", "[0, 0, 0]"},
                 {"rotate", KeyKind::Rotation, false, "a rotation about an axis through the origin",
                  "none"},
                 {"scale", KeyKind::Scale, false, "scale factors along x, y, z, applied first",
                  "1"},
                 {"child", KeyKind::Child, true, "the node moved", ""}},
        .build = [](NodeArgs& a) -> std::unique_ptr<Node> {
            return std::make_unique<TransformNode>(WorldFromLocalOf(a), a.TakeChild("child"));
        }};
    return type;
}

Affine WorldFromLocalOf(const TypeArgs& a) {
    const Vec3 k = a.VectorOr("scale", Vec3(1));
    Affine worldFromLocal;
    worldFromLocal.linear = Mat3(Vec3(k.x, 0, 0), Vec3(0, k.y, 0), Vec3(0, 0, k.z));
    if (a.Has("rotate"))
        worldFromLocal.linear =
            RotationAbout(glm::normalize(a.Vector("rotate")), a.Number("rotate") * Pi / 180) *
            worldFromLocal.linear;
    worldFromLocal.offset = a.VectorOr("translate", Vec3(0));
    return worldFromLocal;
}

}  // namespace blobtex
