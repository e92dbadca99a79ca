#include "blobtex/blobtree/capsule_term.h"

#include <cmath>

#include "blobtex/blobtree/primitive.h"

namespace blobtex {

std::optional<CapsuleTerm> MakeCapsuleTerm(const Primitive& primitive, const Affine& worldFromLocal,
                                           double sigma) {
    const std::optional<CapsuleForm> capsule = primitive.GetSkeleton().Capsule();
    if (!capsule) return std::nullopt;
    return MakeCapsuleTerm(primitive, *capsule, worldFromLocal, sigma);
}

std::optional<CapsuleTerm> MakeCapsuleTerm(const Primitive& primitive, const CapsuleForm& piece,
                                           const Affine& worldFromLocal, double sigma) {
    double k[4];
    if (!(sigma > 0) || !primitive.GetKernel().CubicProfile(k)) return std::nullopt;
    CapsuleTerm c;
    c.a = worldFromLocal.Apply(piece.from);
    c.ab = piece.IsPoint() ? Vec3(0) : worldFromLocal.Apply(piece.to) - c.a;
    c.invAbLengthSq = piece.IsPoint() ? 0.0 : 1 / glm::dot(c.ab, c.ab);
    c.radius = piece.radius / sigma;  // r_world = r_local / σ
    c.invRSq = 1 / (c.radius * c.radius);
    const double strength = primitive.Strength();
    for (int i = 0; i < 4; ++i) c.k[i] = strength * k[i];
    const Kernel& kernel = primitive.GetKernel();
    c.peak = kernel.PeakSlopeDistance(c.radius);
    c.lipschitz = std::abs(strength) * kernel.Lipschitz(c.radius);
    return c;
}

}  // namespace blobtex
