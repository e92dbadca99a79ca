// The skeleton interface: the geometric part of a primitive (where it is and how far its
// support reaches) and everything that depends on its type alone — its parametrization, the
// shapes that enclose or draw it, its capsule form. A primitive's field is f(r; R) with r the
// distance to the skeleton's closest point and R the support radius there (constant except for
// the cone). A new type is one class with its description (skeleton_type.h) and one line in
// src/skeleton/registry.cpp.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "blobtex/math/box.h"
#include "blobtex/math/interval.h"
#include "blobtex/skeleton/parametrization.h"
#include "blobtex/skeleton/skeleton_type.h"

namespace blobtex {

struct SkeletonQuery {
    Vec3 closest{0};                // q: the skeleton point nearest to the query point
    double distance = 0;            // r = |p - q|
    double param = 0;               // line/cone: t in [0, 1]; polyline: arc length; circle: angle
    int segment = 0;                // polyline: index of the nearest segment
    double supportRadius = 0;       // R at q
    Vec3 supportRadiusGradient{0};  // ∇R(p): non-zero only for the cone (R'(t) ∇t)
};

// A segment (or, with from == to, a point) with one support radius: the skeletons whose field
// the compiled field evaluates inline and POV-Ray's blob has components for.
struct CapsuleForm {
    Vec3 from{0}, to{0};
    double radius = 0;
    bool IsPoint() const { return from == to; }
};

// A circle of radius `circleRadius` about `center` in the plane of unit `normal`, with one
// support radius: the skeleton whose field the ray tracer bounds by polynomials along rays.
struct RingForm {
    Vec3 center{0}, normal{0, 1, 0};
    Vec3 seam{1, 0, 0};  // unit, in the plane: the closest point of an axis point is along it
    double circleRadius = 0, radius = 0;
};

// A simple shape around the whole support, for Zonenschein's per-primitive auxiliary
// surface: a sphere, or a cylinder (caps included) along an axis.
struct EnclosingShape {
    bool sphere = true;
    Vec3 center{0};             // sphere
    Vec3 from{0}, to{0, 1, 0};  // cylinder axis
    double radius = 0;
};

// The radial projection of p onto the primitive's L = 0 surface dist = R: the point where the
// ray from p's closest skeleton point q through p meets it (p itself when p is on the
// skeleton). Every parametrization maps p and its projection alike.
inline Vec3 OntoSupportBoundary(const SkeletonQuery& q, const Vec3& p) {
    return q.distance > 0 ? q.closest + (q.supportRadius / q.distance) * (p - q.closest) : p;
}

class Skeleton {
  public:
    virtual ~Skeleton() = default;

    virtual const SkeletonType& Type() const = 0;
    const std::string& TypeName() const { return Type().name; }
    // The closest skeleton point and the support radius there. ∇(r²) = 2 (p - q) for every
    // skeleton here (distance to a closed set, away from its medial axis).
    virtual SkeletonQuery Closest(const Vec3& p) const noexcept = 0;
    // Closest without `param` and `segment` (left 0): what a field value or gradient needs. A
    // skeleton whose parameter costs more than its point (the circle's angle) overrides it.
    virtual SkeletonQuery Nearest(const Vec3& p) const noexcept { return Closest(p); }
    virtual double MinSupportRadius() const noexcept = 0;
    virtual double MaxSupportRadius() const noexcept = 0;
    // An upper bound of |∇R| (0 unless the radius varies).
    virtual double SupportRadiusSlope() const noexcept { return 0; }
    // The support radii R(p) of the points within `margin` of the segment [a, b] (a = b: of a
    // ball), and a bound of |∇R| there: the whole range and SupportRadiusSlope() unless the
    // radius varies. A cone's field is as steep as its thinnest end only near that end; bounds
    // over regions far from it use the radii there.
    struct SupportRadii {
        Interval range;
        double slope = 0;
    };
    virtual SupportRadii SupportRadiiNear(const Vec3& a, const Vec3& b,
                                          double margin) const noexcept {
        (void)a, (void)b, (void)margin;
        return {{MinSupportRadius(), MaxSupportRadius()}, SupportRadiusSlope()};
    }
    // A box containing the open support {p : r(p) < R(p)}.
    virtual Box SupportBox() const = 0;
    // Exact: does the closed segment [a, b] meet the open support {r < R}? (§4.2 cull.)
    virtual bool SegmentMeetsSupport(const Vec3& a, const Vec3& b) const noexcept = 0;

    // An interval containing the distances from the points of [a, b] to the skeleton. The
    // default uses the segment's ball; convex skeletons (point, line, cone) are exact: the
    // distance to a convex set is convex along a segment, so its maximum is at an end.
    virtual Interval DistanceRange(const Vec3& a, const Vec3& b) const noexcept;

    // The texture coordinates of the type (eqs. 4-6 and their kin), in the skeleton's space.
    virtual std::unique_ptr<Parametrization> MakeParametrization(
        const ParametrizationInputs& inputs) const = 0;
    // Zonenschein (b)'s tight auxiliary surface (docs/maths.md, baselines).
    virtual EnclosingShape Enclosure() const = 0;
    // A polyline that draws the skeleton (one vertex: a dot), for plots.
    virtual std::vector<Vec3> Outline() const = 0;
    // The capsule this skeleton is, if it is one (points and lines).
    virtual std::optional<CapsuleForm> Capsule() const { return std::nullopt; }
    // The capsules whose least distance is this skeleton's, when it is a union of several (a
    // poly-line's segments); empty otherwise. Its field is then the largest of theirs.
    virtual std::vector<CapsuleForm> CapsulePieces() const { return {}; }
    // The ring this skeleton is, if it is one (circles).
    virtual std::optional<RingForm> Ring() const { return std::nullopt; }

    double Distance(const Vec3& p) const noexcept { return Closest(p).distance; }
    bool InSupport(const Vec3& p) const noexcept {
        const SkeletonQuery q = Closest(p);
        return q.distance < q.supportRadius;
    }
};

}  // namespace blobtex
