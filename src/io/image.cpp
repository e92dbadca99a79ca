#include "blobtex/io/image.h"

#include <ImfRgbaFile.h>
#include <ImfStdIO.h>
#include <stb_image.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "blobtex/core/memory_guard.h"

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
        // stb may give no reason (an empty one for a file cut short after its header).
        const char* reason = stbi_failure_reason();
        if (why) *why = reason && *reason ? reason : "corrupt or truncated image data";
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

// Only PNG, JPEG and OpenEXR are image formats here (stb reads more, each one more way for a
// file to go wrong), and at most 2^26 pixels (3 floats each: 768 MiB): a header may claim any
// size.
constexpr long long MaxImagePixels = 1LL << 26;

namespace {
// An OpenEXR image (linear already): its RGB, with what is not a finite non-negative radiance
// (NaN, negative, infinite) made 0 or at most MaxRadiance.
std::optional<Image> DecodeExr(std::string_view bytes, std::string* why) {
    constexpr float MaxRadiance = 1e6f;
    try {
        Imf::StdISStream stream;
        stream.str(std::string(bytes));
        Imf::RgbaInputFile file(stream);
        const Imath::Box2i window = file.dataWindow();
        const long long w = static_cast<long long>(window.max.x) - window.min.x + 1,
                        h = static_cast<long long>(window.max.y) - window.min.y + 1;
        if (w <= 0 || h <= 0 || w * h > MaxImagePixels) {
            if (why) *why = "larger than 2^26 pixels";
            return std::nullopt;
        }
        const uint64_t needed =
            static_cast<uint64_t>(w * h) * (sizeof(Imf::Rgba) + 3 * sizeof(float));
        if (const std::optional<std::string> shortfall = MemoryShortfall(needed)) {
            if (why)
                *why = "a " + std::to_string(w) + "×" + std::to_string(h) + " image " + *shortfall;
            return std::nullopt;
        }
        std::vector<Imf::Rgba> pixels(static_cast<size_t>(w * h));
        file.setFrameBuffer(pixels.data() - window.min.x - window.min.y * w, 1,
                            static_cast<size_t>(w));
        file.readPixels(window.min.y, window.max.y);
        Image img;
        img.width = static_cast<int>(w);
        img.height = static_cast<int>(h);
        img.rgb.resize(pixels.size() * 3);
        const auto clean = [&](float v) {
            return std::isnan(v) || v < 0 ? 0.0f : std::min(v, MaxRadiance);
        };
        for (size_t i = 0; i < pixels.size(); ++i) {
            img.rgb[3 * i] = clean(pixels[i].r);
            img.rgb[3 * i + 1] = clean(pixels[i].g);
            img.rgb[3 * i + 2] = clean(pixels[i].b);
        }
        return img;
    } catch (const std::exception& e) {
        if (why) *why = std::string("not a readable OpenEXR file (") + e.what() + ")";
        return std::nullopt;
    }
}
}  // namespace

std::optional<Image> DecodeImageBytes(std::string_view bytes, std::string* why) {
    const auto fail = [&](const char* reason) -> std::optional<Image> {
        if (why) *why = reason;
        return std::nullopt;
    };
    if (bytes.substr(0, 4) == std::string_view("\x76\x2f\x31\x01", 4)) return DecodeExr(bytes, why);
    const bool png = bytes.substr(0, 8) == std::string_view("\x89PNG\r\n\x1a\n", 8);
    const bool jpeg = bytes.substr(0, 3) == std::string_view("\xff\xd8\xff", 3);
    if (!png && !jpeg) return fail("not a PNG, JPEG or OpenEXR file");
    if (bytes.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
        return fail("larger than 2 GiB");
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const int size = static_cast<int>(bytes.size());
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(data, size, &w, &h, &channels))
        return fail(stbi_failure_reason() ? stbi_failure_reason() : "unreadable header");
    if (w <= 0 || h <= 0 || static_cast<long long>(w) * h > MaxImagePixels)
        return fail("larger than 2^26 pixels");
    // Decoded bytes and linear floats side by side while converting.
    const uint64_t decodedBytes = static_cast<uint64_t>(w) * h * 3 * (1 + sizeof(float));
    if (const std::optional<std::string> shortfall = MemoryShortfall(decodedBytes)) {
        if (why) *why = "a " + std::to_string(w) + "×" + std::to_string(h) + " image " + *shortfall;
        return std::nullopt;
    }
    // (The load comes first: w and h are only set once it has run.)
    unsigned char* pixels = stbi_load_from_memory(data, size, &w, &h, &channels, 3);
    return ToLinear(pixels, w, h, why);
}

std::optional<Image> DecodeImageFile(const std::string& path, std::string* why) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        if (why) *why = "not a regular file";
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (why) *why = "cannot open";
        return std::nullopt;
    }
    std::ostringstream buf;
    buf << in.rdbuf();
    return DecodeImageBytes(buf.str(), why);
}

}  // namespace blobtex
