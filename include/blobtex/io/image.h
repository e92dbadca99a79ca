// Decoded raster images (texture files): linear RGB floats, row 0 at the top.
#pragma once

#include <optional>
#include <string>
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

// Decodes a PNG or JPEG (anything stb_image reads) and converts sRGB to linear. On failure
// returns nullopt and sets *why (if given) to a short reason.
std::optional<Image> DecodeImageFile(const std::string& path, std::string* why = nullptr);

}  // namespace blobtex
