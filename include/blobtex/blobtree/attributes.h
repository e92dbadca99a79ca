// Per-primitive surface attributes, blended by field weight (eq. 3). All are linear, so a
// blend is a weighted sum. Colours are linear RGB.
#pragma once

#include <string>

#include "blobtex/math/vec.h"
#include "blobtex/skeleton/parametrization.h"
#include "blobtex/skeleton/texture_placement.h"

namespace blobtex {

struct Attributes {
    Vec3 color{0.8, 0.8, 0.8};   // light grey unless the scene says otherwise
    double specular = 0.3;       // Blinn–Phong specular weight
    double shininess = 40;       // Blinn–Phong exponent
    double reflection = 0;       // mirror weight (renderer issue)
    std::string texture;         // name in the scene's `textures`, empty for none
    TexturePlacement placement;  // where the texture sits on the primitive's (u, v)
    std::string bump;            // a texture used as height (its luminance), empty for none
    double bumpScale = 0.05;     // height in scene units per unit of luminance
    bool modulate = false;       // texture multiplies the colour instead of replacing it
    UvOptions mapping;
};

}  // namespace blobtex
