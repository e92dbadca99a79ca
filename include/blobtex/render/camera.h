// A pinhole perspective camera from the scene's `camera` (vertical field of view).
#pragma once

#include <optional>

#include "blobtex/math/ray.h"
#include "blobtex/scene/scene.h"

namespace blobtex {

class PinholeCamera {
  public:
    PinholeCamera(const Camera& camera, int width, int height);
    // The ray through image position (x, y) in pixels, (0, 0) the top-left corner.
    Ray Generate(double x, double y) const;
    // The image position (pixels) that p projects to, or nothing for a point behind the eye.
    std::optional<Vec2> Project(const Vec3& p) const;

  private:
    Vec3 eye_, forward_, right_, up_;
    double tanHalfFov_, aspect_;
    int width_, height_;
};

}  // namespace blobtex
