// Closed real intervals [lo, hi] for bounds (interval analysis, §4.2).
#pragma once

#include <algorithm>
#include <ostream>

namespace blobtex {

struct Interval {
    double lo = 0;
    double hi = 0;

    constexpr Interval() = default;
    constexpr Interval(double v) : lo(v), hi(v) {}  // NOLINT: a point is an interval
    constexpr Interval(double l, double h) : lo(l), hi(h) {}

    constexpr bool Contains(double v) const { return lo <= v && v <= hi; }
    constexpr double Width() const { return hi - lo; }

    friend constexpr Interval operator+(Interval a, Interval b) {
        return {a.lo + b.lo, a.hi + b.hi};
    }
    friend constexpr Interval operator-(Interval a, Interval b) {
        return {a.lo - b.hi, a.hi - b.lo};
    }
    friend constexpr Interval operator*(double s, Interval a) {
        return s >= 0 ? Interval{s * a.lo, s * a.hi} : Interval{s * a.hi, s * a.lo};
    }
    Interval& operator+=(Interval b) { return *this = *this + b; }
};

inline Interval Max(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }
inline Interval Min(Interval a, Interval b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }
inline std::ostream& operator<<(std::ostream& os, Interval i) {
    return os << "[" << i.lo << ", " << i.hi << "]";
}

}  // namespace blobtex
