#include "blobtex/skeleton/polyline.h"

#include <cmath>
#include <limits>

#include "blobtex/skeleton/segment_geometry.h"

namespace blobtex {

PolylineSkeleton::PolylineSkeleton(std::vector<Vec3> vertices, double radius)
    : vertices_(std::move(vertices)), radius_(radius) {
    arcLength_.push_back(0);
    for (size_t i = 1; i < vertices_.size(); ++i)
        arcLength_.push_back(arcLength_.back() + glm::length(vertices_[i] - vertices_[i - 1]));
}

SkeletonQuery PolylineSkeleton::Closest(const Vec3& p) const noexcept {
    SkeletonQuery best;
    double bestSq = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i + 1 < vertices_.size(); ++i) {
        const Vec3& a = vertices_[i];
        const Vec3& b = vertices_[i + 1];
        const double t = detail::ClosestSegmentParameter(p, a, b);
        const Vec3 q = a + t * (b - a);
        const double dSq = LengthSquared(p - q);
        if (dSq < bestSq) {
            bestSq = dSq;
            best.closest = q;
            best.segment = static_cast<int>(i);
            best.param = arcLength_[i] + t * (arcLength_[i + 1] - arcLength_[i]);
        }
    }
    best.distance = std::sqrt(bestSq);
    best.supportRadius = radius_;
    return best;
}

Box PolylineSkeleton::SupportBox() const {
    Box b;
    for (const Vec3& v : vertices_) b.Extend(v);
    return b.Expanded(radius_);
}

bool PolylineSkeleton::SegmentMeetsSupport(const Vec3& a, const Vec3& b) const noexcept {
    for (size_t i = 0; i + 1 < vertices_.size(); ++i)
        if (detail::SegmentMeetsSegmentSupport(a, b, vertices_[i], vertices_[i + 1], radius_,
                                               radius_))
            return true;
    return false;
}

}  // namespace blobtex
