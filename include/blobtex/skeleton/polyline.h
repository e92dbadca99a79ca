// A poly-line skeleton (§4.1.4): n segments through n + 1 vertices, one support radius R.
// Its distance is the minimum over its segments (the paper's appendix is missing; a minimum,
// unlike a sum of segment fields, has no bulge at the joints). Closest().param is the arc
// length of the closest point from the first vertex; .segment its segment. Long poly-lines
// keep a BVH over their segments, so a query costs the segments near the point, not all.
#pragma once

#include <cstdint>
#include <vector>

#include "blobtex/math/bvh.h"
#include "blobtex/skeleton/skeleton.h"

namespace blobtex {

class PolylineSkeleton final : public Skeleton {
  public:
    // Precondition: at least two vertices, no zero-length segment.
    PolylineSkeleton(std::vector<Vec3> vertices, double radius);

    static const SkeletonType& Description();
    const SkeletonType& Type() const override { return Description(); }
    SkeletonQuery Closest(const Vec3& p) const noexcept override;
    double MinSupportRadius() const noexcept override { return radius_; }
    double MaxSupportRadius() const noexcept override { return radius_; }
    Box SupportBox() const override;
    bool SegmentMeetsSupport(const Vec3& a, const Vec3& b) const noexcept override;
    Interval DistanceRange(const Vec3& a, const Vec3& b) const noexcept override;
    std::unique_ptr<Parametrization> MakeParametrization(
        const ParametrizationInputs& inputs) const override;
    EnclosingShape Enclosure() const override;
    std::vector<Vec3> Outline() const override;
    std::vector<CapsuleForm> CapsulePieces() const override;

    const std::vector<Vec3>& Vertices() const { return vertices_; }
    double Length() const { return arcLength_.back(); }

  private:
    // The squared distance from p to segment i, and the parameter of its closest point.
    double SegmentDistanceSq(const Vec3& p, size_t i, double* t) const noexcept;

    std::vector<Vec3> vertices_;
    std::vector<double> arcLength_;  // at each vertex
    double radius_;
    Bvh segments_;  // over the segments' boxes; empty for short poly-lines
    // Unique per constructed poly-line (copies share it, and their answers): what a thread's
    // memo of its last query is keyed by, never an address that a later poly-line may reuse.
    uint64_t id_;
};

}  // namespace blobtex
