#include "blobtex/mesh/vertex_projection.h"

#include <cmath>
#include <limits>

namespace blobtex {

namespace {

// The field as the projection evaluates it: over the caller's active items when it has them
// (exact within their reach), else through the BVH at every sample.
struct LocalField {
    const CompiledField& field;
    const std::vector<uint32_t>* active;
    double Iso() const { return field.Iso(); }
    double Value(const Vec3& p) const { return active ? field.Value(p, *active) : field.Value(p); }
    FieldSample Sample(const Vec3& p) const {
        return active ? field.Sample(p, *active) : field.Sample(p);
    }
};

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

VertexProjection Finish(const LocalField& field, const Vec3& p, double tolerance) {
    return Finish(field.Sample(p), p, field.Iso(), tolerance);
}

// The surface between start + a·dir and start + b·dir (F − T of opposite signs there), by
// bisection to the tolerance.
VertexProjection Bisect(const LocalField& field, const Vec3& start, const Vec3& dir, double a,
                        double b, double tolerance) {
    const double iso = field.Iso();
    double fa = field.Value(start + a * dir) - iso;
    for (int iteration = 0; iteration < 80 && b - a > 0.25 * tolerance; ++iteration) {
        const double m = 0.5 * (a + b);
        const double fm = field.Value(start + m * dir) - iso;
        if ((fm > 0) == (fa > 0)) {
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

// The last resort, where the gradient line does not cross the surface within reach (a
// feature thinner than a cell, whose vertex the lattice put beside it, or a start outside
// every support): the nearest crossing along the 26 directions to a cube's faces, edges and
// corners, each walked in 8 steps out to `reach`.
VertexProjection SearchAround(const LocalField& field, const Vec3& start, double reach,
                              double tolerance) {
    const double iso = field.Iso();
    const bool inside = field.Value(start) > iso;
    constexpr int Steps = 8;
    double bestT = std::numeric_limits<double>::infinity();
    Vec3 bestDir(0);
    for (int d = 0; d < 27; ++d) {
        const Vec3 dir = Vec3(d % 3 - 1, d / 3 % 3 - 1, d / 9 - 1);
        if (dir == Vec3(0)) continue;
        const Vec3 unit = glm::normalize(dir);
        for (int k = 1; k <= Steps && k * reach / Steps < bestT; ++k) {
            const double t = k * reach / Steps;
            if ((field.Value(start + t * unit) > iso) != inside) {
                bestT = t;
                bestDir = unit;
                break;
            }
        }
    }
    if (!std::isfinite(bestT)) return Finish(field, start, tolerance);
    return Bisect(field, start, bestDir, bestT - reach / Steps, bestT, tolerance);
}

}  // namespace

VertexProjection ProjectVertex(const CompiledField& compiled, const Vec3& start, double cell,
                               double tolerance, const std::vector<uint32_t>* active) {
    const LocalField field{compiled, active};
    const double iso = field.Iso();
    const double reach = ProjectionReachCells * cell;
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
    // Bisection on the gradient line through the start, over ±reach: between the start and
    // the end beyond which F has the other sign, against the sign of F − T at the start first
    // (a feature thinner than the cell may be crossed on both sides).
    const FieldSample s0 = field.Sample(start);
    const double g0 = glm::length(s0.gradient);
    if (!(g0 > 0) || !std::isfinite(g0)) return SearchAround(field, start, reach, tolerance);
    const Vec3 dir = s0.gradient / g0;
    const double f0 = s0.value - iso;
    const double fLow = field.Value(start - reach * dir) - iso;
    const double fHigh = field.Value(start + reach * dir) - iso;
    // The side against the sign of F − T first (from inside, down the gradient), then the other.
    const auto opposite = [](double x, double y) { return (x > 0) != (y > 0); };
    bool lower = f0 > 0;
    if (!opposite(f0, lower ? fLow : fHigh)) {
        if (!opposite(f0, lower ? fHigh : fLow))
            return SearchAround(field, start, reach, tolerance);
        lower = !lower;  // only the other half brackets the surface
    }
    return Bisect(field, start, dir, lower ? -reach : 0, lower ? 0 : reach, tolerance);
}

}  // namespace blobtex
