// The textures against their definitions: images' bilinear look-up (wrapping in u, clamping
// rows), stripes' closed form and slope bound, noise's seamlessness in u, range and continuity.
#include "blobtex/attrib/texture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace blobtex {
namespace {

// A 5×3 image whose texel (i, j) is (i, j, i·j), so that every look-up is checkable by hand.
Image Ramp() {
    Image img;
    img.width = 5;
    img.height = 3;
    for (int j = 0; j < img.height; ++j)
        for (int i = 0; i < img.width; ++i)
            for (int c : {i, j, i * j}) img.rgb.push_back(static_cast<float>(c));
    return img;
}

// The bilinear look-up by its definition: texel centres at (i + 1/2)/w, columns taken modulo
// w, rows clamped.
Vec3 BilinearByDefinition(const Image& img, double u, double down) {
    const double x = u * img.width - 0.5, y = down * img.height - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const auto texel = [&](double i, double j) {
        const int col = static_cast<int>(std::fmod(std::fmod(i, img.width) + img.width, img.width));
        const int row = static_cast<int>(std::clamp(j, 0.0, img.height - 1.0));
        const size_t k = 3 * (static_cast<size_t>(row) * img.width + col);
        return Vec3(img.rgb[k], img.rgb[k + 1], img.rgb[k + 2]);
    };
    const double ax = x - fx, ay = std::clamp(y, -0.5, img.height - 0.5) - fy;
    return (1 - ay) * ((1 - ax) * texel(fx, fy) + ax * texel(fx + 1, fy)) +
           ay * ((1 - ax) * texel(fx, fy + 1) + ax * texel(fx + 1, fy + 1));
}

TEST(ImageTexture, IsBilinearBetweenTexelCentresWrappingInUAndClampingRows) {
    const Image img = Ramp();
    // At a texel's centre, the texel.
    const Vec3 centre = SampleImage(img, 3.5 / 5, 1.5 / 3);
    EXPECT_NEAR(glm::length(centre - Vec3(3, 1, 3)), 0, 1e-12);
    // Across the seam: a quarter texel left of u = 0 is 3/4 of the last column and 1/4 of the
    // first; u and u + 2 look up the same.
    const Vec3 seam = SampleImage(img, -0.05, 0.5);
    EXPECT_NEAR(glm::length(seam - Vec3(0.75 * 4, 1, 0.75 * 4)), 0, 1e-12);
    EXPECT_NEAR(glm::length(SampleImage(img, 1.95, 0.5) - seam), 0, 1e-12);
    // Rows clamp: above the first centre and below the last, the edge rows.
    EXPECT_NEAR(glm::length(SampleImage(img, 0.5, 0.0) - Vec3(2, 0, 0)), 0, 1e-12);
    EXPECT_NEAR(glm::length(SampleImage(img, 0.5, 1.0) - Vec3(2, 2, 4)), 0, 1e-12);
    // Everywhere on a fine grid, u from -2 to 2 and down beyond [0, 1] (clamped), as defined.
    for (int a = -400; a <= 400; ++a)
        for (int b = -10; b <= 70; ++b) {
            const double u = a / 200.0 + 1e-7, down = b / 60.0;
            const Vec3 got = SampleImage(img, u, down);
            const Vec3 want = BilinearByDefinition(img, u, std::clamp(down, 0.0, 1.0));
            ASSERT_NEAR(glm::length(got - want), 0, 1e-9) << "u " << u << " down " << down;
        }
    // Non-finite coordinates give a finite colour (never a read outside the image).
    for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
        EXPECT_TRUE(IsFinite(SampleImage(img, bad, 0.5)));
        EXPECT_TRUE(IsFinite(SampleImage(img, 0.5, bad)));
    }
}

TextureSpec Stripes(double count, double softness, int axis) {
    TextureSpec t;
    t.kind = TextureKind::Stripes;
    t.count = count;
    t.softness = softness;
    t.axis = axis;
    t.colors[0] = Vec3(0.1, 0.2, 0.3);
    t.colors[1] = Vec3(0.9, 0.6, 0.3);
    return t;
}

TEST(StripesTexture, IsTheClippedCosineOfItsCoordinate) {
    for (const int axis : {0, 1}) {
        const TextureSpec t = Stripes(5, 1, axis);
        for (int i = 0; i <= 100; ++i) {
            const double x = i / 100.0, other = 0.37;
            const Uv uv = axis == 0 ? Uv{x, other} : Uv{other, x};
            const double s = 0.5 * (1 + std::cos(2 * Pi * 5 * x));  // softness 1: a sinusoid
            const Vec3 expected = t.colors[0] + s * (t.colors[1] - t.colors[0]);
            EXPECT_LT(glm::length(SampleTexture(t, uv) - expected), 1e-12) << x;
        }
    }
    // Soft edges: at stripe centres the pure colours, between them the midpoint.
    const TextureSpec sharp = Stripes(4, 0.2, 1);
    EXPECT_EQ(SampleTexture(sharp, {0.3, 0.0}), sharp.colors[1]);
    EXPECT_EQ(SampleTexture(sharp, {0.3, 0.125}), sharp.colors[0]);
    EXPECT_LT(glm::length(SampleTexture(sharp, {0.3, 0.0625}) -
                          0.5 * (sharp.colors[0] + sharp.colors[1])),
              1e-12);
}

TEST(StripesTexture, SlopeIsBoundedByCountOverSoftness) {
    // |dC/dx| ≤ π·count·|c1 - c0| / softness: continuous, so eq.-3 blends of it are too.
    const TextureSpec t = Stripes(6, 0.25, 1);
    const double bound = Pi * 6 * glm::length(t.colors[1] - t.colors[0]) / 0.25;
    const double h = 1e-5;
    double steepest = 0;
    for (int i = 0; i < 20000; ++i) {
        const double v = i / 20000.0;
        const double slope =
            glm::length(SampleTexture(t, {0.5, v + h}) - SampleTexture(t, {0.5, v})) / h;
        steepest = std::max(steepest, slope);
    }
    EXPECT_LE(steepest, bound * (1 + 1e-3));
    EXPECT_GT(steepest, 0.9 * bound);  // and it is reached: the edges are as sharp as asked
}

TEST(NoiseTexture, IsSeamlessInUWithinItsColoursAndContinuous) {
    TextureSpec t;
    t.kind = TextureKind::Noise;
    t.scale = 6;
    t.colors[0] = Vec3(0.2, 0.1, 0.05);
    t.colors[1] = Vec3(0.8, 0.7, 0.6);
    double lo = 1, hi = 0, steepest = 0;
    for (int j = 0; j <= 40; ++j) {
        const double v = j / 40.0;
        EXPECT_LT(glm::length(SampleTexture(t, {0, v}) - SampleTexture(t, {1, v})), 1e-6) << v;
        for (int i = 0; i < 200; ++i) {
            const double u = i / 200.0;
            const Vec3 c = SampleTexture(t, {u, v});
            // On the segment between the two colours.
            const double s = (c.x - t.colors[0].x) / (t.colors[1].x - t.colors[0].x);
            EXPECT_LT(glm::length(c - (t.colors[0] + s * (t.colors[1] - t.colors[0]))), 1e-6);
            lo = std::min(lo, s);
            hi = std::max(hi, s);
            const double h = 1e-4;
            steepest = std::max(steepest, glm::length(SampleTexture(t, {u + h, v}) - c) / h);
        }
    }
    EXPECT_GE(lo, 0.0);
    EXPECT_LE(hi, 1.0);
    EXPECT_GT(hi - lo, 0.3);    // it varies
    EXPECT_LT(steepest, 60.0);  // and smoothly: no jumps between neighbouring samples
}

TEST(NoiseTexture, InObjectSpaceFollowsThePointNotTheUv) {
    TextureSpec t;
    t.kind = TextureKind::Noise;
    t.objectSpace = true;
    t.scale = 3;
    const Vec3 p(0.3, -0.7, 1.1);
    EXPECT_EQ(SampleTexture(t, {0.1, 0.2}, p), SampleTexture(t, {0.8, 0.9}, p));
    int differ = 0;
    for (int i = 1; i <= 10; ++i)
        differ += glm::length(SampleTexture(t, {0.1, 0.2}, p + Vec3(0.13 * i, 0, 0)) -
                              SampleTexture(t, {0.1, 0.2}, p)) > 1e-3;
    EXPECT_GE(differ, 8);
}

}  // namespace
}  // namespace blobtex
