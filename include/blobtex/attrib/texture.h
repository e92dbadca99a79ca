// Textures as attributes (§4): a primitive's texture is looked up at its (u, v) and the colours
// are blended by eq. 3. Image textures are bilinear, wrap in u and clamp in v, with v = 0 at the
// image's bottom row and v = 1 at its top; `checker` alternates two colours over nu × nv cells;
// `uv` is the linear colour (u, v, 0), for debugging mappings; `stripes` alternates two colours
// `count` times per unit of u or v with soft edges; `noise` is fractal Perlin noise between two
// colours, solid noise evaluated in the (u, v) (u wrapped around a circle, so it is seamless)
// or, as an option, at the point in the primitive's own space.
#pragma once

#include <memory>
#include <string>

#include "blobtex/attrib/image.h"
#include "blobtex/attrib/mapping.h"
#include "blobtex/core/error.h"

namespace blobtex {

enum class TextureKind { File, Checker, Uv, Stripes, Noise };

struct TextureSpec {
    std::string name;
    TextureKind kind = TextureKind::Uv;
    std::string file;                         // resolved path (File)
    std::shared_ptr<const Image> image;       // decoded (File)
    int cellsU = 8, cellsV = 8;               // Checker
    Vec3 colors[2] = {Vec3(0.9), Vec3(0.1)};  // Checker, Stripes, Noise
    // Stripes: `count` per unit of u (axis 0) or v (axis 1); softness in (0, 1]: the colour is
    // c0 + (c1 - c0)(1 + clamp(cos 2π·count·x / softness, -1, 1))/2, a sinusoid at 1 and a
    // square wave as it tends to 0 — continuous, so blends of it are too.
    double count = 8;
    int axis = 1;
    double softness = 0.3;
    // Noise: `scale` features per unit (of v, of u's circle, or of object space), `octaves`
    // of fBm (lacunarity 2, gain 1/2), `contrast` stretching it about the middle.
    double scale = 4;
    int octaves = 4;
    double contrast = 1;
    bool objectSpace = false;
    FileLoc loc;
};

// An image's linear RGB at (u, down), both in [0, 1], down = 0 at the top row: bilinear between
// texel centres, u wrapping, down clamping (textures and equirectangular skies).
Vec3 SampleImage(const Image& img, double u, double down) noexcept;

// Linear RGB of the texture at (u, v); `objectPoint`, the point in the primitive's own space,
// is used by object-space noise only.
Vec3 SampleTexture(const TextureSpec& texture, Uv uv, const Vec3& objectPoint = Vec3(0)) noexcept;

}  // namespace blobtex
