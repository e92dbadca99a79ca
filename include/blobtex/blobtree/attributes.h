// Per-primitive surface attributes, blended by field weight (eq. 3). All are linear, so a
// blend is a weighted sum. Colours are linear RGB.
#pragma once

#include <string>

#include "blobtex/math/vec.h"
#include "blobtex/skeleton/parametrization.h"
#include "blobtex/skeleton/texture_placement.h"

namespace blobtex {

struct Attributes {
    Vec3 color{0.8, 0.8, 0.8};  // light grey unless the scene says otherwise
    // The surface's reflectance (render/microfacet.h): a dielectric reflects 8 % × specular at
    // normal incidence (0.5: 4 %, glass or plastic); a metal (metallic 1) reflects its colour.
    double specular = 0.5;
    double roughness = 0.45;  // of the GGX lobe, α = roughness²: 0 polished … 1 chalk
    double metallic = 0;
    Vec3 emission{0};            // linear RGB light the surface gives off (it lights nothing else)
    double reflection = 0;       // mirror weight (one bounce)
    std::string texture;         // name in the scene's `textures`, empty for none
    TexturePlacement placement;  // where the texture sits on the primitive's (u, v)
    std::string bump;            // a texture used as height (its luminance), empty for none
    double bumpScale = 0.05;     // height in scene units per unit of luminance
    bool modulate = false;       // texture multiplies the colour instead of replacing it
    UvOptions mapping;
};

}  // namespace blobtex
