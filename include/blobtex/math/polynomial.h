// Real roots of a polynomial in an interval, by recursive isolation between the roots of
// its derivative and bisection: slow-ish but robust for the low degrees it serves (≤ 8: the
// ray–torus and segment–torus quartics). The renderer's degree-6 spans of point and line
// blobs have their own Bernstein-based isolation (render/polynomial_span.h).
#pragma once

#include <vector>

namespace blobtex {

// coefficients[i] multiplies t^i.
double EvaluatePolynomial(const std::vector<double>& coefficients, double t);

// All real roots in [a, b], ascending; a root of even multiplicity is found where the
// polynomial touches zero at a critical point. Roots closer than ~1e-12·(b - a) may merge.
std::vector<double> RealRootsIn(const std::vector<double>& coefficients, double a, double b);

}  // namespace blobtex
