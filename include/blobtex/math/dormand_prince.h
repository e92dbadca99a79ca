// One step of the Dormand–Prince 5(4) Runge–Kutta pair (Dormand & Prince 1980) for an
// autonomous ODE y' = f(y), with its embedded error estimate and Shampine's (1986) 4th-order
// continuous extension, which gives y anywhere inside the step from the seven stages already
// computed: no further evaluations of f. The trajectories of eq. 7 locate their events (the
// L = 0 surface, a partner's support boundary) on it.
#pragma once

namespace blobtex {

template <class State>
struct DormandPrinceStep {
    State start{}, end{};  // y(0) and the 5th-order y(h)
    State endSlope{};      // f(end): the next step's first stage (first same as last)
    State error{};         // the 5th- minus the 4th-order solution, × h
    double h = 0;

    // y(θh) for θ ∈ [0, 1], of order 4; At(0) = start and At(1) = end exactly.
    State At(double theta) const {
        const double s = 1 - theta;
        return start + theta * (r2_ + s * (r3_ + theta * (r4_ + s * r5_)));
    }

    State r2_{}, r3_{}, r4_{}, r5_{};  // the extension's coefficients, set by the step
};

// Takes the step of length h from y, where f(y) = slope.
template <class State, class F>
DormandPrinceStep<State> TakeDormandPrinceStep(const F& f, const State& y, const State& slope,
                                               double h) {
    constexpr double a21 = 1.0 / 5;
    constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
    constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
    constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                     a54 = -212.0 / 729;
    constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                     a65 = -5103.0 / 18656;
    constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                     b6 = 11.0 / 84;
    // b - b̂, b̂ the 4th-order weights.
    constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                     e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
    // Shampine's dense-output weights (as in Hairer, Nørsett & Wanner's DOPRI5).
    constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                     d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                     d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;

    const State k1 = slope;
    const State k2 = f(y + h * (a21 * k1));
    const State k3 = f(y + h * (a31 * k1 + a32 * k2));
    const State k4 = f(y + h * (a41 * k1 + a42 * k2 + a43 * k3));
    const State k5 = f(y + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4));
    const State k6 = f(y + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5));
    DormandPrinceStep<State> s;
    s.start = y;
    s.h = h;
    s.end = y + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
    const State k7 = f(s.end);
    s.endSlope = k7;
    s.error = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    s.r2_ = s.end - y;
    s.r3_ = h * k1 - s.r2_;
    s.r4_ = s.r2_ - h * k7 - s.r3_;
    s.r5_ = h * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
    return s;
}

}  // namespace blobtex
