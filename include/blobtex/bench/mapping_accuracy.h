// How far eq. 7's mapping, at given trajectory settings, lands from a reference integration at
// a local tolerance of 1e-9 R: over surface points of a scene, for every textured primitive of
// a blend with an eq.-3 weight there. The end-point error is measured on C's L = 0 surface
// (both ends carried there radially, as the uv are), in units of C's support radius R. With
// the settings' end-point cache (attrib/end_point_cache.h) the mapping measured is the cache's,
// as renders take it.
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

// `points` surface points from random starts in the model's support box (a fixed seed).
MappingAccuracy MeasureMappingAccuracy(const Scene& scene, const TrajectorySettings& settings,
                                       int points = 400, uint64_t seed = 1);

}  // namespace blobtex
