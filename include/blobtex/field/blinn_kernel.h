// Blinn's "blobby" Gaussian exp(-B s), truncated to finite support and renormalised so that
// f(0) = 1 and f(R) = 0: f = (exp(-B s) - exp(-B)) / (1 - exp(-B)), s = r²/R².
// The paper (§2) notes the untruncated kernel's infinite support breaks the method.
#pragma once

#include "blobtex/field/kernel.h"

namespace blobtex {

class BlinnKernel final : public Kernel {
  public:
    explicit BlinnKernel(double blobbiness);
    double Profile(double s) const noexcept override;
    double ProfileDerivative(double s) const noexcept override;
    std::string Name() const override { return "blinn"; }
    double Blobbiness() const { return b_; }

  private:
    double b_;
    double tail_;   // exp(-B)
    double scale_;  // 1 / (1 - exp(-B))
};

}  // namespace blobtex
