// Textures as attributes (§4): a primitive's texture is looked up at its (u, v) and the colours
// are blended by eq. 3. Image textures are bilinear, wrap in u and clamp in v, with v = 0 at the
// image's bottom row and v = 1 at its top; `checker` alternates two colours over nu × nv cells;
// `uv` is the linear colour (u, v, 0), for debugging mappings.
#pragma once

#include <memory>
#include <string>

#include "blobtex/attrib/image.h"
#include "blobtex/attrib/mapping.h"
#include "blobtex/core/error.h"

namespace blobtex {

enum class TextureKind { File, Checker, Uv };

struct TextureSpec {
    std::string name;
    TextureKind kind = TextureKind::Uv;
    std::string file;                    // resolved path (File)
    std::shared_ptr<const Image> image;  // decoded (File)
    int cellsU = 8, cellsV = 8;          // Checker
    Vec3 colors[2] = {Vec3(0.9), Vec3(0.1)};
    FileLoc loc;
};

// An image's linear RGB at (u, down), both in [0, 1], down = 0 at the top row: bilinear between
// texel centres, u wrapping, down clamping (textures and equirectangular skies).
Vec3 SampleImage(const Image& img, double u, double down) noexcept;

// Linear RGB of the texture at (u, v).
Vec3 SampleTexture(const TextureSpec& texture, Uv uv) noexcept;

}  // namespace blobtex
