// `blobtex mesh`: the scene's iso-surface as a textured triangle mesh. The narrow band is
// polygonized on a lattice (mesh/narrow_band.h), every vertex moved onto the exact surface
// with its analytic normal (mesh/vertex_projection.h), coloured by the renderer's own eq.-3
// blend of its primitives' textured colours, and the colour baked into an atlas
// (mesh/texture_atlas.h). Deterministic: the same bytes for any thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/core/stat_fields.h"
#include "blobtex/mesh/surface_mesh.h"
#include "blobtex/scene/scene.h"

namespace blobtex {

inline constexpr int AutoTextureSize = -1;
inline constexpr int AutoTextureSmallest = 1024, AutoTextureLargest = 4096;

struct MeshSettings {
    double cell = 0;       // lattice spacing in scene units; 0: from `resolution`
    int resolution = 256;  // cells across the surface's largest extent
    // The atlas's side in texels; 0: no atlas; AutoTextureSize: 1024, or larger (up to 4096)
    // when the faces need it for tiles of MinTileTexels.
    int textureSize = AutoTextureSize;
    int threads = 0;  // 0: all cores
    // Vertices whose cells hold a crease (CSG) placed on it by their cell's QEF
    // (mesh/sharp_features.h) instead of projected beside it.
    bool sharp = false;
    MappingMode mapping = MappingMode::Field;
    TrajectorySettings trajectory;
    AuxiliaryWeight auxiliaryWeight = AuxiliaryWeight::Linear;
    std::function<void(double)> progress;  // the fraction of the whole job done
};

// Vertices end within this fraction of a cell of the surface (|F − T| / |∇F|).
inline constexpr double VertexTolerance = 1e-7;

struct MeshStats {
    double cell = 0;
    double secondsTotal = 0, secondsBand = 0, secondsPolygonize = 0, secondsProjection = 0;
    double secondsColoring = 0, secondsBaking = 0;
    uint64_t blocksStraddling = 0, voxelsActive = 0, pointsEvaluated = 0;
    uint64_t vertices = 0, triangles = 0;
    uint64_t verticesBisected = 0;     // Newton failed; bisection along the gradient line
    uint64_t verticesUnconverged = 0;  // neither reached the tolerance
    uint64_t creaseVertices = 0;       // --sharp: vertices placed on creases
    double maxResidualCells = 0;       // the largest |F − T| / |∇F| / cell over the vertices
    int atlasSize = 0, atlasTile = 0;
    std::string atlasNote;  // why there is no atlas, when one was asked for
    MappingCounters mapping;
};

struct MeshResult {
    SurfaceMesh mesh;
    MeshStats stats;
};

// The lattice spacing `settings` ask for on this field: `cell`, or the surface's largest extent
// (found on a coarse lattice) over `resolution`. Throws Error when the model has no surface.
double MeshCell(const CompiledField& field, const MeshSettings& settings);

// Throws Error for an empty surface and for a lattice beyond MaxCellsAcross.
MeshResult BuildMesh(const Scene& scene, const MeshSettings& settings);

// The statistics by name, as `mesh --stats` reports them (core/stat_fields.h); the atlas note
// only when there is one.
StatFields FieldsOf(const MeshStats& stats);

}  // namespace blobtex
