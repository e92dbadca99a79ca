#include "blobtex/attrib/mapping.h"

#include <cmath>

#include "blobtex/math/frame.h"
#include "blobtex/skeleton/circle.h"
#include "blobtex/skeleton/cone.h"
#include "blobtex/skeleton/line.h"
#include "blobtex/skeleton/point.h"
#include "blobtex/skeleton/polyline.h"

namespace blobtex {

namespace detail {

double WrapUnit(double x) noexcept {
    x -= std::floor(x);
    return x >= 1 ? 0 : x;
}

double AngleU(double x, double z) noexcept { return WrapUnit(std::atan2(z, x) / (2 * Pi)); }

Frame AxisFrame(const Vec3& axis, const Vec3& seam) {
    Frame f;
    f.y = glm::normalize(axis);
    f.x = SeamPerpendicular(f.y, seam);
    f.z = glm::cross(f.x, f.y);
    return f;
}

}  // namespace detail

namespace {

using detail::AngleU;
using detail::AxisFrame;
using detail::Frame;
using detail::WrapUnit;

class PointMapping final : public Parametrization {
  public:
    explicit PointMapping(const Vec3& c) : c_(c) {}
    Uv Map(const Vec3& p) const noexcept override {
        const Vec3 d = p - c_;
        const double len = glm::length(d);
        if (!(len > 0)) return {0, 0.5};
        return {AngleU(d.x, d.z), std::acos(std::clamp(-d.y / len, -1.0, 1.0)) / Pi};
    }

  private:
    Vec3 c_;
};

// Lines and cones: eqs. 4-6 with cap fractions d1, d2.
class CapsuleMapping final : public Parametrization {
  public:
    CapsuleMapping(const Vec3& from, const Vec3& to, const Vec3& seam, double d1, double d2)
        : from_(from),
          frame_(AxisFrame(to - from, seam)),
          l_(glm::length(to - from)),
          d1_(d1),
          d2_(d2) {}
    Uv Map(const Vec3& p) const noexcept override {
        const Vec3 w = p - from_;
        const double x = glm::dot(w, frame_.x), y = glm::dot(w, frame_.y),
                     z = glm::dot(w, frame_.z);
        return {AngleU(x, z), detail::CapsuleV(y, std::hypot(x, z), l_, d1_, d2_)};  // eq. 4
    }

  private:
    Vec3 from_;
    Frame frame_;
    double l_, d1_, d2_;
};

class CircleMapping final : public Parametrization {
  public:
    CircleMapping(const Vec3& c, const Vec3& normal, double a, const Vec3& seam)
        : c_(c), frame_(AxisFrame(normal, seam)), a_(a) {}
    Uv Map(const Vec3& p) const noexcept override {
        const Vec3 w = p - c_;
        const double x = glm::dot(w, frame_.x), y = glm::dot(w, frame_.y),
                     z = glm::dot(w, frame_.z);
        return {AngleU(x, z), WrapUnit(std::atan2(y, std::hypot(x, z) - a_) / (2 * Pi))};
    }

  private:
    Vec3 c_;
    Frame frame_;
    double a_;
};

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
        const double u = AngleU(glm::dot(d, x), glm::dot(d, z));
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

namespace detail {
double CapsuleV(double y, double rho, double l, double d1, double d2) noexcept {
    if (y < 0) {
        const double phi1 = std::atan2(rho, -y);  // 0 at the pole, π/2 at the rim
        return phi1 * d1 / (Pi / 2);
    }
    if (y > l) {
        const double phi2 = std::atan2(y - l, rho);  // 0 at the rim, π/2 at the pole
        return 1 - d2 + phi2 * d2 / (Pi / 2);
    }
    return d1 + (y / l) * (1 - d1 - d2);  // eq. 5 (d1 = d2) and eq. 6
}
}  // namespace detail

std::unique_ptr<Parametrization> MakeParametrization(const Primitive& prim, double iso) {
    const Skeleton& sk = prim.GetSkeleton();
    const MappingOptions& opt = prim.GetAttributes().mapping;
    // r: the lone primitive's surface radius where c·f(r; R) = T, or R itself.
    auto radius = [&](double R) {
        return opt.capRadius == CapRadius::Support ? R : prim.SurfaceDistance(iso, R);
    };
    if (const auto* p = dynamic_cast<const PointSkeleton*>(&sk))
        return std::make_unique<PointMapping>(p->Center());
    if (const auto* l = dynamic_cast<const LineSkeleton*>(&sk)) {
        // Paper note: eq. 5 prints d = (π/2 r)/(1 + π r); the meridian has length l + π r, so
        // d = (π/2 r)/(l + π r) makes v uniform in arc length (docs/maths.md).
        const double len = glm::length(l->To() - l->From()), r = radius(l->MaxSupportRadius());
        const double d = (Pi / 2 * r) / (len + Pi * r);
        return std::make_unique<CapsuleMapping>(l->From(), l->To(), opt.seam, d, d);
    }
    if (const auto* c = dynamic_cast<const ConeSkeleton*>(&sk)) {
        const double len = glm::length(c->To() - c->From());
        const double r1 = radius(c->RadiusFrom()), r2 = radius(c->RadiusTo());
        double d1 = (Pi / 2 * r1) / (len + Pi * r1), d2 = (Pi / 2 * r2) / (len + Pi * r2);  // eq. 6
        if (opt.coneArcLength) {
            const double meridian = len + Pi * (r1 + r2) / 2;
            d1 = (Pi / 2 * r1) / meridian;
            d2 = (Pi / 2 * r2) / meridian;
        }
        return std::make_unique<CapsuleMapping>(c->From(), c->To(), opt.seam, d1, d2);
    }
    if (const auto* c = dynamic_cast<const CircleSkeleton*>(&sk))
        return std::make_unique<CircleMapping>(c->Center(), c->Normal(), c->CircleRadius(),
                                               opt.seam);
    if (const auto* p = dynamic_cast<const PolylineSkeleton*>(&sk))
        return std::make_unique<PolylineMapping>(*p, opt.seam, radius(p->MaxSupportRadius()));
    return std::make_unique<PointMapping>(Vec3(0));
}

}  // namespace blobtex
