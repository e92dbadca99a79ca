// Many point or line skeletons from one data file: the scene's `points:` and `lines:` nodes
// (docs/scene-format.md), so a million blobs need no million YAML maps.
//
// Formats, by extension:
// - `.csv`: comma-separated; `.xyz`, `.txt`, `.tsv`: whitespace-separated. One skeleton a row;
//   blank lines and lines starting with `#` are skipped. Columns by position — points
//   `x y z [radius] [r g b]` (3, 4, 6 or 7 numbers), lines `x0 y0 z0 x1 y1 z1 [radius] [r g b]`
//   (6, 7, 9 or 10) — or by name, when the first row is a header of those names (`red`,
//   `green`, `blue` are accepted for r, g, b).
// - `.ply` (points only): the `vertex` element of an ASCII or binary (little- or big-endian)
//   PLY file, properties x, y, z and optionally radius and red, green, blue (integer colours
//   are divided by 255).
// Every row has the same columns. Numbers must be finite, radii positive, colours ≥ 0 (linear
// RGB). Errors name the data file, line and column (binary PLY: the header's last line, and
// the vertex in the message).
#pragma once

#include <string>
#include <vector>

#include "blobtex/math/vec.h"

namespace blobtex {

enum class BulkKind { Points, Lines };

struct BulkSkeletons {
    std::vector<Vec3> from, to;  // `to` is empty for points
    std::vector<double> radius;  // empty when the file has no radius column
    std::vector<Vec3> color;     // empty when the file has no colour columns
    size_t Count() const { return from.size(); }
};

// Reads a whole file. Throws Error (FILE:LINE:COL) on anything malformed or unreadable.
BulkSkeletons ReadBulkSkeletons(const std::string& path, BulkKind kind);

}  // namespace blobtex
