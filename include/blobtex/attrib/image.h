// Raster images as textures use them: linear RGB floats, row 0 at the top.
#pragma once

#include <vector>

namespace blobtex {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<float> rgb;  // linear RGB, 3 floats per pixel, row-major from the top
};

// sRGB transfer function and its inverse (IEC 61966-2-1).
float SrgbToLinear(float v);
float LinearToSrgb(float v);

}  // namespace blobtex
