// Scenes for benchmarks, built in code (a 100 000-primitive scene is not worth a YAML file).
#pragma once

#include <cstdint>

#include "blobtex/scene/scene.h"

namespace blobtex {

// `count` blending points of support radius 1 (surface radius 0.5) placed uniformly in a cube
// whose side keeps `density` points per unit volume, so that the local picture is the same
// whatever the count. The camera looks at the cube's front face, which fills the view.
Scene RandomPointsScene(size_t count, double density, uint64_t seed);

}  // namespace blobtex
