#include "blobtex/scene/lighting.h"

#include <algorithm>
#include <cmath>

#include "blobtex/attrib/texture.h"

namespace blobtex {

void EquirectangularUv(const Vec3& d, double& u, double& v) {
    u = 0.5 + std::atan2(d.x, -d.z) / (2 * Pi);
    v = std::acos(std::clamp(d.y, -1.0, 1.0)) / Pi;
}

Vec3 EquirectangularDirection(double u, double v) {
    const double phi = 2 * Pi * (u - 0.5), theta = Pi * v;
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

Vec3 Sky::Radiance(const Vec3& d) const {
    if (image) {
        double u, v;
        EquirectangularUv(d, u, v);
        return SampleImage(*image, u, v);
    }
    // Linear in elevation angle, so that the horizon band is as wide as it looks in photographs.
    const double elevation = std::asin(std::clamp(d.y, 0.0, 1.0)) / (0.5 * Pi);
    return horizon + elevation * (zenith - horizon);
}

}  // namespace blobtex
