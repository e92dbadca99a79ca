#include "blobtex/blobtree/surface_projection.h"

#include <cmath>

namespace blobtex {

SurfaceProjection ProjectOntoSurface(const Node& root, double iso, const Vec3& start,
                                     double maxStep) {
    constexpr double Tolerance = 1e-10;
    SurfaceProjection out;
    Vec3 p = start;
    FieldSample s = root.Sample(p);
    for (out.iterations = 0; out.iterations < 200; ++out.iterations) {
        const double e = s.value - iso;
        if (std::abs(e) <= Tolerance) {
            out.point = p;
            return out;
        }
        const double g2 = LengthSquared(s.gradient);
        if (!(g2 > 1e-280)) {
            out.error =
                s.value == 0
                    ? "the field is zero here (outside every support): no gradient to follow"
                    : "the gradient vanishes here (a critical point of the field)";
            return out;
        }
        Vec3 step = (-e / g2) * s.gradient;  // Newton along ∇F
        const double len = glm::length(step);
        if (len > maxStep) step *= maxStep / len;
        // Backtrack until |F - iso| decreases.
        bool improved = false;
        for (int halving = 0; halving < 60; ++halving) {
            const FieldSample t = root.Sample(p + step);
            if (std::abs(t.value - iso) < std::abs(e)) {
                p += step;
                s = t;
                improved = true;
                break;
            }
            step *= 0.5;
        }
        if (!improved) {
            out.error = "could not move closer to the surface (a local extremum of the field?)";
            return out;
        }
    }
    out.error = "did not converge onto the surface in 200 steps";
    return out;
}

}  // namespace blobtex
