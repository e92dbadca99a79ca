// Decoding texture and environment files (PNG, JPEG, OpenEXR) into linear images.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "blobtex/attrib/image.h"

namespace blobtex {

// Decodes a PNG or JPEG (converting sRGB to linear) or an OpenEXR file (linear already; NaN and
// negative values become 0). On failure
// returns nullopt and sets *why (if given) to a short reason.
std::optional<Image> DecodeImageFile(const std::string& path, std::string* why = nullptr);
// The same for an image held in memory.
std::optional<Image> DecodeImageBytes(std::string_view bytes, std::string* why = nullptr);

}  // namespace blobtex
