#include "blobtex/blobtree/ring_term.h"

#include <algorithm>
#include <cmath>

#include "blobtex/blobtree/primitive.h"

namespace blobtex {

namespace {
// h'(s) = k1 + 2 k2 s + 3 k3 s².
double Slope(const double k[4], double s) { return k[1] + s * (2 * k[2] + s * 3 * k[3]); }

// Whether c·h falls on (-∞, 1] (h' ≤ 0 there, up to rounding at s = 1) and is 0 at 1: then a
// lower bound of s gives an upper bound of the field, also where s passes 1.
bool FallsToZeroAtOne(const double k[4]) {
    const double scale = std::abs(k[0]) + std::abs(k[1]) + std::abs(k[2]) + std::abs(k[3]);
    const double rounding = 1e-12 * scale;
    if (std::abs(k[0] + k[1] + k[2] + k[3]) > rounding) return false;
    if (Slope(k, 1) > rounding) return false;
    if (k[3] > 0) return false;       // h' → +∞ as s → -∞
    if (k[3] == 0) return k[2] >= 0;  // h' linear, rising to h'(1) ≤ 0
    // A falling parabola: its largest value on (-∞, 1] is at its vertex, if that is below 1.
    const double vertex = -k[2] / (3 * k[3]);
    return vertex >= 1 || Slope(k, vertex) <= rounding;
}

// The largest |h'| over [lo, hi]: h' is a quadratic, extreme at the ends or its vertex.
double LargestSlope(const double k[4], double lo, double hi) {
    double m = std::max(std::abs(Slope(k, lo)), std::abs(Slope(k, hi)));
    if (k[3] != 0) {
        const double vertex = -k[2] / (3 * k[3]);
        if (vertex > lo && vertex < hi) m = std::max(m, std::abs(Slope(k, vertex)));
    }
    return m;
}
}  // namespace

bool RingTerm::ChordAlong(const Ray& ray, double t0, double t1, Chord* out) const noexcept {
    const double span = t1 - t0;
    if (!(span > 0)) return false;
    const Vec3 w0 = ray.At(t0) - center, d = ray.direction;
    const double h0 = glm::dot(w0, normal), hd = glm::dot(d, normal);
    const Vec3 m0 = w0 - h0 * normal, e = d - hd * normal;
    const double ee = glm::dot(e, e);
    const double rho0 = std::sqrt(glm::dot(m0, m0)), rho1 = glm::length(m0 + span * e);
    // The least distance from the axis over the step.
    const double closest = ee > 0 ? std::clamp(-glm::dot(m0, e) / ee, 0.0, span) : 0.0;
    const double rhoMin = glm::length(m0 + closest * e);
    if (!(rhoMin > 1e-9 * circleRadius)) return false;
    // S(u) = (|w0 + u d|² + a² - 2a(ρ0 + (ρ1 - ρ0) u / span)) / R²; at u = 0 written as
    // h0² + (ρ0 - a)², which keeps its digits near the circle.
    const double a = circleRadius;
    Chord c;
    c.q[0] = (h0 * h0 + (rho0 - a) * (rho0 - a)) * invRSq;
    c.q[1] = (2 * glm::dot(w0, d) - 2 * a * (rho1 - rho0) / span) * invRSq;
    c.q[2] = glm::dot(d, d) * invRSq;
    // Where S ≤ 1 (S is convex: an interval, or nothing).
    const double disc = c.q[1] * c.q[1] - 4 * c.q[2] * (c.q[0] - 1);
    if (!(disc > 0) || !(c.q[2] > 0)) {
        c.lo = 1;
        c.hi = 0;
        *out = c;
        return true;
    }
    const double root = std::sqrt(disc);
    c.lo = t0 + (-c.q[1] - root) / (2 * c.q[2]);
    c.hi = t0 + (-c.q[1] + root) / (2 * c.q[2]);
    // S's least value over the step, and so the range of values h is asked for between S and s.
    const double vertex = std::clamp(-c.q[1] / (2 * c.q[2]), 0.0, span);
    const double sLeast = c.q[0] + vertex * (c.q[1] + vertex * c.q[2]);
    const double gap = a * ee / rhoMin * invRSq * span * span;  // s - S ≤ gap·v(1 - v)
    c.allowance = LargestSlope(k, std::min(sLeast, 1.0), 1.0) * gap * (1 + 1e-12);
    *out = c;
    return true;
}

bool RingTerm::ClipToHull(const Ray& ray, double* t0, double* t1) const noexcept {
    const Vec3 w = ray.origin - center;
    const double h = glm::dot(w, normal), hd = glm::dot(ray.direction, normal);
    double lo = *t0, hi = *t1;
    // The slab: |h + t hd| < R.
    if (hd != 0) {
        double s0 = (-radius - h) / hd, s1 = (radius - h) / hd;
        if (s0 > s1) std::swap(s0, s1);
        lo = std::max(lo, s0);
        hi = std::min(hi, s1);
    } else if (!(std::abs(h) < radius)) {
        return false;
    }
    // The cylinder: |m + t e|² < (a + R)², m and e the in-plane parts.
    const Vec3 m = w - h * normal, e = ray.direction - hd * normal;
    const double A = glm::dot(e, e), B = glm::dot(m, e),
                 C = glm::dot(m, m) - (circleRadius + radius) * (circleRadius + radius);
    if (A > 0) {
        const double disc = B * B - A * C;
        if (!(disc > 0)) return false;
        const double root = std::sqrt(disc);
        lo = std::max(lo, (-B - root) / A);
        hi = std::min(hi, (-B + root) / A);
    } else if (!(C < 0)) {
        return false;
    }
    *t0 = lo;
    *t1 = hi;
    return lo < hi;
}

std::optional<RingTerm> MakeRingTerm(const Primitive& primitive, const Affine& worldFromLocal,
                                     double sigma) {
    const std::optional<RingForm> ring = primitive.GetSkeleton().Ring();
    double k[4];
    if (!ring || !(sigma > 0) || !primitive.GetKernel().CubicProfile(k)) return std::nullopt;
    RingTerm t;
    for (int i = 0; i < 4; ++i) t.k[i] = primitive.Strength() * k[i];
    t.chordBounds = primitive.Strength() > 0 && FallsToZeroAtOne(t.k);
    t.center = worldFromLocal.Apply(ring->center);
    // A similarity keeps angles: the plane's normal and the seam map as directions.
    t.normal = glm::normalize(worldFromLocal.linear * ring->normal);
    t.seam = glm::normalize(worldFromLocal.linear * ring->seam);
    t.circleRadius = ring->circleRadius / sigma;
    t.radius = ring->radius / sigma;
    t.invRSq = 1 / (t.radius * t.radius);
    const Kernel& kernel = primitive.GetKernel();
    t.peak = kernel.PeakSlopeDistance(t.radius);
    t.lipschitz = std::abs(primitive.Strength()) * kernel.Lipschitz(t.radius);
    return t;
}

}  // namespace blobtex
