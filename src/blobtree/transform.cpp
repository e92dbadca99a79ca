#include "blobtex/blobtree/transform.h"

namespace blobtex {

TransformNode::TransformNode(const Affine& worldFromLocal, std::unique_ptr<Node> child)
    : worldFromLocal_(worldFromLocal),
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

Interval TransformNode::ValueBound(const Ball& region) const noexcept {
    return child_->ValueBound(
        Ball{localFromWorld_.Apply(region.center), region.radius * localStretch_});
}

double TransformNode::LipschitzBound(const Ball& region) const noexcept {
    return localStretch_ * child_->LipschitzBound(Ball{localFromWorld_.Apply(region.center),
                                                       region.radius * localStretch_});
}

RegionBound TransformNode::BoundAlong(const Vec3& a, const Vec3& b) const noexcept {
    RegionBound r = child_->BoundAlong(localFromWorld_.Apply(a), localFromWorld_.Apply(b));
    r.lipschitz *= localStretch_;  // |∇F| = |Aᵀ ∇F_child| ≤ ‖A‖₂ |∇F_child|
    return r;
}

Box TransformNode::SupportBox() const {
    return TransformBox(child_->SupportBox(), worldFromLocal_);
}

}  // namespace blobtex
