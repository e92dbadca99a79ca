#include "blobtex/mesh/vertex_projection.h"

#include <cmath>
#include <limits>

namespace blobtex {

namespace {

double Residual(const FieldSample& s, double iso) {
    const double g = glm::length(s.gradient);
    return g > 0 ? std::abs(s.value - iso) / g : std::numeric_limits<double>::infinity();
}

VertexProjection Finish(const FieldSample& s, const Vec3& p, double iso, double tolerance) {
    VertexProjection out;
    out.point = p;
    out.residual = Residual(s, iso);
    out.converged = out.residual <= tolerance;
    const double g = glm::length(s.gradient);
    if (g > 0 && std::isfinite(g)) out.normal = -s.gradient / g;
    return out;
}

VertexProjection Finish(const CompiledField& field, const Vec3& p, double tolerance) {
    return Finish(field.Sample(p), p, field.Iso(), tolerance);
}

}  // namespace

VertexProjection ProjectVertex(const CompiledField& field, const Vec3& start, double cell,
                               double tolerance) {
    const double iso = field.Iso();
    const double reach = 1.5 * cell;
    Vec3 p = start;
    for (int iteration = 0; iteration < 12; ++iteration) {
        const FieldSample s = field.Sample(p);
        const double g2 = glm::dot(s.gradient, s.gradient);
        if (!(g2 > 0) || !std::isfinite(g2)) break;
        if (std::abs(s.value - iso) <= tolerance * std::sqrt(g2)) {
            if (glm::length(p - start) <= reach) return Finish(s, p, iso, tolerance);
            break;
        }
        Vec3 step = -(s.value - iso) / g2 * s.gradient;  // Newton along the gradient
        const double length = glm::length(step);
        if (length > cell) step *= cell / length;
        p += step;
        if (glm::length(p - start) > reach) break;
    }
    // Bisection on the gradient line through the start, over ±reach.
    const FieldSample s0 = field.Sample(start);
    const double g0 = glm::length(s0.gradient);
    if (!(g0 > 0) || !std::isfinite(g0)) return Finish(field, start, tolerance);
    const Vec3 dir = s0.gradient / g0;
    double a = -reach, b = reach;
    double fa = field.Value(start + a * dir) - iso, fb = field.Value(start + b * dir) - iso;
    if (fa * fb > 0) return Finish(field, start, tolerance);
    for (int iteration = 0; iteration < 80 && b - a > 0.25 * tolerance; ++iteration) {
        const double m = 0.5 * (a + b);
        const double fm = field.Value(start + m * dir) - iso;
        if ((fm < 0) == (fa < 0)) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    VertexProjection out = Finish(field, start + 0.5 * (a + b) * dir, tolerance);
    out.bisected = true;
    // At a crease the gradient jumps, so |F − T| / |∇F| need not be small though the point is
    // within the bracket's width of the surface: the bracket is what bisection guarantees.
    out.converged = out.converged || b - a <= tolerance;
    return out;
}

}  // namespace blobtex
