#include "blobtex/blobtree/primitive_sampler.h"

namespace blobtex {

PrimitiveSampler::PrimitiveSampler(const Primitive& primitive) : primitive_(&primitive) {
    if (!primitive.GetKernel().CubicProfile(k_)) return;  // Kind::Other
    const Skeleton& s = primitive.GetSkeleton();
    const double R = s.MaxSupportRadius();
    radius_ = R;
    invRSq_ = 1 / (R * R);
    strength_ = primitive.Strength();
    if (const std::optional<CapsuleForm> c = s.Capsule()) {
        a_ = c->from;
        if (c->IsPoint()) {
            kind_ = Kind::Point;
        } else {
            kind_ = Kind::Line;
            ab_ = c->to - c->from;
            invAbLengthSq_ = 1 / glm::dot(ab_, ab_);
        }
    }
}

}  // namespace blobtex
