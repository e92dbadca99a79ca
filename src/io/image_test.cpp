// The sRGB transfer curve (IEC 61966-2-1), written out here in double precision: the decoder
// and the 8-bit encoder follow it at every level, mid-tones included, and round-trip.
#include "blobtex/io/image.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/io/image_output.h"

namespace blobtex {
namespace {

double ReferenceDecode(double e) {
    return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}
double ReferenceEncode(double l) {
    return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
}

TEST(Srgb, DecodingFollowsTheStandardCurveAtEveryLevel) {
    for (int b = 0; b < 256; ++b)
        EXPECT_NEAR(SrgbToLinear(b / 255.0f), ReferenceDecode(b / 255.0), 2e-6) << "level " << b;
    // Mid-grey: level 128 is 21.6% linear, not 50% (nor 21.8%, a 2.2 power).
    EXPECT_NEAR(SrgbToLinear(128 / 255.0f), 0.2158605, 1e-6);
}

TEST(Srgb, EncodingRoundTripsEveryLevelAndRoundsToNearest) {
    for (int b = 0; b < 256; ++b) {
        EXPECT_EQ(EncodeSrgb8(static_cast<float>(ReferenceDecode(b / 255.0))), b) << "level " << b;
        EXPECT_NEAR(LinearToSrgb(static_cast<float>(ReferenceDecode(b / 255.0))), b / 255.0, 2e-6)
            << "level " << b;
    }
    for (double l : {0.001, 0.01, 0.05, 0.18, 0.2, 0.5, 0.75, 0.9})
        EXPECT_EQ(EncodeSrgb8(static_cast<float>(l)), std::lround(255 * ReferenceEncode(l)))
            << "linear " << l;
    // Out of range and not finite: clamped, never NaN.
    EXPECT_EQ(EncodeSrgb8(-1.0f), 0);
    EXPECT_EQ(EncodeSrgb8(7.0f), 255);
    EXPECT_EQ(EncodeSrgb8(std::nanf("")), 0);
}

// Texture files are PNG or JPEG, and no larger than 2^26 pixels whatever their header claims:
// fuzzing found a few bytes another stb format read as an image too big to convert in time.
TEST(DecodeImage, RefusesOtherFormatsAndHugeHeadersBeforeDecoding) {
    std::string why;
    const std::string fuzzed("\0{\0\n1,5.,  \0 2X.,  \xff", 20);
    EXPECT_FALSE(DecodeImageBytes(fuzzed, &why));
    EXPECT_EQ(why, "not a PNG, JPEG or OpenEXR file");
    // A PNG signature and an IHDR chunk claiming 9000 × 9000 pixels (stb reads no CRC).
    std::string png("\x89PNG\r\n\x1a\n", 8);
    png += std::string("\0\0\0\x0dIHDR", 8);
    png += std::string("\0\0\x23\x28\0\0\x23\x28\x08\x02\0\0\0", 13);
    png += std::string("\0\0\0\0", 4);
    EXPECT_FALSE(DecodeImageBytes(png, &why));
    EXPECT_EQ(why, "larger than 2^26 pixels");
}

// A PNG cut short after its header (64 × 64, no pixel data) is refused with a reason: stb gives
// an empty one, which made the message end in ": " and nothing.
TEST(DecodeImage, ATruncatedFileSaysWhy) {
    std::string png("\x89PNG\r\n\x1a\n", 8);
    png += std::string("\0\0\0\x0dIHDR", 8);
    png += std::string("\0\0\0\x40\0\0\0\x40\x08\x02\0\0\0", 13);
    png += std::string("\0\0\0\0", 4);
    std::string why;
    EXPECT_FALSE(DecodeImageBytes(png, &why));
    EXPECT_FALSE(why.empty());
}

}  // namespace
}  // namespace blobtex
