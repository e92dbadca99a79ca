#include "blobtex/skeleton/polyline.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "blobtex/math/frame.h"
#include "blobtex/skeleton/segment_geometry.h"

namespace blobtex {

namespace {
// Below this many segments a scan is as fast as the BVH.
constexpr size_t MinSegmentsForBvh = 8;
std::atomic<uint64_t> nextId{1};
}  // namespace

PolylineSkeleton::PolylineSkeleton(std::vector<Vec3> vertices, double radius)
    : vertices_(std::move(vertices)), radius_(radius), id_(nextId.fetch_add(1)) {
    arcLength_.push_back(0);
    for (size_t i = 1; i < vertices_.size(); ++i)
        arcLength_.push_back(arcLength_.back() + glm::length(vertices_[i] - vertices_[i - 1]));
    if (vertices_.size() > MinSegmentsForBvh) {
        std::vector<Box> boxes(vertices_.size() - 1);
        for (size_t i = 0; i < boxes.size(); ++i) {
            boxes[i].Extend(vertices_[i]);
            boxes[i].Extend(vertices_[i + 1]);
        }
        segments_ = Bvh(boxes);
    }
}

double PolylineSkeleton::SegmentDistanceSq(const Vec3& p, size_t i, double* t) const noexcept {
    const Vec3& a = vertices_[i];
    const Vec3& b = vertices_[i + 1];
    *t = detail::ClosestSegmentParameter(p, a, b);
    return LengthSquared(p - (a + *t * (b - a)));
}

SkeletonQuery PolylineSkeleton::Closest(const Vec3& p) const noexcept {
    // A thread's consecutive queries of one poly-line are usually close, often the same point
    // (an eq.-7 path asks for a step's end in its direction, its event, its next aim and its
    // support crossings). So each thread remembers its last query, and the same point gets the
    // same answer back. It also keeps the segments that can be nearest anywhere within `reach`
    // of a centre q: every i with d_i(q) <= d_j(q) + 2 reach, j nearest to q. For |p - q| <= reach
    // any other segment has d_i(p) >= d_i(q) - reach > d_j(q) + reach >= d_j(p), so scanning the
    // list is exact, ties included; and of the list only those with d_i(q) <= d_j(q) + 2|p - q|
    // need a look (the others are farther from p than j by the same argument), which for the
    // short steps of a path is a few. Elsewhere the BVH is searched, bounded by the distance to
    // the last nearest segment, and the list rebuilt around p. Of equally near segments the
    // lowest-numbered wins on every path (as in Bvh::Nearest): the answer never depends on the
    // memo.
    constexpr size_t MaxCandidates = 32;
    thread_local struct {
        uint64_t owner = 0;
        Vec3 point{std::numeric_limits<double>::quiet_NaN()};
        SkeletonQuery answer;
        Vec3 center{std::numeric_limits<double>::quiet_NaN()};
        uint32_t candidates[MaxCandidates];
        double candidateDistance[MaxCandidates];  // d_i(q), rounded up
        double nearestDistance = 0;               // d_j(q)
        size_t count = 0;                         // 0: no list
    } last;
    if (last.owner == id_ && last.point == p) return last.answer;
    const double reach = 0.5 * radius_;
    const bool mine = last.owner == id_;
    const bool inReach = mine && LengthSquared(p - last.center) <= reach * reach;
    size_t nearest = 0;
    double bestSq = std::numeric_limits<double>::infinity(), t = 0;
    bool known = false;  // bestSq and bestT are the nearest's (the scan of the list found them)
    double bestT = 0;
    if (segments_.Bounds().IsEmpty()) {
        for (size_t i = 0; i + 1 < vertices_.size(); ++i) {
            const double dSq = SegmentDistanceSq(p, i, &t);
            if (dSq < bestSq) bestSq = dSq, nearest = i;
        }
        last.count = 0;
        last.center = Vec3(std::numeric_limits<double>::quiet_NaN());
    } else if (inReach && last.count > 0) {
        const double within =
            (last.nearestDistance + 2 * std::sqrt(LengthSquared(p - last.center))) * (1 + 1e-9) +
            1e-12 * radius_;
        for (size_t k = 0; k < last.count; ++k) {  // candidates are in increasing order
            if (last.candidateDistance[k] > within) continue;
            const double dSq = SegmentDistanceSq(p, last.candidates[k], &t);
            if (dSq < bestSq) bestSq = dSq, nearest = last.candidates[k], bestT = t;
        }
        known = std::isfinite(bestSq);
    } else {
        if (mine)
            bestSq =
                SegmentDistanceSq(p, static_cast<size_t>(last.answer.segment), &t) * (1 + 1e-9) +
                1e-300;
        nearest = segments_
                      .Nearest(
                          p, [&](uint32_t i) { return SegmentDistanceSq(p, i, &t); }, bestSq)
                      .first;
        if (nearest == Bvh::NoItem) nearest = 0;  // only for a query point with a NaN
        if (!inReach) {
            // The list around p: segments whose boxes come within d_j(p) + 2 reach (with a
            // margin for rounding), kept if they do themselves; none where there are too many
            // for a scan to pay (then the BVH answers until a query leaves this reach).
            thread_local std::vector<uint32_t> near;
            near.clear();
            const double nearestDistance = std::sqrt(SegmentDistanceSq(p, nearest, &t));
            const double within = nearestDistance + 2 * reach * (1 + 1e-9) + 1e-12 * radius_;
            Box around;
            around.Extend(p);
            if (std::isfinite(within)) segments_.Overlapping(around.Expanded(within), near);
            std::sort(near.begin(), near.end());
            last.count = 0;
            for (uint32_t i : near) {
                const double dSq = SegmentDistanceSq(p, i, &t);
                if (dSq > within * within) continue;
                if (last.count == MaxCandidates) {
                    last.count = 0;
                    break;
                }
                last.candidateDistance[last.count] = std::sqrt(dSq) * (1 + 1e-12);
                last.candidates[last.count++] = i;
            }
            last.center = p;
            last.nearestDistance = nearestDistance;
        }
    }
    // The nearest segment again (unless the scan just measured it): its parameter, exactly as
    // the scan would give it.
    double dSq = bestSq;
    if (known)
        t = bestT;
    else
        dSq = SegmentDistanceSq(p, nearest, &t);
    SkeletonQuery best;
    best.closest = vertices_[nearest] + t * (vertices_[nearest + 1] - vertices_[nearest]);
    best.segment = static_cast<int>(nearest);
    best.param = arcLength_[nearest] + t * (arcLength_[nearest + 1] - arcLength_[nearest]);
    best.distance = std::sqrt(dSq);
    best.supportRadius = radius_;
    last.owner = id_;
    last.point = p;
    last.answer = best;
    return best;
}

std::vector<CapsuleForm> PolylineSkeleton::CapsulePieces() const {
    std::vector<CapsuleForm> pieces;
    pieces.reserve(vertices_.size() - 1);
    for (size_t i = 0; i + 1 < vertices_.size(); ++i)
        pieces.push_back({vertices_[i], vertices_[i + 1], radius_});
    return pieces;
}

Box PolylineSkeleton::SupportBox() const {
    Box b;
    for (const Vec3& v : vertices_) b.Extend(v);
    return b.Expanded(radius_);
}

bool PolylineSkeleton::SegmentMeetsSupport(const Vec3& a, const Vec3& b) const noexcept {
    const auto meets = [&](size_t i) {
        return detail::SegmentMeetsSegmentSupport(a, b, vertices_[i], vertices_[i + 1], radius_,
                                                  radius_);
    };
    if (!segments_.Bounds().IsEmpty()) {
        Box ab;
        ab.Extend(a);
        ab.Extend(b);
        return segments_.AnyOverlapping(ab.Expanded(radius_), meets);
    }
    for (size_t i = 0; i + 1 < vertices_.size(); ++i)
        if (meets(i)) return true;
    return false;
}

// Along [a, b] the distance is min_i d_i with each d_i convex: it is at least the least
// segment-to-segment distance, and at most max(d_j(a), d_j(b)) for any one segment j: the one
// nearest to [a, b] is taken.
Interval PolylineSkeleton::DistanceRange(const Vec3& a, const Vec3& b) const noexcept {
    const auto segmentDistance = [&](size_t i) {
        return detail::SegmentSegmentDistance(a, b, vertices_[i], vertices_[i + 1]);
    };
    const auto upper = [&](size_t i) {
        double t;
        return std::sqrt(std::max(SegmentDistanceSq(a, i, &t), SegmentDistanceSq(b, i, &t)));
    };
    if (segments_.Bounds().IsEmpty()) {
        double lo = std::numeric_limits<double>::infinity(), hi = lo;
        for (size_t i = 0; i + 1 < vertices_.size(); ++i) {
            lo = std::min(lo, segmentDistance(i));
            hi = std::min(hi, upper(i));
        }
        return {lo, hi};
    }
    Box ab;
    ab.Extend(a);
    ab.Extend(b);
    double lo = std::numeric_limits<double>::infinity();  // the least distance met, unsquared
    const uint32_t nearest =
        segments_
            .Nearest([&](const Box& box) { return Bvh::BoxDistanceSq(box, ab); },
                     [&](uint32_t i) {
                         const double d = segmentDistance(i);
                         lo = std::min(lo, d);
                         return d * d;
                     },
                     std::numeric_limits<double>::infinity())
            .first;
    const double hi = upper(nearest);
    return {lo, hi};
}

const SkeletonType& PolylineSkeleton::Description() {
    static const SkeletonType type{
        .name = "polyline",
        .summary = "segments through the points; distance is the minimum over segments",
        .keys = {{"points", KeyKind::Points, true, "the vertices (consecutive ones distinct)", ""},
                 {"radius", KeyKind::Positive, true, "the support radius R", ""}},
        .build = [](const TypeArgs& a) -> std::unique_ptr<Skeleton> {
            const std::vector<Vec3>& v = a.Points("points");
            for (size_t i = 1; i < v.size(); ++i)
                if (!(glm::length(v[i] - v[i - 1]) > 1e-9))
                    a.Fail("points", "degenerate polyline: consecutive points must differ", i);
            return std::make_unique<PolylineSkeleton>(v, a.Number("radius"));
        }};
    return type;
}

namespace {

// Rotates v about the unit axis by angle (Rodrigues).
Vec3 Rotate(const Vec3& v, const Vec3& axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return c * v + s * glm::cross(axis, v) + (1 - c) * glm::dot(axis, v) * axis;
}

class PolylineMapping final : public Parametrization {
  public:
    PolylineMapping(const PolylineSkeleton& skel, const Vec3& seam, double r) : skel_(skel) {
        const auto& p = skel.Vertices();
        for (size_t i = 0; i + 1 < p.size(); ++i)
            tangents_.push_back(glm::normalize(p[i + 1] - p[i]));
        // Parallel transport: each segment's x is the previous one rotated by the minimal
        // rotation taking the previous tangent to this one.
        xs_.push_back(SeamPerpendicular(tangents_[0], seam));
        for (size_t i = 1; i < tangents_.size(); ++i) {
            const Vec3 b = glm::cross(tangents_[i - 1], tangents_[i]);
            const double sinA = glm::length(b), cosA = glm::dot(tangents_[i - 1], tangents_[i]);
            Vec3 x = xs_.back();
            if (sinA > 1e-12) x = Rotate(x, b / sinA, std::atan2(sinA, cosA));
            xs_.push_back(glm::normalize(x - glm::dot(x, tangents_[i]) * tangents_[i]));
        }
        const double L = skel.Length();
        d_ = (Pi / 2 * r) / (L + Pi * r);  // eq. 5 with the corrected d, over the whole length
    }

    Uv Map(const Vec3& p) const noexcept override {
        const SkeletonQuery q = skel_.Closest(p);
        const auto& verts = skel_.Vertices();
        const size_t i = static_cast<size_t>(q.segment);
        const Vec3 d = p - q.closest;
        const double L = skel_.Length();
        Vec3 t = tangents_[i], x = xs_[i];
        const double along = glm::dot(p - verts[i], t);
        const double segLen = glm::length(verts[i + 1] - verts[i]);
        // In the wedge beyond an interior joint both neighbours' closest point is the vertex:
        // turn the frame from one segment's towards the next until d is perpendicular to the
        // tangent, so u agrees with each neighbour on the wedge's faces.
        if (along > segLen && i + 1 < tangents_.size()) {
            const Vec3 b = glm::cross(tangents_[i], tangents_[i + 1]);
            const double sinA = glm::length(b);
            if (sinA > 1e-12) {
                const Vec3 axis = b / sinA;
                const double alpha = std::atan2(sinA, glm::dot(tangents_[i], tangents_[i + 1]));
                // t(λ) = rotation of t_i by λα; d·t(λ) = A cos(λα) + B sin(λα) vanishes at λ*.
                const Vec3 n = glm::cross(axis, tangents_[i]);
                const double A = glm::dot(d, tangents_[i]), B = glm::dot(d, n);
                double angle = std::atan2(A, -B);  // A cos θ + B sin θ = 0
                if (angle < 0) angle += Pi;
                angle = std::clamp(angle, 0.0, alpha);
                t = Rotate(tangents_[i], axis, angle);
                x = Rotate(xs_[i], axis, angle);
            }
        }
        const Vec3 z = glm::cross(x, t);
        const double u = detail::AngleU(glm::dot(d, x), glm::dot(d, z));
        // v: eq.-5 caps at the two ends, arc length in between.
        const double rho = glm::length(d - glm::dot(d, t) * t);
        double v;
        if (i == 0 && glm::dot(p - verts[0], tangents_[0]) < 0) {
            v = detail::CapsuleV(glm::dot(p - verts[0], tangents_[0]), rho, L, d_, d_);
        } else if (i + 1 == tangents_.size() && along > segLen) {
            v = detail::CapsuleV(L + (along - segLen), rho, L, d_, d_);
        } else {
            v = d_ + (q.param / L) * (1 - 2 * d_);
        }
        return {u, v};
    }

  private:
    const PolylineSkeleton& skel_;
    std::vector<Vec3> tangents_, xs_;
    double d_ = 0;
};

}  // namespace

std::unique_ptr<Parametrization> PolylineSkeleton::MakeParametrization(
    const ParametrizationInputs& in) const {
    return std::make_unique<PolylineMapping>(*this, in.seam, in.capRadius(radius_));
}

// A cylinder along first → last vertex enclosing every vertex's support.
EnclosingShape PolylineSkeleton::Enclosure() const {
    const Vec3 y = glm::normalize(vertices_.back() - vertices_.front());
    double lo = 0, hi = 0, radius = 0;
    for (const Vec3& p : vertices_) {
        const double h = glm::dot(p - vertices_.front(), y);
        lo = std::min(lo, h);
        hi = std::max(hi, h);
        radius = std::max(radius, glm::length((p - vertices_.front()) - h * y));
    }
    return {.sphere = false,
            .from = vertices_.front() + (lo - radius_) * y,
            .to = vertices_.front() + (hi + radius_) * y,
            .radius = radius + radius_};
}

std::vector<Vec3> PolylineSkeleton::Outline() const { return vertices_; }

}  // namespace blobtex
