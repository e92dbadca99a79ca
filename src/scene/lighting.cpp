#include "blobtex/scene/lighting.h"

#include <algorithm>
#include <cmath>

namespace blobtex {

Vec3 Sky::Radiance(const Vec3& d) const {
    // Linear in elevation angle, so that the horizon band is as wide as it looks in photographs.
    const double elevation = std::asin(std::clamp(d.y, 0.0, 1.0)) / (0.5 * Pi);
    return horizon + elevation * (zenith - horizon);
}

}  // namespace blobtex
