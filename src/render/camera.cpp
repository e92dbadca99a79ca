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

std::optional<Vec2> PinholeCamera::Project(const Vec3& p) const {
    const Vec3 d = p - eye_;
    const double depth = glm::dot(d, forward_);
    if (!(depth > 0)) return std::nullopt;
    const double sx = glm::dot(d, right_) / depth, sy = glm::dot(d, up_) / depth;
    return Vec2((sx / (tanHalfFov_ * aspect_) + 1) * 0.5 * width_,
                (1 - sy / tanHalfFov_) * 0.5 * height_);
}

}  // namespace blobtex
