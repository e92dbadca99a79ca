// Exports a scene to POV-Ray 3.7 as a `blob`, for benchmarking against POV-Ray's blob (its
// closest rival). POV-Ray's component field is s(1 - r²/R²)²; with the same R, strength 1 and
// `threshold 0.5625`, a lone component's surface lies at R/2, as ours does (blends differ a
// little: the kernels differ). Point → sphere component, line → cylinder component (POV-Ray
// caps cylinder components with hemispheres). POV-Ray is left-handed: z is negated.
#pragma once

#include <string>

#include "blobtex/io/scene.h"

namespace blobtex {

// Throws Error if the model is not a (nested) sum of point and line primitives with the
// soft-object kernel.
std::string ExportPovRay(const Scene& scene, int width, int height);

}  // namespace blobtex
