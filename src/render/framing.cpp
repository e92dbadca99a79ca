#include "blobtex/render/framing.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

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
    const size_t nx = n[0] + 1, ny = n[1] + 1, nz = n[2] + 1;
    std::vector<uint8_t> inside(nx * ny * nz);
    const auto index = [&](size_t i, size_t j, size_t k) { return (k * ny + j) * nx + i; };
    // One slice of the grid at a time, in the compiled field's batches.
    std::vector<double> xyz(3 * nx * ny), values(nx * ny);
    for (size_t k = 0; k < nz; ++k) {
        for (size_t j = 0; j < ny; ++j)
            for (size_t i = 0; i < nx; ++i) {
                const Vec3 p = b.lo + h * Vec3(i, j, k);
                std::copy_n(&p.x, 3, &xyz[3 * (j * nx + i)]);
            }
        field.Values(xyz.data(), values.size(), values.data());
        for (size_t j = 0; j < ny; ++j)
            for (size_t i = 0; i < nx; ++i) {
                inside[index(i, j, k)] = values[j * nx + i] >= field.Iso();
                if (inside[index(i, j, k)]) out.box.Extend(b.lo + h * Vec3(i, j, k));
            }
    }
    const auto in = [&](size_t i, size_t j, size_t k) { return inside[index(i, j, k)] != 0; };
    for (size_t k = 0; k < nz; ++k)
        for (size_t j = 0; j < ny; ++j)
            for (size_t i = 0; i < nx; ++i) {
                if (!in(i, j, k)) continue;
                const bool edge = i == 0 || j == 0 || k == 0 || i + 1 == nx || j + 1 == ny ||
                                  k + 1 == nz || !in(i - 1, j, k) || !in(i + 1, j, k) ||
                                  !in(i, j - 1, k) || !in(i, j + 1, k) || !in(i, j, k - 1) ||
                                  !in(i, j, k + 1);
                if (edge) out.boundary.push_back(b.lo + h * Vec3(i, j, k));
            }
    if (!out.box.IsEmpty()) {  // grown by a step, but never past the supports
        out.box.lo = glm::max(out.box.lo - Vec3(h), b.lo);
        out.box.hi = glm::min(out.box.hi + Vec3(h), b.hi);
    }
    out.spacing = h;
    return out;
}

namespace {

// The view of FrameBounds, from just far enough that every point of `points`, grown by `grow`,
// projects inside the image less its margin.
Camera Frame(const Vec3& centre, const std::vector<Vec3>& points, double grow, const Camera& camera,
             int width, int height, double margin) {
    Camera out = camera;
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
    // A point at offset q from the centre projects inside when |q·right| ≤ tanH·(d − q·back)
    // and |q·up| ≤ tanV·(d − q·back), d the eye's distance from the centre: the least d.
    // Growing the point by g moves each of those terms by at most g.
    double d = 0, reach = 0;
    for (const Vec3& p : points) {
        const Vec3 q = p - centre;
        const double depth = glm::dot(q, back) + grow;
        d = std::max({d, depth + (std::abs(glm::dot(q, right)) + grow) / tanH,
                      depth + (std::abs(glm::dot(q, trueUp)) + grow) / tanV});
        reach = std::max(reach, glm::length(q) + grow);
    }
    d = std::max(d, 1e-6 + reach);  // and the eye outside what it frames
    out.target = centre;
    out.eye = centre + d * back;
    out.up = up;
    return out;
}

}  // namespace

Camera FrameBounds(const Box& bounds, const Camera& camera, int width, int height, double margin) {
    std::vector<Vec3> corners;
    for (int i = 0; i < 8; ++i) corners.push_back(bounds.Corner(i));
    return Frame(bounds.Center(), corners, 0, camera, width, height, margin);
}

Camera FrameSurface(const SurfaceBounds& surface, const Camera& camera, int width, int height,
                    double margin) {
    if (surface.boundary.empty()) return FrameBounds(surface.box, camera, width, height, margin);
    return Frame(surface.box.Center(), surface.boundary, surface.spacing, camera, width, height,
                 margin);
}

}  // namespace blobtex
