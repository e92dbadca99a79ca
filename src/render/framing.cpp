#include "blobtex/render/framing.h"

#include <algorithm>
#include <cmath>

namespace blobtex {

SurfaceBounds FindSurfaceBounds(const CompiledField& field, int resolution) {
    SurfaceBounds out;
    const Box& b = field.Bounds();
    if (b.IsEmpty()) return out;
    const Vec3 extent = b.Extent();
    const double h = std::max({extent.x, extent.y, extent.z}) / resolution;
    if (!(h > 0)) return out;
    int n[3];
    for (int k = 0; k < 3; ++k) n[k] = std::max(1, static_cast<int>(std::ceil(extent[k] / h)));
    for (int k = 0; k <= n[2]; ++k)
        for (int j = 0; j <= n[1]; ++j)
            for (int i = 0; i <= n[0]; ++i) {
                const Vec3 p = b.lo + h * Vec3(i, j, k);
                if (field.Value(p) >= field.Iso()) out.box.Extend(p);
            }
    if (!out.box.IsEmpty()) {
        out.box.lo -= Vec3(h);
        out.box.hi += Vec3(h);
    }
    out.spacing = h;
    return out;
}

Camera FrameBounds(const Box& bounds, const Camera& camera, int width, int height, double margin) {
    Camera out = camera;
    const Vec3 centre = bounds.Center();
    const double azimuth = 30 * Pi / 180, elevation = 20 * Pi / 180;
    const Vec3 back(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                    std::cos(elevation) * std::cos(azimuth));  // from the target to the eye
    const Vec3 forward = -back;
    Vec3 up = glm::normalize(camera.up);
    if (glm::length(glm::cross(forward, up)) < 1e-3) up = Vec3(0, 0, -1);
    const Vec3 right = glm::normalize(glm::cross(forward, up));
    const Vec3 trueUp = glm::cross(right, forward);
    const double tanV = std::tan(0.5 * camera.fov * Pi / 180) * (1 - margin);
    const double tanH = tanV * static_cast<double>(width) / height;
    // A corner at offset q from the centre projects inside when |q·right| ≤ tanH·(d − q·back)
    // and |q·up| ≤ tanV·(d − q·back), d the eye's distance from the centre: the least d.
    double d = 0;
    for (int i = 0; i < 8; ++i) {
        const Vec3 q = bounds.Corner(i) - centre;
        const double depth = glm::dot(q, back);
        d = std::max({d, depth + std::abs(glm::dot(q, right)) / tanH,
                      depth + std::abs(glm::dot(q, trueUp)) / tanV});
    }
    d = std::max(d, 1e-6 + bounds.HalfDiagonal());  // and the eye outside the box
    out.target = centre;
    out.eye = centre + d * back;
    out.up = up;
    return out;
}

}  // namespace blobtex
