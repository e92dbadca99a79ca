// Where a texture sits on its (u, v): the per-reference `offset`, `scale`, `rotate` and
// `mirror_u` of a scene's `texture: {name: ..., ...}`. Applied to the mapping's (u, v) before
// the look-up, in this order: mirror (u → 1 − u), scale, rotate about (0, 0) counter-clockwise,
// offset. Textures wrap in u and clamp in v afterwards, as they always do.
#pragma once

#include <cmath>

#include "blobtex/math/vec.h"
#include "blobtex/skeleton/parametrization.h"

namespace blobtex {

struct TexturePlacement {
    double offsetU = 0, offsetV = 0;
    double scaleU = 1, scaleV = 1;
    double rotateDegrees = 0;
    bool mirrorU = false;

    bool IsIdentity() const {
        return offsetU == 0 && offsetV == 0 && scaleU == 1 && scaleV == 1 && rotateDegrees == 0 &&
               !mirrorU;
    }
    Uv Apply(Uv uv) const noexcept {
        if (mirrorU) uv.u = 1 - uv.u;
        const double su = scaleU * uv.u, sv = scaleV * uv.v;
        // Most textures are not turned: no sine and cosine per look-up for them.
        if (rotateDegrees == 0) return {su + offsetU, sv + offsetV};
        const double a = rotateDegrees * Pi / 180, c = std::cos(a), s = std::sin(a);
        return {c * su - s * sv + offsetU, s * su + c * sv + offsetV};
    }
};

}  // namespace blobtex
