#include "blobtex/attrib/texture.h"

#include <algorithm>
#include <cmath>

namespace blobtex {

namespace {
Vec3 Texel(const Image& img, int x, int y) {
    const size_t i = 3 * (static_cast<size_t>(y) * img.width + x);
    return {img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]};
}
}  // namespace

Vec3 SampleImage(const Image& img, double u, double down) noexcept {
    // Texel centres at (i + 0.5)/w; u wraps, the row clamps.
    const double x = (u - std::floor(u)) * img.width - 0.5;
    const double y = std::clamp(down, 0.0, 1.0) * img.height - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const double ax = x - fx, ay = y - fy;
    const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
    auto wrapX = [&](int i) { return ((i % img.width) + img.width) % img.width; };
    auto clampY = [&](int j) { return std::clamp(j, 0, img.height - 1); };
    const Vec3 top =
        (1 - ax) * Texel(img, wrapX(x0), clampY(y0)) + ax * Texel(img, wrapX(x0 + 1), clampY(y0));
    const Vec3 bottom = (1 - ax) * Texel(img, wrapX(x0), clampY(y0 + 1)) +
                        ax * Texel(img, wrapX(x0 + 1), clampY(y0 + 1));
    return (1 - ay) * top + ay * bottom;
}

Vec3 SampleTexture(const TextureSpec& t, Uv uv) noexcept {
    switch (t.kind) {
        case TextureKind::Uv:  // wrapped and clamped like an image (placement moves uv out)
            return {uv.u - std::floor(uv.u), std::clamp(uv.v, 0.0, 1.0), 0};
        case TextureKind::Checker: {
            const long iu = static_cast<long>(std::floor(uv.u * t.cellsU));
            const long iv =
                static_cast<long>(std::floor(std::clamp(uv.v, 0.0, 1.0 - 1e-12) * t.cellsV));
            return t.colors[(iu + iv) & 1];
        }
        case TextureKind::File:
            return SampleImage(*t.image, uv.u, 1 - uv.v);  // v = 1 is the top row
    }
    return Vec3(0);
}

}  // namespace blobtex
