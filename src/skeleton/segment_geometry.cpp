#include "blobtex/skeleton/segment_geometry.h"

#include <algorithm>
#include <cmath>

#include "blobtex/skeleton/skeleton_type.h"

namespace blobtex::detail {

double ClosestSegmentParameter(const Vec3& p, const Vec3& a, const Vec3& b) noexcept {
    const Vec3 ab = b - a;
    return std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
}

namespace {
// Is min over s in [s0, s1] of c0 + c1 s + c2 s² below zero?
bool QuadraticDipsBelowZero(double c0, double c1, double c2, double s0, double s1) {
    auto q = [&](double s) { return c0 + s * (c1 + s * c2); };
    if (q(s0) < 0 || q(s1) < 0) return true;
    if (c2 > 0) {
        const double v = -c1 / (2 * c2);
        if (v > s0 && v < s1 && q(v) < 0) return true;
    }
    return false;
}

// Coefficients of |x(s) - c|² - R² for x(s) = p0 + s d.
bool SegmentMeetsBall(const Vec3& p0, const Vec3& d, double s0, double s1, const Vec3& c,
                      double R) {
    const Vec3 w = p0 - c;
    return QuadraticDipsBelowZero(glm::dot(w, w) - R * R, 2 * glm::dot(w, d), glm::dot(d, d), s0,
                                  s1);
}
}  // namespace

bool SegmentMeetsSegmentSupport(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b,
                                double ra, double rb) noexcept {
    const Vec3 d = p1 - p0;
    const Vec3 axis = b - a;
    const double l = glm::length(axis);
    const Vec3 u = axis / l;
    // t(s) = t0 + s dt along the query segment.
    const double t0 = glm::dot(p0 - a, u) / l;
    const double dt = glm::dot(d, u) / l;
    // Split [0, 1] where t crosses 0 and 1 (in increasing s).
    double cuts[4] = {0, 0, 0, 0};
    int n = 1;
    if (dt != 0) {
        const double sa = -t0 / dt, sb = (1 - t0) / dt;
        for (double sc : {std::min(sa, sb), std::max(sa, sb)})
            if (sc > 0 && sc < 1) cuts[n++] = sc;
    }
    cuts[n++] = 1;
    for (int i = 0; i + 1 < n; ++i) {
        const double s0 = cuts[i], s1 = cuts[i + 1];
        const double tm = t0 + 0.5 * (s0 + s1) * dt;
        if (tm < 0) {
            if (SegmentMeetsBall(p0, d, s0, s1, a, ra)) return true;
        } else if (tm > 1) {
            if (SegmentMeetsBall(p0, d, s0, s1, b, rb)) return true;
        } else {
            // In the slab: ρ² - R(t)², with w(s) = w0 + s d, ρ² = |w|² - (w·u)²,
            // R(t) = ra + (rb - ra) t(s) = r0 + s r1.
            const Vec3 w0 = p0 - a;
            const double wu0 = glm::dot(w0, u), du = glm::dot(d, u);
            const double r0 = ra + (rb - ra) * t0, r1 = (rb - ra) * dt;
            const double c0 = glm::dot(w0, w0) - wu0 * wu0 - r0 * r0;
            const double c1 = 2 * (glm::dot(w0, d) - wu0 * du) - 2 * r0 * r1;
            const double c2 = glm::dot(d, d) - du * du - r1 * r1;
            if (QuadraticDipsBelowZero(c0, c1, c2, s0, s1)) return true;
        }
    }
    return false;
}

double SegmentSegmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                              const Vec3& q1) noexcept {
    // Closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9).
    const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
    double s = 0, t = 0;
    if (a <= 1e-300 && e <= 1e-300) return glm::length(r);
    if (a <= 1e-300) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = glm::dot(d1, r);
        if (e <= 1e-300) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = glm::dot(d1, d2), denom = a * e - b * b;
            s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0) {
                t = 0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1) {
                t = 1;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    return glm::length((p0 + s * d1) - (q0 + t * d2));
}

void RequireSegmentEndsApart(const TypeArgs& args, const std::string& type) {
    const Vec3 from = args.Vector("from"), to = args.Vector("to");
    if (!(glm::length(to - from) > 1e-9 * std::max(1.0, glm::length(from))))
        args.Fail("to", "degenerate " + type + ": 'from' and 'to' must differ");
}

}  // namespace blobtex::detail
