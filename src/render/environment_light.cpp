#include "blobtex/render/environment_light.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "blobtex/core/memory_guard.h"

namespace blobtex {

namespace {

// The index i with cdf[i] ≤ x < cdf[i + 1] (cdf ascending from 0 to 1) and x's fraction within,
// found from the guide (guide[g] = the interval holding g/n) by a short walk: a binary search
// here was a twelfth of a sky-lit render, its branches unpredictable.
int FindInterval(const double* cdf, const int* guide, int n, double x, double& fraction) {
    int k = guide[std::clamp(static_cast<int>(x * n), 0, n - 1)];
    while (k + 1 < n && cdf[k + 1] <= x) ++k;
    const double width = cdf[k + 1] - cdf[k];
    fraction = width > 0 ? std::clamp((x - cdf[k]) / width, 0.0, 1.0) : 0.5;
    return k;
}

// For each g in [0, n), the interval of cdf (n intervals) that holds g/n.
std::vector<int> Guide(const double* cdf, int n) {
    std::vector<int> guide(n);
    int k = 0;
    for (int g = 0; g < n; ++g) {
        const double x = static_cast<double>(g) / n;
        while (k + 1 < n && cdf[k + 1] <= x) ++k;
        guide[g] = k;
    }
    return guide;
}

double Luminance(const Vec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

}  // namespace

EnvironmentLight::EnvironmentLight(const Sky& sky, bool aboveHorizonOnly) {
    if (sky.image) {
        width_ = sky.image->width;
        height_ = sky.image->height;
    } else {
        width_ = 128;
        height_ = 64;
    }
    // Per texel: radiance, weight, two cumulative sums and the probability, about 48 bytes.
    CheckMemoryFor(
        static_cast<uint64_t>(width_) * height_ * 48,
        "the sky's " + std::to_string(width_) + "×" + std::to_string(height_) + " sampling table");
    radiance_.resize(static_cast<size_t>(width_) * height_);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const size_t i = static_cast<size_t>(y) * width_ + x;
            if (sky.image) {
                const float* t = &sky.image->rgb[3 * i];
                radiance_[i] = sky.strength * Vec3(t[0], t[1], t[2]);
            } else {
                radiance_[i] = sky.strength * sky.Radiance(EquirectangularDirection(
                                                  (x + 0.5) / width_, (y + 0.5) / height_));
            }
        }
    // Texel weights: luminance × sin θ (the texel's solid angle), a little of the average mixed
    // in so that no direction with light has zero density.
    // Rows wholly below the horizon get no samples when the ground hides them (and no light,
    // which they would not have given through the ground anyway).
    const auto hidden = [&](int y) { return aboveHorizonOnly && 2 * y >= height_; };
    for (int y = 0; y < height_; ++y)
        if (hidden(y))
            for (int x = 0; x < width_; ++x)
                radiance_[static_cast<size_t>(y) * width_ + x] = Vec3(0);
    std::vector<double> weight(radiance_.size());
    double total = 0;
    for (int y = 0; y < height_; ++y) {
        const double sinTheta = std::sin(Pi * (y + 0.5) / height_);
        for (int x = 0; x < width_; ++x) {
            const size_t i = static_cast<size_t>(y) * width_ + x;
            weight[i] = Luminance(radiance_[i]) * sinTheta;
            total += weight[i];
        }
    }
    const double floor = total > 0 ? 1e-3 * total / static_cast<double>(weight.size()) : 1;
    for (int y = 0; y < height_; ++y) {
        if (hidden(y)) continue;
        const double sinTheta = std::sin(Pi * (y + 0.5) / height_);
        for (int x = 0; x < width_; ++x)
            weight[static_cast<size_t>(y) * width_ + x] += floor * sinTheta;
    }
    columnCdf_.assign(static_cast<size_t>(height_) * (width_ + 1), 0);
    rowCdf_.assign(static_cast<size_t>(height_) + 1, 0);
    std::vector<double> rowSum(height_, 0);
    for (int y = 0; y < height_; ++y) {
        double* cdf = &columnCdf_[static_cast<size_t>(y) * (width_ + 1)];
        for (int x = 0; x < width_; ++x)
            cdf[x + 1] = cdf[x] + weight[static_cast<size_t>(y) * width_ + x];
        rowSum[y] = cdf[width_];
        for (int x = 1; x <= width_; ++x)
            cdf[x] = rowSum[y] > 0 ? cdf[x] / rowSum[y] : x / double(width_);
        rowCdf_[y + 1] = rowCdf_[y] + rowSum[y];
    }
    const double sum = rowCdf_[height_];
    for (int y = 1; y <= height_; ++y)
        rowCdf_[y] = sum > 0 ? rowCdf_[y] / sum : y / double(height_);
    rowGuide_ = Guide(rowCdf_.data(), height_);
    columnGuide_.resize(static_cast<size_t>(height_) * width_);
    for (int y = 0; y < height_; ++y) {
        const std::vector<int> g =
            Guide(&columnCdf_[static_cast<size_t>(y) * (width_ + 1)], width_);
        std::copy(g.begin(), g.end(), columnGuide_.begin() + static_cast<long>(y) * width_);
    }
    texelProbability_.resize(weight.size());
    for (size_t i = 0; i < weight.size(); ++i) texelProbability_[i] = sum > 0 ? weight[i] / sum : 0;
}

LightSample EnvironmentLight::Sample(double u1, double u2) const {
    double fy, fx;
    const int y = FindInterval(rowCdf_.data(), rowGuide_.data(), height_, u2, fy);
    const size_t row = static_cast<size_t>(y);
    const int x =
        FindInterval(&columnCdf_[row * (width_ + 1)], &columnGuide_[row * width_], width_, u1, fx);
    LightSample s;
    s.direction = EquirectangularDirection((x + fx) / width_, (y + fy) / height_);
    s.distance = std::numeric_limits<double>::infinity();
    // Pdf(direction), from the texel already known (no trigonometry back to it).
    const double sinTheta = std::sqrt(std::max(0.0, 1 - s.direction.y * s.direction.y));
    const double pdf = sinTheta > 0 ? texelProbability_[static_cast<size_t>(y) * width_ + x] *
                                          width_ * height_ / (2 * Pi * Pi * sinTheta)
                                    : 0;
    s.radiance = pdf > 0 ? radiance_[static_cast<size_t>(y) * width_ + x] / (Pi * pdf) : Vec3(0);
    return s;
}

double EnvironmentLight::Pdf(const Vec3& direction) const {
    double u, v;
    EquirectangularUv(direction, u, v);
    const int x = std::clamp(static_cast<int>(u * width_), 0, width_ - 1);
    const int y = std::clamp(static_cast<int>(v * height_), 0, height_ - 1);
    // Uniform in (u, v) within a texel: dω = 2π² sin θ du dv, sin θ at the direction itself.
    const double sinTheta = std::sqrt(std::max(0.0, 1 - direction.y * direction.y));
    const double jacobian = 2 * Pi * Pi * sinTheta;
    return jacobian > 0 ? texelProbability_[static_cast<size_t>(y) * width_ + x] * width_ *
                              height_ / jacobian
                        : 0;
}

}  // namespace blobtex
