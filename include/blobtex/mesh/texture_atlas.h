// Baking the surface's colour into a texture atlas, so that detail finer than the mesh's faces
// survives export: every face (a quad, or a lone triangle) gets a square tile of its own, laid
// out row by row. A tile's inner texels cover the face; a gutter of one texel around them holds
// the surface's colour just beyond the face's edges (where its neighbours are), so bilinear
// filtering across a tile's edge blends colours of the surface, never of another tile.
//
// A texel's colour is the surface's at the point it shows: the point of the face's triangle
// that the (u, v) interpolation of a GPU puts there, moved onto the exact surface.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "blobtex/mesh/surface_mesh.h"

namespace blobtex {

// A face of the polygonized surface: a quad (corners counter-clockwise) split into two
// triangles along one diagonal, or a triangle (corner 3 unused).
struct AtlasFace {
    std::array<uint32_t, 4> corners{};
    bool isQuad = true;
    bool splitAlong02 = true;  // quads: triangles (0, 1, 2), (0, 2, 3); else (0, 1, 3), (1, 2, 3)
};

struct AtlasLayout {
    int size = 0;  // the atlas is size × size texels
    int tile = 0;  // texels per tile side, gutter included
    int tilesPerRow = 0;
};

// The smallest tile layout of `faces` tiles in a requestedSize² atlas: tiles as large as fit,
// at least MinTileTexels (one inner texel per side would show nothing between the corners), the
// atlas shrunk to the rows it uses. Empty (with `why`) when they do not fit.
inline constexpr int MinTileTexels = 4;
std::optional<AtlasLayout> LayOutAtlas(size_t faces, int requestedSize, std::string* why);

// The face's triangles, counter-clockwise as its corners: two for a quad, one for a triangle.
void AppendFaceTriangles(const AtlasFace& face, std::vector<std::array<uint32_t, 3>>& out);

// The colours of the surface at the points of one face's tile (points on the face, within a
// texel of it; colours[i] for points[i]): the caller moves each onto the surface and colours it,
// sharing what the points of one face share.
using ShadeFacePoints =
    std::function<void(const std::vector<Vec3>& points, std::vector<Vec3>& colours)>;

// Fills mesh.atlas: cornerUv for mesh.triangles (which must be AppendFaceTriangles of the faces,
// in order) and the texels, each the colour `shade` gives its face point. Runs in parallel over
// tile rows; `progress`, when set, gets the fraction of rows done.
void BakeAtlas(const AtlasLayout& layout, const std::vector<AtlasFace>& faces,
               const ShadeFacePoints& shade, SurfaceMesh& mesh,
               const std::function<void(double)>& progress = {});

}  // namespace blobtex
