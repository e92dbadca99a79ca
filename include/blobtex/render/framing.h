// Framing the model: the bounds of its surface (where F ≥ iso, not its supports, which reach
// twice as far for a lone point) and a camera that shows them from a three-quarter view.
#pragma once

#include <vector>

#include "blobtex/blobtree/compiled_field.h"
#include "blobtex/math/box.h"
#include "blobtex/scene/scene.h"

namespace blobtex {

struct SurfaceBounds {
    Box box;  // every sample inside the surface, grown by one grid step (within the supports)
    double spacing = 0;  // the grid step: the box is at most this much larger on each side
    // The inside samples next to an outside one: the surface lies within a step of them.
    std::vector<Vec3> boundary;
};

// The box of the samples with F ≥ iso on a grid of `resolution` steps along the longest side
// of the field's bounds, grown by a step so that it holds the surface between samples too
// (features thinner than a step can be missed). Empty if no sample is inside.
SurfaceBounds FindSurfaceBounds(const CompiledField& field, int resolution = 64);

// The fraction of the image's half-width and half-height left free around the framed bounds.
inline constexpr double FramingMargin = 0.1;

// A camera with `camera`'s up and field of view that looks at the centre of `bounds` from the
// front-right and a little above (azimuth 30° from +z towards +x, elevation 20°), just far
// enough that the box's eight corners project inside the image less its margin.
Camera FrameBounds(const Box& bounds, const Camera& camera, int width, int height,
                   double margin = FramingMargin);
// The same view of the surface itself: far enough that every boundary sample, grown by the
// grid step, projects inside (tighter than the box, whose corners stick out in a 3/4 view).
Camera FrameSurface(const SurfaceBounds& surface, const Camera& camera, int width, int height,
                    double margin = FramingMargin);

}  // namespace blobtex
