#include "blobtex/attrib/texture.h"

#define STB_PERLIN_IMPLEMENTATION
#include <stb_perlin.h>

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
    const int w = img.width, h = img.height;
    const double x = (u - std::floor(u)) * w - 0.5;
    const double y = std::clamp(down, 0.0, 1.0) * h - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    // For finite coordinates x lies in [-0.5, w - 0.5] and y in [-0.5, h - 0.5], so a column
    // wraps by one compare (the remainders this replaces were four integer divisions); NaNs
    // and infinities take the first texel.
    const bool inX = fx >= -1 && fx < w, inY = fy >= -1 && fy < h;
    const double ax = inX ? x - fx : 0, ay = inY ? y - fy : 0;
    int x0 = inX ? static_cast<int>(fx) : 0;
    if (x0 < 0) x0 += w;
    const int x1 = x0 + 1 == w ? 0 : x0 + 1;
    const int yi = inY ? static_cast<int>(fy) : 0;
    const int y0 = std::max(yi, 0), y1 = std::min(yi + 1, h - 1);
    const Vec3 top = (1 - ax) * Texel(img, x0, y0) + ax * Texel(img, x1, y0);
    const Vec3 bottom = (1 - ax) * Texel(img, x0, y1) + ax * Texel(img, x1, y1);
    return (1 - ay) * top + ay * bottom;
}

namespace {
// Fractal noise (fBm) at p, mapped from about [-1, 1] to [0, 1] and stretched by `contrast`.
double NoiseAt(const TextureSpec& t, const Vec3& p) noexcept {
    const double n = stb_perlin_fbm_noise3(static_cast<float>(p.x), static_cast<float>(p.y),
                                           static_cast<float>(p.z), 2.0f, 0.5f, t.octaves);
    return std::clamp(0.5 + 0.5 * t.contrast * n, 0.0, 1.0);
}
}  // namespace

Vec3 SampleTexture(const TextureSpec& t, Uv uv, const Vec3& objectPoint) noexcept {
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
        case TextureKind::Stripes: {
            const double x = t.axis == 0 ? uv.u : uv.v;
            const double c = std::clamp(std::cos(2 * Pi * t.count * x) / t.softness, -1.0, 1.0);
            return t.colors[0] + (t.colors[1] - t.colors[0]) * (0.5 * (1 + c));
        }
        case TextureKind::Noise: {
            // u around a circle of circumference `scale`: the same noise at u = 0 and u = 1.
            const double r = t.scale / (2 * Pi), a = 2 * Pi * uv.u;
            const Vec3 p = t.objectSpace ? t.scale * objectPoint
                                         : Vec3(r * std::cos(a), r * std::sin(a), t.scale * uv.v);
            return t.colors[0] + (t.colors[1] - t.colors[0]) * NoiseAt(t, p);
        }
    }
    return Vec3(0);
}

}  // namespace blobtex
