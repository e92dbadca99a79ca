#include "blobtex/bench/mapping_accuracy.h"

#include <algorithm>
#include <cmath>

#include "blobtex/attrib/end_point_cache.h"
#include "blobtex/attrib/mapping.h"
#include "blobtex/blobtree/primitive.h"
#include "blobtex/blobtree/surface_projection.h"
#include "blobtex/math/rng.h"

namespace blobtex {

namespace {

Vec3 OntoLZero(const Primitive& c, const Vec3& pC) {
    return OntoSupportBoundary(c.GetSkeleton().Closest(pC), pC);
}

}  // namespace

MappingAccuracy MeasureMappingAccuracy(const Scene& scene, const TrajectorySettings& settings,
                                       int points, uint64_t seed) {
    TrajectorySettings reference = settings;
    reference.integrator = TrajectoryIntegrator::DormandPrince;
    reference.toleranceScale = 1e-9;
    reference.maxSteps = 100000;
    const std::vector<PrimitiveContext> contexts =
        BuildPrimitiveContexts(*scene.model, settings.ignoreHiddenPartners ? scene.iso : -1);
    const bool cached = settings.cache && settings.integrator != TrajectoryIntegrator::Euler;
    // The cache's mapping where renders take it, at any density (they set theirs).
    TrajectorySettings dense = settings;
    if (!dense.sampleDensity) dense.sampleDensity = SampleDensity{};
    std::vector<std::unique_ptr<EndPointCache>> caches;
    for (const PrimitiveContext& c : contexts)
        caches.push_back(cached && c.blend ? std::make_unique<EndPointCache>(c, dense, nullptr)
                                           : nullptr);
    const Box box = scene.model->SupportBox();
    Pcg32 rng(seed);
    MappingAccuracy a;
    for (int found = 0, tries = 0; found < points && tries < 100 * points; ++tries) {
        const Vec3 start =
            box.lo + Vec3(rng.Uniform(), rng.Uniform(), rng.Uniform()) * box.Extent();
        const SurfaceProjection onto = ProjectOntoSurface(*scene.model, scene.iso, start, 0.1);
        if (!onto.point) continue;
        const auto reaches = [&](const PrimitiveContext& c) {
            return c.blend &&
                   c.primitive->Value(PrimitiveFromBlend(c, BlendFromWorld(c, *onto.point))) > 0;
        };
        if (std::count_if(contexts.begin(), contexts.end(), reaches) < 2) continue;
        ++found;
        for (size_t i = 0; i < contexts.size(); ++i) {
            const PrimitiveContext& c = contexts[i];
            if (c.primitive->GetAttributes().texture.empty() || !reaches(c)) continue;
            const TrajectoryResult r = caches[i] ? caches[i]->Trace(*onto.point)
                                                 : TraceToSkeletonSurface(c, *onto.point, settings),
                                   ref = TraceToSkeletonSurface(c, *onto.point, reference);
            const Vec3 end = OntoLZero(*c.primitive, r.endLocal),
                       endRef = OntoLZero(*c.primitive, ref.endLocal);
            const double R = c.primitive->GetSkeleton().MaxSupportRadius();
            const double endError = glm::length(end - endRef) / R;
            const auto map = MakeParametrization(*c.primitive, scene.iso);
            const Uv uv = map->Map(end), uvRef = map->Map(endRef);
            const double du = std::abs(uv.u - uvRef.u);
            const double uvError = std::hypot(std::min(du, 1 - du), uv.v - uvRef.v);
            ++a.samples;
            a.interpolated += r.interpolated;
            if (r.interpolated)
                a.worstInterpolatedEndError = std::max(a.worstInterpolatedEndError, endError);
            if (r.status != TrajectoryStatus::Straight && !r.interpolated) {
                ++a.trajectories;
                a.meanSteps += r.steps;
                a.meanEvaluations += r.evaluations;
            }
            a.worstEndError = std::max(a.worstEndError, endError);
            a.worstUvError = std::max(a.worstUvError, uvError);
            a.meanEndError += endError;
            a.meanUvError += uvError;
        }
    }
    if (a.samples > 0) {
        a.meanEndError /= a.samples;
        a.meanUvError /= a.samples;
    }
    if (a.trajectories > 0) {
        a.meanSteps /= a.trajectories;
        a.meanEvaluations /= a.trajectories;
    }
    return a;
}

}  // namespace blobtex
