#include "blobtex/attrib/auxiliary_surface.h"

#include <algorithm>
#include <cmath>

#include "blobtex/blobtree/compiled_field.h"

namespace blobtex {

namespace {

// The cylinder's local coordinates: axial h (0 at `from`), the offset perpendicular to the
// axis, and the axis length.
struct CylinderCoordinates {
    double h, length;
    Vec3 radial;
};
CylinderCoordinates Local(const AuxiliarySurface& g, const Vec3& p) {
    const Vec3 axis = g.to - g.from;
    const double length = glm::length(axis);
    const Vec3 y = axis / length;
    const double h = glm::dot(p - g.from, y);
    return {h, length, (p - g.from) - h * y};
}

// The principal axis of a point cloud: the dominant eigenvector of its covariance, by power
// iteration from the longest box axis (which it returns when the points do not decide).
Vec3 PrincipalAxis(const std::vector<Vec3>& points, const Vec3& start) {
    Vec3 mean(0);
    for (const Vec3& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    Mat3 cov(0.0);
    for (const Vec3& p : points) cov += glm::outerProduct(p - mean, p - mean);
    Vec3 v = start;
    for (int i = 0; i < 100; ++i) {
        const Vec3 next = cov * v;
        const double len = glm::length(next);
        if (!(len > 1e-300)) return start;
        v = next / len;
    }
    return v;
}

}  // namespace

AuxiliarySurface AuxiliarySurface::Cylinder(const Vec3& from, const Vec3& to, double radius,
                                            const Vec3& seam) {
    AuxiliarySurface g;
    g.kind = Kind::Cylinder;
    g.from = from;
    g.to = to;
    g.radius = radius;
    g.seam = seam;
    return g;
}

AuxiliarySurface AuxiliarySurface::Sphere(const Vec3& center, double radius) {
    AuxiliarySurface g;
    g.kind = Kind::Sphere;
    g.center = center;
    g.radius = radius;
    return g;
}

double AuxiliarySurface::Event(const Vec3& p) const noexcept {
    if (kind == Kind::Sphere) return glm::length(p - center) - radius;
    const CylinderCoordinates c = Local(*this, p);
    return std::max({glm::length(c.radial) - radius, -c.h, c.h - c.length});
}

Vec3 AuxiliarySurface::Outward(const Vec3& p) const noexcept {
    if (kind == Kind::Sphere) {
        const Vec3 d = p - center;
        const double len = glm::length(d);
        return len > 0 ? d / len : Vec3(0);
    }
    const CylinderCoordinates c = Local(*this, p);
    const Vec3 y = (to - from) / c.length;
    const double rho = glm::length(c.radial);
    const double side = rho - radius, bottom = -c.h, top = c.h - c.length;
    if (bottom > side && bottom >= top) return -y;
    if (top > side) return y;
    return rho > 0 ? c.radial / rho : Vec3(0);
}

Uv AuxiliarySurface::Map(const Vec3& p) const noexcept {
    if (kind == Kind::Sphere) return detail::SphericalUv(p - center);
    const detail::Frame f = detail::AxisFrame(to - from, seam);
    const Vec3 w = p - from;
    return {detail::AngleU(glm::dot(w, f.x), glm::dot(w, f.z)),
            std::clamp(glm::dot(w, f.y) / glm::length(to - from), 0.0, 1.0)};
}

double AuxiliarySurface::Reach() const noexcept {
    if (kind == Kind::Sphere) return 2 * radius;
    return 2 * radius + glm::length(to - from);
}

AuxiliarySurface FitAuxiliaryCylinder(const Node& model, const CompiledField& field) {
    const Box box = model.SupportBox();
    const Vec3 extent = box.Extent();
    const Vec3 longest = extent.x >= extent.y && extent.x >= extent.z ? Vec3(1, 0, 0)
                         : extent.y >= extent.z                       ? Vec3(0, 1, 0)
                                                                      : Vec3(0, 0, 1);
    // Grid samples: those inside the surface give the axis, those where the field is non-zero
    // (the support) the cylinder's extent, padded by half a cell's diagonal. Evaluated in one
    // batch: a model with many regions fits a cylinder for each.
    constexpr int Grid = 24;
    std::vector<double> xyz;
    xyz.reserve(3 * Grid * Grid * Grid);
    for (int i = 0; i < Grid; ++i)
        for (int j = 0; j < Grid; ++j)
            for (int k = 0; k < Grid; ++k) {
                const Vec3 p = box.lo + extent * (Vec3(i, j, k) + Vec3(0.5)) / double(Grid);
                xyz.insert(xyz.end(), {p.x, p.y, p.z});
            }
    std::vector<double> values(xyz.size() / 3);
    field.Values(xyz.data(), values.size(), values.data());
    std::vector<Vec3> inside, support;
    for (size_t n = 0; n < values.size(); ++n) {
        const Vec3 p(xyz[3 * n], xyz[3 * n + 1], xyz[3 * n + 2]);
        if (values[n] > field.Iso()) inside.push_back(p);
        if (values[n] != 0) support.push_back(p);
    }
    if (support.empty()) support = {box.lo, box.hi};
    const Vec3 axis = inside.size() >= 2 ? PrincipalAxis(inside, longest) : longest;
    Vec3 centre(0);
    for (const Vec3& p : support) centre += p;
    centre /= static_cast<double>(support.size());
    const double pad = 0.5 * glm::length(extent) / Grid;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, radius = 0;
    for (const Vec3& p : support) {
        const Vec3 d = p - centre;
        const double h = glm::dot(d, axis);
        lo = std::min(lo, h);
        hi = std::max(hi, h);
        radius = std::max(radius, glm::length(d - h * axis));
    }
    return AuxiliarySurface::Cylinder(centre + (lo - pad) * axis, centre + (hi + pad) * axis,
                                      radius + pad);
}

AuxiliarySurface TightAuxiliarySurface(const Primitive& primitive) {
    const EnclosingShape e = primitive.GetSkeleton().Enclosure();
    if (e.sphere) return AuxiliarySurface::Sphere(e.center, e.radius);
    return AuxiliarySurface::Cylinder(e.from, e.to, e.radius,
                                      primitive.GetAttributes().mapping.seam);
}

}  // namespace blobtex
