// The renderer: camera rays per pixel, segment-traced intersection, Lambert and GGX shading
// (render/microfacet.h) under lights with soft shadows (render/light_sampler.h), a ground plane
// and a sky, eq.-3 attributes, stratified samples, tiles in parallel (oneTBB).
// The image is bit-identical whatever the thread count: each pixel's samples come from its
// own seeded generator and each pixel is written by one task.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/core/named_choices.h"
#include "blobtex/core/stat_fields.h"
#include "blobtex/render/ray_tracer.h"
#include "blobtex/scene/scene.h"

namespace blobtex {

enum class Filter { Box, Gaussian };
enum class Aov { None, Normal, Depth, Weights, Primitive, Steps, Uv, TrajectorySteps };

struct RenderSettings {
    int width = 640;
    int height = 480;
    int spp = 4;
    int threads = 0;  // 0: all cores
    uint64_t seed = 0;
    Intersector intersector = Intersector::Polynomial;
    // Field evaluations a ray query may take before the rest of it is marched (a budget
    // fallback, counted): a smaller budget bounds a pathological scene's rays more tightly.
    int stepBudget = RayTracer::StepBudget;
    // Compiled (default) or Tree: the reference the compiled field is tested against.
    FieldEvaluator evaluator = FieldEvaluator::Compiled;
    Filter filter = Filter::Box;
    Aov aov = Aov::None;
    MappingMode mapping = MappingMode::Field;
    TrajectorySettings trajectory;
    AuxiliaryWeight auxiliaryWeight = AuxiliaryWeight::Linear;  // Zonenschein modes
    // Measure RenderStats::secondsTexturing (a clock read around each textured point's
    // look-ups: a few per cent of a textured render, so only when the time is wanted).
    bool timeTexturing = false;
    double ambient = 0.15;
    // The view instead of the scene's (a live view's orbit); auto-framed if it says so.
    std::optional<Camera> camera;
    // Called now and then with the fraction done (from one thread at a time).
    std::function<void(double)> progress;
    // Polled once per row of pixels (from any thread): once it returns true the remaining
    // rows are skipped and the result says so (a live view drops a superseded frame).
    std::function<bool()> cancelled;
};

struct RenderStats {
    double secondsTotal = 0;
    double secondsSetup = 0;    // compiling the field, mapper and tracer set-up: before any ray
    double secondsThreads = 0;  // the tiles' wall time, summed over threads
    // The tiles' CPU time on their threads, summed: what benchmarks compare (core/thread_clock.h).
    double secondsThreadsCpu = 0;
    double secondsTexturing = 0;  // within that: mappings and look-ups (if timeTexturing)
    uint64_t cameraRays = 0, shadowRays = 0, reflectionRays = 0;
    uint64_t fieldEvaluations = 0;  // primitive fields evaluated (Primitive::Value/Sample)
    uint64_t boundEvaluations = 0;  // primitive bounds evaluated (interval + Lipschitz)
    uint64_t sphereFallbacks = 0;   // rays whose sphere tracing ran out of steps (reference)
    uint64_t budgetFallbacks = 0;   // ray queries that ran out of steps and were marched
    MappingCounters mapping;        // textured look-ups by method
    EndPointCache::Counts cache;    // the mapper's end-point caches: blocks and their paths
    uint64_t Rays() const { return cameraRays + shadowRays + reflectionRays; }
    double FieldEvaluationsPerRay() const {
        return Rays() ? static_cast<double>(fieldEvaluations) / static_cast<double>(Rays()) : 0;
    }
};

struct RenderResult {
    int width = 0, height = 0;
    std::vector<float> rgb;  // linear RGB, row-major from the top
    // A scalar AOV's range: depth from nearest (white) to farthest (dark); steps from 0 (black)
    // to the 99th percentile (white).
    double aovLow = 0, aovHigh = 0;
    RenderStats stats;
    Camera camera;           // the view rendered: the scene's, or the auto-framed one
    bool cancelled = false;  // settings.cancelled said so: the image is incomplete
};

RenderResult Render(const Scene& scene, const RenderSettings& settings);

// The choices' names (core/named_choices.h).
const NamedChoices<Aov>& AovNames();
const NamedChoices<Filter>& FilterNames();
const NamedChoices<Intersector>& IntersectorNames();

// The statistics by name, as `render --stats` reports them (core/stat_fields.h).
StatFields FieldsOf(const RenderStats& stats);

// A distinct, stable colour per primitive index (for the weights and primitive AOVs).
Vec3 FalseColor(size_t index);

}  // namespace blobtex
