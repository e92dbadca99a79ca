#include "blobtex/io/image.h"

#include <stb_image.h>

#include <cmath>

namespace blobtex {

float SrgbToLinear(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

float LinearToSrgb(float v) {
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
}

namespace {
// stb's 8-bit RGB pixels as a linear image; frees them.
std::optional<Image> ToLinear(unsigned char* data, int w, int h, std::string* why) {
    if (!data) {
        if (why) *why = stbi_failure_reason() ? stbi_failure_reason() : "unknown format";
        return std::nullopt;
    }
    Image img;
    img.width = w;
    img.height = h;
    img.rgb.resize(static_cast<size_t>(w) * h * 3);
    float table[256];
    for (int i = 0; i < 256; ++i) table[i] = SrgbToLinear(i / 255.0f);
    for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = table[data[i]];
    stbi_image_free(data);
    return img;
}
}  // namespace

// (The loads come first: w and h are only set once they have run.)
std::optional<Image> DecodeImageFile(const std::string& path, std::string* why) {
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 3);
    return ToLinear(data, w, h, why);
}

std::optional<Image> DecodeImageBytes(std::string_view bytes, std::string* why) {
    int w = 0, h = 0, channels = 0;
    unsigned char* data =
        stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                              static_cast<int>(bytes.size()), &w, &h, &channels, 3);
    return ToLinear(data, w, h, why);
}

}  // namespace blobtex
