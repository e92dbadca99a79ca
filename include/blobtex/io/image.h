// Decoding texture files (PNG, JPEG) into linear images.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "blobtex/attrib/image.h"

namespace blobtex {

// Decodes a PNG or JPEG (anything stb_image reads) and converts sRGB to linear. On failure
// returns nullopt and sets *why (if given) to a short reason.
std::optional<Image> DecodeImageFile(const std::string& path, std::string* why = nullptr);
// The same for an image held in memory.
std::optional<Image> DecodeImageBytes(std::string_view bytes, std::string* why = nullptr);

}  // namespace blobtex
