// The skeleton interface: the geometric part of a primitive (where it is and how far its
// support reaches). A primitive's field is f(r; R) with r the distance to the skeleton's
// closest point and R the support radius there (constant except for the cone).
#pragma once

#include <string>

#include "blobtex/math/box.h"
#include "blobtex/math/interval.h"

namespace blobtex {

struct SkeletonQuery {
    Vec3 closest{0};                // q: the skeleton point nearest to the query point
    double distance = 0;            // r = |p - q|
    double param = 0;               // line/cone: t in [0, 1]; polyline: arc length; circle: angle
    int segment = 0;                // polyline: index of the nearest segment
    double supportRadius = 0;       // R at q
    Vec3 supportRadiusGradient{0};  // ∇R(p): non-zero only for the cone (R'(t) ∇t)
};

class Skeleton {
  public:
    virtual ~Skeleton() = default;

    virtual std::string TypeName() const = 0;
    // The closest skeleton point and the support radius there. ∇(r²) = 2 (p - q) for every
    // skeleton here (distance to a closed set, away from its medial axis).
    virtual SkeletonQuery Closest(const Vec3& p) const noexcept = 0;
    virtual double MinSupportRadius() const noexcept = 0;
    virtual double MaxSupportRadius() const noexcept = 0;
    // An upper bound of |∇R| (0 unless the radius varies).
    virtual double SupportRadiusSlope() const noexcept { return 0; }
    // A box containing the open support {p : r(p) < R(p)}.
    virtual Box SupportBox() const = 0;
    // Exact: does the closed segment [a, b] meet the open support {r < R}? (§4.2 cull.)
    virtual bool SegmentMeetsSupport(const Vec3& a, const Vec3& b) const noexcept = 0;

    // An interval containing the distances from the points of [a, b] to the skeleton. The
    // default uses the segment's ball; convex skeletons (point, line, cone) are exact: the
    // distance to a convex set is convex along a segment, so its maximum is at an end.
    virtual Interval DistanceRange(const Vec3& a, const Vec3& b) const noexcept;

    double Distance(const Vec3& p) const noexcept { return Closest(p).distance; }
    bool InSupport(const Vec3& p) const noexcept {
        const SkeletonQuery q = Closest(p);
        return q.distance < q.supportRadius;
    }
};

}  // namespace blobtex
