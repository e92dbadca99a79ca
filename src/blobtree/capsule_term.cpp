#include "blobtex/blobtree/capsule_term.h"

#include <cmath>

#include "blobtex/blobtree/primitive.h"

namespace blobtex {

std::optional<CapsuleTerm> MakeCapsuleTerm(const Primitive& primitive, const Affine& worldFromLocal,
                                           double sigma) {
    double k[4];
    if (!(sigma > 0) || !primitive.GetKernel().CubicProfile(k)) return std::nullopt;
    const std::optional<CapsuleForm> capsule = primitive.GetSkeleton().Capsule();
    if (!capsule) return std::nullopt;
    CapsuleTerm c;
    c.a = worldFromLocal.Apply(capsule->from);
    c.ab = capsule->IsPoint() ? Vec3(0) : worldFromLocal.Apply(capsule->to) - c.a;
    c.invAbLengthSq = capsule->IsPoint() ? 0.0 : 1 / glm::dot(c.ab, c.ab);
    c.radius = capsule->radius / sigma;  // r_world = r_local / σ
    c.invRSq = 1 / (c.radius * c.radius);
    const double strength = primitive.Strength();
    for (int i = 0; i < 4; ++i) c.k[i] = strength * k[i];
    const Kernel& kernel = primitive.GetKernel();
    c.peak = kernel.PeakSlopeDistance(c.radius);
    c.lipschitz = std::abs(strength) * kernel.Lipschitz(c.radius);
    return c;
}

}  // namespace blobtex
