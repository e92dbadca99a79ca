// Exports a scene to POV-Ray 3.7 as a `blob`, for benchmarking against POV-Ray's blob (its
// closest rival). POV-Ray's component field is s(1 - r²/R²)²; with the same R, strength 1 and
// `threshold 0.5625`, a lone component's surface lies at R/2, as ours does (blends differ a
// little: the kernels differ). Point → sphere component, line → cylinder component (POV-Ray
// caps cylinder components with hemispheres). POV-Ray is left-handed: z is negated.
#pragma once

#include <map>
#include <string>

#include "blobtex/io/scene.h"

namespace blobtex {

// Throws Error if the model is not a (nested) sum of point and line primitives with the
// soft-object kernel. With `imageFiles` (texture name → PNG path), every component whose
// texture is listed gets that image as its own map (spherical for points, cylindrical pole to
// pole for lines): POV-Ray then blends the components' textures by field weight, which is
// the ghosting in blends that Figure 7 compares against.
std::string ExportPovRay(const Scene& scene, int width, int height,
                         const std::map<std::string, std::string>* imageFiles = nullptr);

}  // namespace blobtex
