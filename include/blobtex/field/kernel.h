// Field kernels: the falloff f(r) of a primitive at distance r from its skeleton, with finite
// support R (f = 0 for r >= R), f(0) = 1, decreasing. docs/maths.md.
//
// Every kernel here is a function of s = r²/R², its *profile* h(s), so the gradient of
// f(|m - q|) is (2/R²) h'(s) (m - q): no division by r, safe on the skeleton itself.
// All distances are in scene units; the `unit` constants are for R = 1 and scale as 1/R.
#pragma once

#include <memory>
#include <string>

#include "blobtex/math/interval.h"

namespace blobtex {

class Kernel {
  public:
    virtual ~Kernel() = default;

    // h(s) for s in [0, 1]; callers guarantee the range (Value() does).
    virtual double Profile(double s) const noexcept = 0;
    // dh/ds for s in [0, 1].
    virtual double ProfileDerivative(double s) const noexcept = 0;
    virtual std::string Name() const = 0;
    // If h is a cubic polynomial in s, its coefficients (h = Σ k_i s^i); else false. Along a
    // ray r² is quadratic in t, so such a field is a polynomial of degree 6 in t.
    virtual bool CubicProfile(double k[4]) const noexcept {
        (void)k;
        return false;
    }

    // f(r) with support radius R: h(r²/R²) inside, 0 outside.
    double Value(double r, double R) const noexcept;
    // df/dr (≤ 0).
    double Derivative(double r, double R) const noexcept;
    // Global Lipschitz constant λ = max |df/dr|.
    double Lipschitz(double R) const noexcept { return unitLipschitz_ / R; }
    // The distance where |df/dr| peaks: |f'| rises on [0, peak] and falls after.
    double PeakSlopeDistance(double R) const noexcept { return unitPeak_ * R; }
    // The range of f over distances in d (d.lo ≥ 0).
    Interval ValueBound(Interval d, double R) const noexcept;
    // max |df/dr| over distances in d, from the unimodality of |f'|.
    double SlopeBound(Interval d, double R) const noexcept;
    // max over s of |2 s h'(s)|: with R varying (cone), |∂f/∂R| ≤ this / R.
    double UnitRadiusSensitivity() const noexcept { return unitRadiusSensitivity_; }
    // The distance r at which f(r) = level, for level in (0, 1); 0 for level ≥ 1, R for ≤ 0.
    // With strength c and iso value T, a lone primitive's surface is at IsoDistance(T/c, R).
    double IsoDistance(double level, double R) const noexcept;

  protected:
    // Derived constructors call this once: finds the unit constants numerically (golden
    // section on the unimodal |f'| and on |s h'|), unless the kernel supplies closed forms.
    void Calibrate();
    double unitLipschitz_ = 0;
    double unitPeak_ = 0;
    double unitRadiusSensitivity_ = 0;
};

// The kernels a scene can name: "soft" (eq. 2, default), "cubic", "blinn".
// Returns null for an unknown name. `blobbiness` is only used by "blinn".
std::shared_ptr<const Kernel> MakeKernel(const std::string& name, double blobbiness = 4.0);

}  // namespace blobtex
