#include "blobtex/skeleton/parametrization.h"

#include <algorithm>
#include <cmath>

#include "blobtex/math/frame.h"
#include "blobtex/math/trig.h"

namespace blobtex::detail {

double WrapUnit(double x) noexcept {
    x -= std::floor(x);
    return x >= 1 ? 0 : x;
}

// The library's atan2 and acos were a third of a closed-form mapping; math/trig.h's Atan2
// agrees with them to a few units in the last place.
double AngleU(double x, double z) noexcept { return WrapUnit(Atan2(z, x) / (2 * Pi)); }

Frame AxisFrame(const Vec3& axis, const Vec3& seam) {
    Frame f;
    f.y = glm::normalize(axis);
    f.x = SeamPerpendicular(f.y, seam);
    f.z = glm::cross(f.x, f.y);
    return f;
}

double CapsuleV(double y, double rho, double l, double d1, double d2) noexcept {
    if (y < 0) {
        const double phi1 = Atan2(rho, -y);  // 0 at the pole, π/2 at the rim
        return phi1 * d1 / (Pi / 2);
    }
    if (y > l) {
        const double phi2 = Atan2(y - l, rho);  // 0 at the rim, π/2 at the pole
        return 1 - d2 + phi2 * d2 / (Pi / 2);
    }
    return d1 + (y / l) * (1 - d1 - d2);  // eq. 5 (d1 = d2) and eq. 6
}

double CapFraction(double r, double meridian) noexcept { return (Pi / 2 * r) / meridian; }

Uv SphericalUv(const Vec3& d) noexcept {
    const double len = glm::length(d);
    if (!(len > 0)) return {0, 0.5};
    return {AngleU(d.x, d.z), Atan2(Norm2(d.x, d.z), -d.y) / Pi};  // acos(-y/|d|)/π
}

namespace {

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
        return {AngleU(x, z), CapsuleV(y, Norm2(x, z), l_, d1_, d2_)};  // eq. 4
    }

  private:
    Vec3 from_;
    Frame frame_;
    double l_, d1_, d2_;
};

}  // namespace

std::unique_ptr<Parametrization> MakeCapsuleMapping(const Vec3& from, const Vec3& to,
                                                    const Vec3& seam, double d1, double d2) {
    return std::make_unique<CapsuleMapping>(from, to, seam, d1, d2);
}

}  // namespace blobtex::detail
