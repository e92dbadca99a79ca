// How far eq. 7's mapping, at given trajectory settings, lands from a reference integration at
// a local tolerance of 1e-9 R: over surface points of a scene where two or more primitives of
// a blend reach (elsewhere every mapping is C's exact closed form), for every textured
// primitive of a blend with an eq.-3 weight there. The end-point error is measured on C's
// L = 0 surface (both ends carried there radially, as the uv are), in units of C's support
// radius R. With the settings' end-point cache (attrib/end_point_cache.h) the mapping measured
// is the cache's, as renders take it.
#pragma once

#include <cstdint>

#include "blobtex/attrib/trajectory.h"
#include "blobtex/scene/scene.h"

namespace blobtex {

struct MappingAccuracy {
    int samples = 0;                             // (point, primitive) pairs compared
    double worstEndError = 0, meanEndError = 0;  // × R
    double worstUvError = 0, meanUvError = 0;    // |(Δu, Δv)|, Δu the shorter way round
    // The look-ups that were integrated (not closed form), with their mean accepted steps and
    // direction evaluations, at the settings measured.
    int trajectories = 0;
    double meanSteps = 0, meanEvaluations = 0;
    int interpolated = 0;  // of the look-ups, those whose end point the cache interpolated
    double worstInterpolatedEndError = 0;  // × R, over those
};

// `points` such surface points from random starts in the model's support box (a fixed seed).
// The worst errors lie on narrow bands of a blend (where paths turn straight, along the neck):
// 400 points on the whole surface of the default scene missed a 1.12e-4 R band that 3 000 in
// its blend find.
MappingAccuracy MeasureMappingAccuracy(const Scene& scene, const TrajectorySettings& settings,
                                       int points = 3000, uint64_t seed = 1);

}  // namespace blobtex
