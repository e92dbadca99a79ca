#include "blobtex/render/camera.h"

#include <cmath>

namespace blobtex {

PinholeCamera::PinholeCamera(const Camera& camera, int width, int height)
    : eye_(camera.eye),
      tanHalfFov_(std::tan(0.5 * camera.fov * Pi / 180)),
      aspect_(static_cast<double>(width) / height),
      width_(width),
      height_(height) {
    forward_ = glm::normalize(camera.target - camera.eye);
    right_ = glm::normalize(glm::cross(forward_, camera.up));
    up_ = glm::cross(right_, forward_);
}

Ray PinholeCamera::Generate(double x, double y) const {
    const double sx = (2 * x / width_ - 1) * tanHalfFov_ * aspect_;
    const double sy = (1 - 2 * y / height_) * tanHalfFov_;
    return {eye_, glm::normalize(forward_ + sx * right_ + sy * up_)};
}

}  // namespace blobtex
