// Figure 6 as SVG: a plane slice of the model with the iso contour F = T, the skeletons, one
// primitive C's L = 0 boundary (dist_C = R_C) and the eq.-7 trajectories of evenly spaced
// surface points to it (straight where C acts alone, as the §4.2 cull decides).
#pragma once

#include <string>

#include "blobtex/attrib/trajectory.h"
#include "blobtex/scene/scene.h"

namespace blobtex {

struct PlotSettings {
    int axis = 2;           // the plane's normal axis: 0 x, 1 y, 2 z
    double offset = 0;      // the plane is {axis = offset}
    std::string primitive;  // C; empty: the first textured primitive, else the first
    int resolution = 400;   // grid cells along the longer side, for the contours
    int trajectories = 48;  // evenly spaced surface points
    TrajectorySettings trajectory;
};

struct PlotStats {
    int trajectories = 0, straight = 0, fallbacks = 0;
};

// Throws Error if the primitive is unknown.
std::string PlotSlice(const Scene& scene, const PlotSettings& settings, PlotStats* stats = nullptr);

}  // namespace blobtex
