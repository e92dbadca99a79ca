// The cubic kernel f = (1 - s)³, s = r²/R² (not eq. 2: λ = 1.717300/R, f = 1/2 at 0.454202 R).
#pragma once

#include "blobtex/field/kernel.h"

namespace blobtex {

class CubicKernel final : public Kernel {
  public:
    CubicKernel() { Calibrate(); }
    double Profile(double s) const noexcept override {
        const double t = 1 - s;
        return t * t * t;
    }
    double ProfileDerivative(double s) const noexcept override {
        const double t = 1 - s;
        return -3 * t * t;
    }
    std::string Name() const override { return "cubic"; }
    bool CubicProfile(double k[4]) const noexcept override {
        k[0] = 1, k[1] = -3, k[2] = 3, k[3] = -1;
        return true;
    }
};

}  // namespace blobtex
