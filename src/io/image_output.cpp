#include "blobtex/io/image_output.h"

#include <ImfRgbaFile.h>
#include <stb_image_write.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "blobtex/core/error.h"
#include "blobtex/io/atomic_file.h"
#include "blobtex/io/file_extension.h"
#include "blobtex/io/image.h"

namespace blobtex {

unsigned char EncodeSrgb8(float linear) {
    const float v = LinearToSrgb(std::clamp(std::isfinite(linear) ? linear : 0.0f, 0.0f, 1.0f));
    return static_cast<unsigned char>(std::clamp(std::lround(v * 255.0f), 0L, 255L));
}

std::vector<unsigned char> EncodeImagePng(int width, int height,
                                          const std::vector<float>& linearRgb) {
    std::vector<unsigned char> bytes(linearRgb.size());
    for (size_t i = 0; i < linearRgb.size(); ++i) bytes[i] = EncodeSrgb8(linearRgb[i]);
    std::vector<unsigned char> png;
    const auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<unsigned char>*>(context);
        const auto* b = static_cast<const unsigned char*>(data);
        out->insert(out->end(), b, b + size);
    };
    if (!stbi_write_png_to_func(append, &png, width, height, 3, bytes.data(), 3 * width))
        throw std::runtime_error("cannot encode a PNG image");
    return png;
}

namespace {

void WritePng(const std::string& path, int width, int height, const std::vector<float>& rgb) {
    std::vector<unsigned char> bytes(rgb.size());
    for (size_t i = 0; i < rgb.size(); ++i) bytes[i] = EncodeSrgb8(rgb[i]);
    if (!stbi_write_png(path.c_str(), width, height, 3, bytes.data(), 3 * width))
        throw std::runtime_error("cannot write PNG " + path);
}

void WriteExr(const std::string& path, int width, int height, const std::vector<float>& rgb) {
    std::vector<Imf::Rgba> pixels(static_cast<size_t>(width) * height);
    for (size_t i = 0; i < pixels.size(); ++i)
        pixels[i] = Imf::Rgba(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2], 1.0f);
    Imf::RgbaOutputFile file(path.c_str(), width, height, Imf::WRITE_RGBA);
    file.setFrameBuffer(pixels.data(), 1, static_cast<size_t>(width));
    file.writePixels(height);
}

}  // namespace

void WriteImage(const std::string& path, int width, int height, const std::vector<float>& rgb) {
    const std::string ext = LowercaseExtension(path);
    if (ext != ".png" && ext != ".exr")
        throw Error(FileLoc{path}, "unsupported image type '" + ext + "': expected .png or .exr");
    WriteAtomically(path, [&](const std::string& tmp) {
        if (ext == ".png") {
            WritePng(tmp, width, height, rgb);
        } else {
            WriteExr(tmp, width, height, rgb);
        }
    });
}

}  // namespace blobtex
