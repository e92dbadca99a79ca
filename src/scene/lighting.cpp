#include "blobtex/scene/lighting.h"

#include <algorithm>
#include <cmath>

namespace blobtex {

void EquirectangularUv(const Vec3& d, double& u, double& v) {
    u = 0.5 + std::atan2(d.x, -d.z) / (2 * Pi);
    v = std::acos(std::clamp(d.y, -1.0, 1.0)) / Pi;
}

Vec3 EquirectangularDirection(double u, double v) {
    const double phi = 2 * Pi * (u - 0.5), theta = Pi * v;
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

namespace {
// Bilinear, wrapping in u and clamping in v, between texel centres.
Vec3 LookUp(const Image& img, double u, double v) {
    const double x = u * img.width - 0.5, y = v * img.height - 0.5;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    Vec3 sum(0);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            const int xi = ((x0 + i) % img.width + img.width) % img.width;
            const int yj = std::clamp(y0 + j, 0, img.height - 1);
            const float* t = &img.rgb[3 * (static_cast<size_t>(yj) * img.width + xi)];
            sum += (i ? fx : 1 - fx) * (j ? fy : 1 - fy) * Vec3(t[0], t[1], t[2]);
        }
    return sum;
}
}  // namespace

Vec3 Sky::Radiance(const Vec3& d) const {
    if (image) {
        double u, v;
        EquirectangularUv(d, u, v);
        return LookUp(*image, u, v);
    }
    // Linear in elevation angle, so that the horizon band is as wide as it looks in photographs.
    const double elevation = std::asin(std::clamp(d.y, 0.0, 1.0)) / (0.5 * Pi);
    return horizon + elevation * (zenith - horizon);
}

}  // namespace blobtex
