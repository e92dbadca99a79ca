#include "blobtex/mesh/texture_atlas.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <mutex>

namespace blobtex {

namespace {

struct Param {
    double s = 0, t = 0;
};

// The face's triangles as corner numbers, with each corner's (s, t) in the tile's square.
struct FaceTriangle {
    std::array<int, 3> corners;
    std::array<Param, 3> params;
};

int FaceTriangles(const AtlasFace& face, std::array<FaceTriangle, 2>& out) {
    if (!face.isQuad) {
        out[0] = {{0, 1, 2}, {{{0, 0}, {1, 0}, {0, 1}}}};
        return 1;
    }
    if (face.splitAlong02) {
        out[0] = {{0, 1, 2}, {{{0, 0}, {1, 0}, {1, 1}}}};
        out[1] = {{0, 2, 3}, {{{0, 0}, {1, 1}, {0, 1}}}};
    } else {
        out[0] = {{0, 1, 3}, {{{0, 0}, {1, 0}, {0, 1}}}};
        out[1] = {{1, 2, 3}, {{{1, 0}, {1, 1}, {0, 1}}}};
    }
    return 2;
}

// The point at (s, t) of the face, interpolated linearly over the triangle that holds (s, t)
// as a GPU interpolates (u, v) (outside the square: the nearest triangle's plane, extended).
Vec3 FacePoint(const AtlasFace& face, const std::vector<Vec3>& positions, double s, double t) {
    const Vec3& v0 = positions[face.corners[0]];
    const Vec3& v1 = positions[face.corners[1]];
    const Vec3& v2 = positions[face.corners[2]];
    if (!face.isQuad) return v0 + s * (v1 - v0) + t * (v2 - v0);
    const Vec3& v3 = positions[face.corners[3]];
    if (face.splitAlong02)
        return s >= t ? v0 + s * (v1 - v0) + t * (v2 - v1) : v0 + s * (v2 - v3) + t * (v3 - v0);
    return s + t <= 1 ? v0 + s * (v1 - v0) + t * (v3 - v0)
                      : v2 + (1 - s) * (v3 - v2) + (1 - t) * (v1 - v2);
}

}  // namespace

std::optional<AtlasLayout> LayOutAtlas(size_t faces, int requestedSize, std::string* why) {
    if (faces == 0 || requestedSize <= 0) return std::nullopt;
    const auto perRow = static_cast<int64_t>(std::ceil(std::sqrt(static_cast<double>(faces))));
    const int64_t tile = requestedSize / perRow;
    if (tile < MinTileTexels) {
        if (why)
            *why = std::to_string(faces) + " faces need tiles of at least " +
                   std::to_string(MinTileTexels) + "×" + std::to_string(MinTileTexels) +
                   " texels: an atlas of " + std::to_string(perRow * MinTileTexels) +
                   " texels square, more than the " + std::to_string(requestedSize) +
                   " of the atlas asked for (--texture-size)";
        return std::nullopt;
    }
    const int64_t rows = (static_cast<int64_t>(faces) + perRow - 1) / perRow;
    AtlasLayout layout;
    layout.tile = static_cast<int>(tile);
    layout.tilesPerRow = static_cast<int>(perRow);
    // Square, as many texels as the rows need (a square texture suits every viewer).
    layout.size = static_cast<int>(std::max(rows, perRow) * tile);
    return layout;
}

void AppendFaceTriangles(const AtlasFace& face, std::vector<std::array<uint32_t, 3>>& out) {
    std::array<FaceTriangle, 2> triangles;
    const int n = FaceTriangles(face, triangles);
    for (int i = 0; i < n; ++i)
        out.push_back({face.corners[triangles[i].corners[0]], face.corners[triangles[i].corners[1]],
                       face.corners[triangles[i].corners[2]]});
}

void BakeAtlas(const AtlasLayout& layout, const std::vector<AtlasFace>& faces,
               const ShadeFacePoints& shade, SurfaceMesh& mesh,
               const std::function<void(double)>& progress) {
    TextureAtlas& atlas = mesh.atlas;
    atlas.size = layout.size;
    atlas.rgb.assign(static_cast<size_t>(layout.size) * layout.size * 3, 0.0f);
    atlas.cornerUv.clear();
    atlas.cornerUv.reserve(mesh.triangles.size() * 3);
    const int inner = layout.tile - 2;  // the gutter is one texel wide
    const auto tileOrigin = [&](size_t f) {
        return std::array<int64_t, 2>{static_cast<int64_t>(f % layout.tilesPerRow) * layout.tile,
                                      static_cast<int64_t>(f / layout.tilesPerRow) * layout.tile};
    };
    for (size_t f = 0; f < faces.size(); ++f) {
        const auto [x0, y0] = tileOrigin(f);
        std::array<FaceTriangle, 2> triangles;
        const int n = FaceTriangles(faces[f], triangles);
        for (int i = 0; i < n; ++i)
            for (const Param& c : triangles[i].params)
                atlas.cornerUv.push_back(
                    {static_cast<float>((x0 + 1 + c.s * inner) / layout.size),
                     static_cast<float>((y0 + 1 + c.t * inner) / layout.size)});
    }
    const size_t rows = (faces.size() + layout.tilesPerRow - 1) / layout.tilesPerRow;
    std::atomic<size_t> done{0};
    std::mutex progressMutex;
    tbb::parallel_for(size_t{0}, rows, [&](size_t row) {
        const size_t end = std::min(faces.size(), (row + 1) * layout.tilesPerRow);
        std::vector<Vec3> points, colours;
        for (size_t f = row * layout.tilesPerRow; f < end; ++f) {
            const auto [x0, y0] = tileOrigin(f);
            points.clear();
            for (int b = -1; b <= inner; ++b)
                for (int a = -1; a <= inner; ++a)
                    points.push_back(
                        FacePoint(faces[f], mesh.positions, (a + 0.5) / inner, (b + 0.5) / inner));
            colours.resize(points.size());
            shade(points, colours);
            size_t i = 0;
            for (int b = -1; b <= inner; ++b)
                for (int a = -1; a <= inner; ++a, ++i) {
                    const size_t texel =
                        (static_cast<size_t>(y0 + 1 + b) * layout.size + (x0 + 1 + a)) * 3;
                    for (int k = 0; k < 3; ++k)
                        atlas.rgb[texel + k] = static_cast<float>(colours[i][k]);
                }
        }
        const size_t finished = ++done;
        if (progress && progressMutex.try_lock()) {
            progress(static_cast<double>(finished) / static_cast<double>(rows));
            progressMutex.unlock();
        }
    });
}

}  // namespace blobtex
