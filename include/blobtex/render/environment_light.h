// The sky as a light: directions drawn in proportion to the sky's radiance (times sin θ, the
// equirectangular map's area), so that a bright sun in an environment image gets the samples
// it deserves. The sky is tabulated once on an equirectangular grid (the image itself, or the
// gradient at 128 × 64); a sample's radiance is divided by π·pdf, so that averaging
// radiance · max(0, n·l) over samples gives the Lambert reflection of the whole sky under the
// lights' convention (render/light_sampler.h): a uniform sky of radiance 1 lights a white
// surface to 1.
#pragma once

#include <vector>

#include "blobtex/render/light_sampler.h"
#include "blobtex/scene/lighting.h"

namespace blobtex {

class EnvironmentLight {
  public:
    // With `aboveHorizonOnly` (a scene with a ground plane, which hides the lower half), only
    // directions above the horizon are drawn: none is wasted on a shadow ray into the ground.
    EnvironmentLight(const Sky& sky, bool aboveHorizonOnly);

    // A direction for (u1, u2) in [0, 1)², at infinite distance.
    LightSample Sample(double u1, double u2) const;
    // The density of Sample's directions per unit solid angle.
    double Pdf(const Vec3& direction) const;

  private:
    int width_ = 0, height_ = 0;
    std::vector<Vec3> radiance_;     // strength × the sky, per texel, row 0 at the top (+y)
    std::vector<double> rowCdf_;     // marginal over rows, height_ + 1 entries
    std::vector<double> columnCdf_;  // per row, width_ + 1 entries each
    std::vector<double> texelProbability_;
    std::vector<int> rowGuide_, columnGuide_;  // where a search of each cdf starts
};

}  // namespace blobtex
