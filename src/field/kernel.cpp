#include "blobtex/field/kernel.h"

#include <algorithm>
#include <cmath>

#include "blobtex/field/blinn_kernel.h"
#include "blobtex/field/cubic_kernel.h"
#include "blobtex/field/soft_object_kernel.h"

namespace blobtex {

double Kernel::Value(double r, double R) const noexcept {
    const double s = (r * r) / (R * R);
    return s >= 1 ? 0.0 : Profile(s);
}

double Kernel::Derivative(double r, double R) const noexcept {
    const double s = (r * r) / (R * R);
    return s >= 1 ? 0.0 : 2 * r / (R * R) * ProfileDerivative(s);
}

Interval Kernel::ValueBound(Interval d, double R) const noexcept {
    // f is decreasing in r.
    return {Value(d.hi, R), Value(std::max(0.0, d.lo), R)};
}

double Kernel::SlopeBound(Interval d, double R) const noexcept {
    const double peak = PeakSlopeDistance(R);
    if (d.lo >= R) return 0;
    if (d.hi <= peak) return std::abs(Derivative(d.hi, R));
    if (d.lo >= peak) return std::abs(Derivative(d.lo, R));
    return Lipschitz(R);
}

double Kernel::IsoDistance(double level, double R) const noexcept {
    if (level >= 1) return 0;
    if (level <= 0) return R;
    // h is decreasing on [0, 1]: bisect in s.
    double lo = 0, hi = 1;
    for (int i = 0; i < 200 && hi - lo > 0; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        (Profile(mid) > level ? lo : hi) = mid;
    }
    return R * std::sqrt(0.5 * (lo + hi));
}

namespace {
// Maximises a unimodal g on [0, 1] by golden-section search.
template <class G>
double GoldenArgMax(G g) {
    const double phi = 0.5 * (std::sqrt(5.0) - 1);
    double a = 0, b = 1;
    double c = b - phi * (b - a), d = a + phi * (b - a);
    for (int i = 0; i < 200 && b - a > 1e-15; ++i) {
        if (g(c) > g(d)) {
            b = d;
        } else {
            a = c;
        }
        c = b - phi * (b - a);
        d = a + phi * (b - a);
    }
    return 0.5 * (a + b);
}
}  // namespace

void Kernel::Calibrate() {
    auto slope = [this](double x) { return std::abs(2 * x * ProfileDerivative(x * x)); };
    unitPeak_ = GoldenArgMax(slope);
    // A hair of margin: the bound must never be exceeded, even by rounding.
    unitLipschitz_ = slope(unitPeak_) * (1 + 1e-12);
    auto sensitivity = [this](double s) { return std::abs(2 * s * ProfileDerivative(s)); };
    unitRadiusSensitivity_ = sensitivity(GoldenArgMax(sensitivity)) * (1 + 1e-12);
}

SoftObjectKernel::SoftObjectKernel() {
    // Closed form: d/dx |2x h'(x²)| = 0  ⇔  30s² - 51s + 11 = 0, s = x².
    const double s = (51 - std::sqrt(1281.0)) / 60;
    unitPeak_ = std::sqrt(s);
    unitLipschitz_ = std::abs(2 * unitPeak_ * ProfileDerivative(s)) * (1 + 1e-12);
    // |2s h'(s)| = (4/9) s(1 - s)(11 - 6s) peaks where 18s² - 34s + 11 = 0.
    const double sr = (34 - std::sqrt(364.0)) / 36;
    unitRadiusSensitivity_ = std::abs(2 * sr * ProfileDerivative(sr)) * (1 + 1e-12);
}

BlinnKernel::BlinnKernel(double blobbiness)
    : b_(blobbiness), tail_(std::exp(-blobbiness)), scale_(1 / (1 - std::exp(-blobbiness))) {
    Calibrate();
}

double BlinnKernel::Profile(double s) const noexcept {
    return (std::exp(-b_ * s) - tail_) * scale_;
}

double BlinnKernel::ProfileDerivative(double s) const noexcept {
    return -b_ * std::exp(-b_ * s) * scale_;
}

std::shared_ptr<const Kernel> MakeKernel(const std::string& name, double blobbiness) {
    if (name == "soft") {
        static const auto soft = std::make_shared<const SoftObjectKernel>();
        return soft;
    }
    if (name == "cubic") {
        static const auto cubic = std::make_shared<const CubicKernel>();
        return cubic;
    }
    if (name == "blinn") return std::make_shared<const BlinnKernel>(blobbiness);
    return nullptr;
}

}  // namespace blobtex
