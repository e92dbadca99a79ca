// Vertices on creases (`blobtex mesh --sharp`): where CSG meets two surfaces at an angle, a
// vertex moved onto the surface along its gradient lands on one of them, beside the crease, and
// the rim of a cup comes out serrated. Dual contouring's answer, on OpenVDB's topology: the
// exact crossings of the vertex's cell's edges and the exact normals there define planes, and
// the point nearest to all of them in the least-squares sense (the QEF's minimum, solved with
// small eigenvalues truncated, about the crossings' mean) lies on the crease.
#pragma once

#include <optional>

#include "blobtex/blobtree/compiled_field.h"

namespace blobtex {

// The crossing normals of a cell must spread by more than this angle for it to hold a crease.
inline constexpr double CreaseAngleDegrees = 30;

struct CreaseVertex {
    Vec3 point{0};
    Vec3 normal{0};  // the mean of the crossings' normals, unit
};

// The crease vertex of the lattice cell holding `latticeVertex` (the cell of side `cell` at
// cell · floor(latticeVertex / cell)), or nothing when the cell's crossing normals do not spread
// beyond CreaseAngleDegrees or the QEF's point falls outside the cell (grown by half a cell).
std::optional<CreaseVertex> FindCreaseVertex(const CompiledField& field, const Vec3& latticeVertex,
                                             double cell);

}  // namespace blobtex
