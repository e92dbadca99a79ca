// Eq. 2, Wyvill et al.'s soft-object kernel: f = (1 - 4s/9)(1 - s)², s = r²/R²,
// = 1 - 22s/9 + 17s²/9 - 4s³/9. f(R/2) = 1/2 exactly; λ = 1.583430/R at r = 0.503470 R.
#pragma once

#include "blobtex/field/kernel.h"

namespace blobtex {

class SoftObjectKernel final : public Kernel {
  public:
    SoftObjectKernel();
    double Profile(double s) const noexcept override {
        return 1 + s * (-22.0 / 9 + s * (17.0 / 9 - s * (4.0 / 9)));  // eq. 2, expanded
    }
    double ProfileDerivative(double s) const noexcept override {
        return -22.0 / 9 + s * (34.0 / 9 - s * (12.0 / 9));
    }
    std::string Name() const override { return "soft"; }
    bool CubicProfile(double k[4]) const noexcept override {
        k[0] = 1, k[1] = -22.0 / 9, k[2] = 17.0 / 9, k[3] = -4.0 / 9;
        return true;
    }
};

}  // namespace blobtex
