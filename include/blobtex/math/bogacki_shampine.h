// One step of the Bogacki–Shampine 3(2) Runge–Kutta pair (Bogacki & Shampine 1989) for an
// autonomous ODE y' = f(y): three new evaluations of f per step against Dormand–Prince's six
// (the fourth stage is f at the end, the next step's first: first same as last), with an
// embedded 2nd-order error estimate and the cubic Hermite interpolant through both ends and
// their slopes as dense output (3rd order, no further evaluations). Where steps are bounded
// by events and boundaries rather than by their error (eq. 7's short trajectories), it
// halves the work of Dormand–Prince.
#pragma once

namespace blobtex {

template <class State>
struct BogackiShampineStep {
    State start{}, end{};            // y(0) and the 3rd-order y(h)
    State startSlope{}, endSlope{};  // f(start), f(end)
    State error{};                   // the 3rd- minus the 2nd-order solution
    double h = 0;

    // y(θh) for θ ∈ [0, 1] (cubic Hermite); At(0) = start and At(1) = end exactly.
    State At(double theta) const {
        const double t2 = theta * theta, t3 = t2 * theta;
        return (2 * t3 - 3 * t2 + 1) * start + (t3 - 2 * t2 + theta) * h * startSlope +
               (-2 * t3 + 3 * t2) * end + (t3 - t2) * h * endSlope;
    }
};

// Takes the step of length h from y, where f(y) = slope.
template <class State, class F>
BogackiShampineStep<State> TakeBogackiShampineStep(const F& f, const State& y, const State& slope,
                                                   double h) {
    const State k1 = slope;
    const State k2 = f(y + (0.5 * h) * k1);
    const State k3 = f(y + (0.75 * h) * k2);
    BogackiShampineStep<State> s;
    s.start = y;
    s.startSlope = k1;
    s.h = h;
    s.end = y + h * ((2.0 / 9) * k1 + (1.0 / 3) * k2 + (4.0 / 9) * k3);
    const State k4 = f(s.end);
    s.endSlope = k4;
    // b - b̂ with b̂ = (7/24, 1/4, 1/3, 1/8), the 2nd-order weights.
    s.error = h * ((-5.0 / 72) * k1 + (1.0 / 12) * k2 + (1.0 / 9) * k3 + (-1.0 / 8) * k4);
    return s;
}

}  // namespace blobtex
