// Writing rendered images: PNG (8-bit, sRGB-encoded, values clamped to [0, 1], no tone
// mapping) or OpenEXR (half-float linear RGB), chosen by the extension. The file is written
// under a temporary name beside the target and renamed, so a reader never sees a partial file
// and an interrupted render leaves none.
#pragma once

#include <string>
#include <vector>

namespace blobtex {

// Throws Error for an unsupported extension (bad usage) and std::runtime_error when writing
// fails.
void WriteImage(const std::string& path, int width, int height,
                const std::vector<float>& linearRgb);

// The image as PNG bytes (8-bit sRGB, as WriteImage writes it), for sending rather than saving.
std::vector<unsigned char> EncodeImagePng(int width, int height,
                                          const std::vector<float>& linearRgb);

// The 8-bit sRGB encoding of a linear value (clamped): 0 → 0, 1 → 255.
unsigned char EncodeSrgb8(float linear);

}  // namespace blobtex
