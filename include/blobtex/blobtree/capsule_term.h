// A point or line primitive whose kernel profile is a cubic in s = r²/R² (the soft-object kernel
// of eq. 2, the cubic one), in a flat form the inner loops evaluate with no virtual call:
// c·f = Σ k_i s^i for s < 1, the strength c folded into k. The compiled field keeps one per such
// primitive in world space; the eq.-7 trajectories sample C and its partners through one in
// the primitive's space. The one evaluation of point and line fields outside the tree.
#pragma once

#include <algorithm>
#include <optional>

#include "blobtex/blobtree/node.h"
#include "blobtex/skeleton/skeleton.h"

namespace blobtex {

class Primitive;

struct CapsuleTerm {
    Vec3 a{0}, ab{0};          // from, to - from (ab = 0 for a point)
    double invAbLengthSq = 0;  // 1/|ab|² (0 for a point: the projection is then a)
    double radius = 0, invRSq = 0;
    double k[4] = {0, 0, 0, 0};
    double peak = 0;       // the distance where |df/dr| peaks
    double lipschitz = 0;  // |c| max |df/dr|
    bool IsPoint() const { return invAbLengthSq == 0; }

    // The parameter of the segment point closest to p (0 for a point).
    double ClosestParameter(const Vec3& p) const noexcept {
        return std::clamp(glm::dot(p - a, ab) * invAbLengthSq, 0.0, 1.0);
    }
    // c·f and its gradient: the closest point of the segment, then the cubic profile in s.
    FieldSample Sample(const Vec3& p) const noexcept {
        const Vec3 d = p - a;
        const double t = std::clamp(glm::dot(d, ab) * invAbLengthSq, 0.0, 1.0);
        const Vec3 offset = d - t * ab;
        const double s = LengthSquared(offset) * invRSq;
        if (s >= 1) return {};
        const double value = k[0] + s * (k[1] + s * (k[2] + s * k[3]));
        const double slope = k[1] + s * (2 * k[2] + s * (3 * k[3]));
        return {value, (slope * 2 * invRSq) * offset};
    }
    double Value(const Vec3& p) const noexcept {
        const Vec3 d = p - a;
        const double t = std::clamp(glm::dot(d, ab) * invAbLengthSq, 0.0, 1.0);
        const double s = LengthSquared(d - t * ab) * invRSq;
        return s >= 1 ? 0.0 : k[0] + s * (k[1] + s * (k[2] + s * k[3]));
    }
    double Distance(const Vec3& p) const noexcept {
        const Vec3 d = p - a;
        const double t = std::clamp(glm::dot(d, ab) * invAbLengthSq, 0.0, 1.0);
        return glm::length(d - t * ab);
    }
    // The skeleton query at p, as Skeleton::Closest gives it.
    SkeletonQuery Closest(const Vec3& p) const noexcept {
        SkeletonQuery q;
        q.param = IsPoint() ? 0 : ClosestParameter(p);
        q.closest = a + q.param * ab;
        q.distance = glm::length(p - q.closest);
        q.supportRadius = radius;
        return q;
    }
};

// The primitive's capsule term under worldFromLocal, a similarity of uniform scale σ > 0 (so
// that r_world = r_local / σ), or nothing when its skeleton is no capsule or its kernel's profile
// no cubic.
std::optional<CapsuleTerm> MakeCapsuleTerm(const Primitive& primitive, const Affine& worldFromLocal,
                                           double sigma);
// The same for one capsule piece of the primitive's skeleton (a poly-line's segment), or nothing
// when its kernel's profile is no cubic.
std::optional<CapsuleTerm> MakeCapsuleTerm(const Primitive& primitive, const CapsuleForm& piece,
                                           const Affine& worldFromLocal, double sigma);

}  // namespace blobtex
