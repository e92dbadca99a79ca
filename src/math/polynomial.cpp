#include "blobtex/math/polynomial.h"

#include <algorithm>
#include <cmath>

namespace blobtex {

double EvaluatePolynomial(const std::vector<double>& coefficients, double t) {
    double v = 0;  // Horner
    for (auto it = coefficients.rbegin(); it != coefficients.rend(); ++it) v = v * t + *it;
    return v;
}

namespace {

std::vector<double> Trimmed(std::vector<double> c) {
    double scale = 0;
    for (double x : c) scale = std::max(scale, std::abs(x));
    while (c.size() > 1 && std::abs(c.back()) <= 1e-14 * scale) c.pop_back();
    return c;
}

// Bisection on [x0, x1] where p changes sign (or is zero at an end).
double Bisect(const std::vector<double>& p, double x0, double x1) {
    double f0 = EvaluatePolynomial(p, x0);
    for (int i = 0; i < 200 && x1 - x0 > 0; ++i) {
        const double m = 0.5 * (x0 + x1);
        if (m <= x0 || m >= x1) break;
        const double fm = EvaluatePolynomial(p, m);
        if (fm == 0) return m;
        if ((fm < 0) == (f0 < 0)) {
            x0 = m;
            f0 = fm;
        } else {
            x1 = m;
        }
    }
    return 0.5 * (x0 + x1);
}

}  // namespace

std::vector<double> RealRootsIn(const std::vector<double>& coefficients, double a, double b) {
    const std::vector<double> p = Trimmed(coefficients);
    std::vector<double> roots;
    if (p.size() <= 1 || !(a <= b)) return roots;
    if (p.size() == 2) {
        const double t = -p[0] / p[1];
        if (t >= a && t <= b) roots.push_back(t);
        return roots;
    }
    // Between consecutive critical points p is monotone: at most one root each.
    std::vector<double> derivative(p.size() - 1);
    for (size_t i = 1; i < p.size(); ++i) derivative[i - 1] = static_cast<double>(i) * p[i];
    std::vector<double> knots = RealRootsIn(derivative, a, b);
    knots.insert(knots.begin(), a);
    knots.push_back(b);
    const double touchTolerance = 1e-12;
    for (size_t i = 0; i + 1 < knots.size(); ++i) {
        const double x0 = knots[i], x1 = knots[i + 1];
        const double f0 = EvaluatePolynomial(p, x0), f1 = EvaluatePolynomial(p, x1);
        double root;
        if (f0 == 0) {
            root = x0;
        } else if ((f0 < 0) != (f1 < 0)) {
            root = Bisect(p, x0, x1);
        } else {
            continue;
        }
        if (roots.empty() || root - roots.back() > touchTolerance * std::max(1.0, b - a))
            roots.push_back(root);
    }
    const double fb = EvaluatePolynomial(p, b);
    if (fb == 0 && (roots.empty() || b - roots.back() > touchTolerance * std::max(1.0, b - a)))
        roots.push_back(b);
    return roots;
}

}  // namespace blobtex
