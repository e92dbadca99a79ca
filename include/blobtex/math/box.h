// Axis-aligned boxes (support bounds) and balls (the regions that bounds are asked over).
//
// Every node bounds its field over a Ball: a box or a segment is turned into its bounding
// ball, which is what a 1-Lipschitz distance needs (distance to a skeleton changes by at most
// the ball's radius inside it) and which transforms and warps map cheaply.
#pragma once

#include <limits>
#include <ostream>

#include "blobtex/math/vec.h"

namespace blobtex {

struct Box {
    Vec3 lo{std::numeric_limits<double>::infinity()};
    Vec3 hi{-std::numeric_limits<double>::infinity()};

    static Box Empty() { return {}; }
    static Box Around(const Vec3& c, double r) { return {c - Vec3(r), c + Vec3(r)}; }

    bool IsEmpty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    Vec3 Center() const { return 0.5 * (lo + hi); }
    Vec3 Extent() const { return hi - lo; }
    double HalfDiagonal() const { return 0.5 * glm::length(hi - lo); }
    Vec3 Corner(int i) const {
        return {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
    }
    bool Contains(const Vec3& p) const {
        return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z &&
               p.z <= hi.z;
    }
    void Extend(const Vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void Extend(const Box& b) {
        if (b.IsEmpty()) return;
        Extend(b.lo);
        Extend(b.hi);
    }
    Box Expanded(double r) const { return IsEmpty() ? *this : Box{lo - Vec3(r), hi + Vec3(r)}; }
};

Box Intersection(const Box& a, const Box& b);
std::ostream& operator<<(std::ostream& os, const Box& b);

struct Ball {
    Vec3 center{0};
    double radius = 0;

    static Ball Bounding(const Box& b) { return {b.Center(), b.HalfDiagonal()}; }
    static Ball Bounding(const Vec3& a, const Vec3& b) {
        return {0.5 * (a + b), 0.5 * glm::length(b - a)};
    }
};

}  // namespace blobtex
