// Polygonizing the iso-surface F = T on a lattice of cell h, in a sparse narrow band: only the
// lattice points that are corners of cells which can hold the surface are evaluated, so the
// cost grows with the surface's area, not the model's volume.
//
// The cells are grouped in aligned blocks of 8³ (OpenVDB's leaf nodes). An octree over the
// model's bounds classifies blocks by the compiled field's bounds over each one's ball: wholly
// outside (F < T), wholly inside (F > T: filled with inside tiles, never evaluated), or
// straddling. Only a straddling block's cells can hold a crossing; the corners of its cells
// (its own 8³ points and one layer of its upper neighbours') are evaluated exactly. Then
// OpenVDB's volumeToMesh extracts the polygons.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "blobtex/blobtree/compiled_field.h"

namespace blobtex {

// Lattice point (i, j, k) is the world point cell · (i, j, k).
struct NarrowBandPolygons {
    std::vector<Vec3> points;  // world space, on the lattice's cell edges (linear crossings)
    // Counter-clockwise seen from outside (F < T).
    std::vector<std::array<uint32_t, 4>> quads;
    std::vector<std::array<uint32_t, 3>> triangles;
};

struct NarrowBandStats {
    uint64_t blocksStraddling = 0;  // blocks of 8³ cells that can hold the surface
    uint64_t voxelsActive = 0;      // lattice points stored (the band)
    uint64_t pointsEvaluated = 0;   // lattice points where F was evaluated
    double secondsClassify = 0, secondsEvaluate = 0, secondsPolygonize = 0;
};

// The largest lattice accepted along any axis of the model's bounds (a stated bound, so that a
// typing slip cannot ask for 10¹² cells).
inline constexpr int MaxCellsAcross = 8192;

// `progress`, when set, is called with the fraction of blocks evaluated so far. Throws Error
// when the lattice across the model's bounds exceeds MaxCellsAcross.
NarrowBandPolygons PolygonizeNarrowBand(const CompiledField& field, double cell,
                                        NarrowBandStats* stats = nullptr,
                                        const std::function<void(double)>& progress = {});

}  // namespace blobtex
