// Writing meshes: glTF 2.0 (.glb binary, or .gltf JSON with its buffer embedded), PLY (binary)
// and Wavefront OBJ (with a .mtl), chosen by the extension.
//
// - Vertex colours: glTF COLOR_0 (linear, as glTF defines it); PLY `red green blue` and OBJ's
//   `v x y z r g b` (sRGB-encoded, as viewers of those formats show them).
// - The atlas: glTF TEXCOORD_0 and a pbrMetallicRoughness baseColorTexture (embedded in .glb,
//   a PNG beside a .gltf), OBJ `vt` and `map_Kd` (a PNG beside it); PLY carries none.
//   glTF multiplies COLOR_0 into the base colour, so with an atlas the vertex colours go into
//   the application attribute `_BLENDED_COLOR` instead of COLOR_0 (else they would count
//   twice); without one (--texture-size 0) they are COLOR_0.
// Every file is written under a temporary name and renamed; the PNG and .mtl first, so the
// main file never names a file that is not there.
#pragma once

#include <string>

#include "blobtex/mesh/surface_mesh.h"

namespace blobtex {

// The mesh formats by extension, for messages.
inline constexpr const char* MeshExtensions = ".glb, .gltf, .ply or .obj";

// Throws Error (bad usage) unless the extension is one of MeshExtensions.
void CheckMeshPath(const std::string& path);

// Throws Error for an unsupported extension or a mesh too large for the format, and
// std::runtime_error when writing fails. Takes the mesh (std::move it in): the glTF writer
// releases its arrays as it packs them.
void WriteMesh(const std::string& path, SurfaceMesh mesh);

}  // namespace blobtex
