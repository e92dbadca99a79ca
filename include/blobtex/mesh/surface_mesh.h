// A polygonized iso-surface with its appearance, as the mesh writers take it: shared vertices
// on the exact surface (positions, outward normals, eq.-3 colours) and triangles over them;
// optionally a baked colour atlas, with a (u, v) for every triangle corner (a vertex has one
// per face it belongs to, since each face has a tile of its own).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "blobtex/math/vec.h"

namespace blobtex {

struct TextureAtlas {
    int size = 0;            // square, size × size texels; 0: none
    std::vector<float> rgb;  // linear RGB, row by row from the top (v = 0)
    // Per triangle corner, cornerUv[3 t + c] for corner c of triangle t: texel-space position
    // divided by size, so (0, 0) is the image's top-left corner (glTF's convention).
    std::vector<std::array<float, 2>> cornerUv;
};

struct SurfaceMesh {
    std::vector<Vec3> positions;
    // Single precision, as every mesh format stores them (positions stay double until written,
    // so that the vertices' accuracy can be checked against the field).
    std::vector<glm::vec3> normals;  // unit, outward (along -∇F)
    std::vector<glm::vec3> colors;   // linear RGB: the renderer's eq.-3 blend at each vertex
    // Counter-clockwise seen from outside (the normal's side).
    std::vector<std::array<uint32_t, 3>> triangles;
    TextureAtlas atlas;
};

}  // namespace blobtex
