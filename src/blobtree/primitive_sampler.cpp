#include "blobtex/blobtree/primitive_sampler.h"

#include "blobtex/skeleton/line.h"
#include "blobtex/skeleton/point.h"

namespace blobtex {

PrimitiveSampler::PrimitiveSampler(const Primitive& primitive) : primitive_(&primitive) {
    if (!primitive.GetKernel().CubicProfile(k_)) return;  // Kind::Other
    const Skeleton& s = primitive.GetSkeleton();
    const double R = s.MaxSupportRadius();
    radius_ = R;
    invRSq_ = 1 / (R * R);
    strength_ = primitive.Strength();
    if (const auto* p = dynamic_cast<const PointSkeleton*>(&s)) {
        kind_ = Kind::Point;
        a_ = p->Center();
    } else if (const auto* l = dynamic_cast<const LineSkeleton*>(&s)) {
        kind_ = Kind::Line;
        a_ = l->From();
        ab_ = l->To() - l->From();
        invAbLengthSq_ = 1 / glm::dot(ab_, ab_);
    }
}

}  // namespace blobtex
