// A pinhole perspective camera from the scene's `camera` (vertical field of view).
#pragma once

#include "blobtex/math/ray.h"
#include "blobtex/scene/scene.h"

namespace blobtex {

class PinholeCamera {
  public:
    PinholeCamera(const Camera& camera, int width, int height);
    // The ray through image position (x, y) in pixels, (0, 0) the top-left corner.
    Ray Generate(double x, double y) const;

  private:
    Vec3 eye_, forward_, right_, up_;
    double tanHalfFov_, aspect_;
    int width_, height_;
};

}  // namespace blobtex
