#include "blobtex/render/renderer.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <unordered_map>

#include "blobtex/attrib/attribute.h"
#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/blobtree/primitive.h"
#include "blobtex/core/memory_guard.h"
#include "blobtex/core/thread_clock.h"
#include "blobtex/math/rng.h"
#include "blobtex/render/camera.h"
#include "blobtex/render/environment_light.h"
#include "blobtex/render/framing.h"
#include "blobtex/render/light_sampler.h"
#include "blobtex/render/microfacet.h"
#include "blobtex/render/model_tracer.h"

namespace blobtex {

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

constexpr int TileSize = 16;

struct ThreadState {
    ThreadState(const TracePlan& plan, Intersector mode) : tracer(plan, mode) {}
    ModelTracer tracer;
    std::vector<PrimitiveWeight> weights;
    RenderStats stats;
    MappingCounters mapping;
    // The current pixel's sample positions on each light (and for each ambient light's
    // occlusion rays), one per camera sample, shuffled against the camera's strata.
    std::vector<std::vector<Vec3>> lightOffsets;
    int sample = 0;  // the camera sample being traced
};

// What one camera sample returns: a colour, or the raw value of a scalar AOV.
struct SampleValue {
    Vec3 rgb{0};
    double scalar = 0;  // depth or steps, for the post-pass
    bool hit = false;
};

class WhittedShader {
  public:
    WhittedShader(const Scene& scene, const RenderSettings& settings, const CompiledField& field)
        : scene_(scene),
          settings_(settings),
          field_(field),
          mapper_(*scene.model, scene.primitives, scene.textures, scene.iso, settings.mapping,
                  settings.trajectory, AuxiliaryMappingOf(scene, settings.auxiliaryWeight),
                  &field) {
        // Primitive indices for the false-colour AOVs only (a hash map of every primitive).
        if (settings.aov == Aov::Weights || settings.aov == Aov::Primitive)
            for (size_t i = 0; i < scene.primitives.size(); ++i) index_[scene.primitives[i]] = i;
        epsilon_ = 1e-5 * field.Size();
        if (scene.ground && !scene.ground->texture.empty())
            groundTexture_ = &scene.textures.at(scene.ground->texture);
        if (scene.sky && scene.sky->strength > 0)
            environment_.emplace(*scene.sky, scene.ground.has_value());
    }

    SampleValue Trace(ThreadState& ts, const Ray& ray, int depth) const {
        SampleValue out;
        const bool lit = settings_.aov == Aov::None;
        // The ground is seen only in shaded images; debugging images show the model alone.
        const double tGround = lit ? GroundDistance(ray) : std::numeric_limits<double>::infinity();
        // No clock is read per ray: at ~25 ns a read, timing each intersection cost ~10% of a
        // render. Only texturing is timed (inside TextureMapper::Color, once per point).
        std::optional<Hit> hit = ts.tracer.Intersect(ray, 0, tGround);
        const int steps = ts.tracer.LastSteps();
        if (!hit) {
            if (std::isfinite(tGround)) {
                out.hit = true;
                out.rgb = ShadeGround(ts, ray, ray.origin + tGround * ray.direction, depth);
                return out;
            }
            out.rgb = lit ? Background(ray.direction) : Vec3(0);
            out.scalar = settings_.aov == Aov::Steps ? steps : 0;
            return out;
        }
        out.hit = true;
        const Vec3 p = hit->point;
        const FieldSample s = field_.SampleWithShares(p, hit->active, ts.weights);
        const double g = glm::length(s.gradient);
        // The gradient points inward; the outward normal is its opposite.
        const Vec3 n = g > 0 ? -s.gradient / g : -ray.direction;
        if (!lit) {
            ShadeAov(ts, p, n, hit->t, steps, out);
        } else {
            out.rgb = ShadeLit(ts, ray, p, n, depth);
        }
        return out;
    }

    // The scene's lights, then the sky when it lights the scene.
    size_t LightCount() const { return scene_.lights.size() + (environment_ ? 1 : 0); }
    // Which lights take a position per camera sample (soft shadows, occlusion rays; the sky).
    bool LightIsSampled(size_t k) const {
        if (k == scene_.lights.size()) return true;  // the sky
        const Light& l = scene_.lights[k];
        return l.type == LightType::Ambient ? l.occlusion : l.IsSoft();
    }
    const TextureMapper& Mapper() const { return mapper_; }

  private:
    // A debugging image's value at the hit point p with outward normal n.
    void ShadeAov(ThreadState& ts, const Vec3& p, const Vec3& n, double t, int steps,
                  SampleValue& out) const {
        switch (settings_.aov) {
            case Aov::Normal:
                out.rgb = 0.5 * (n + Vec3(1));
                return;
            case Aov::Depth:
                out.scalar = t;
                return;
            case Aov::Steps:
                out.scalar = steps;
                return;
            case Aov::TrajectorySteps: {
                MappingCounters local;
                mapper_.Color(ts.weights, p, &local);
                out.scalar = static_cast<double>(local.trajectorySteps);
                return;
            }
            case Aov::Weights:
                for (const PrimitiveWeight& w : ts.weights)
                    out.rgb += w.weight * FalseColor(index_.at(w.primitive));
                return;
            case Aov::Primitive:
            case Aov::Uv: {
                const auto best =
                    std::max_element(ts.weights.begin(), ts.weights.end(),
                                     [](auto& a, auto& b) { return a.weight < b.weight; });
                if (best == ts.weights.end()) return;
                if (settings_.aov == Aov::Primitive) {
                    out.rgb = FalseColor(index_.at(best->primitive));
                } else {  // the dominant primitive's (u, v) as (red, green)
                    const Uv uv = mapper_.Map(*best, p).uv;
                    out.rgb = Vec3(uv.u, uv.v, 0.15);
                }
                return;
            }
            case Aov::None:
                return;
        }
    }

    Vec3 Background(const Vec3& direction) const {
        return scene_.sky ? scene_.sky->Radiance(direction) : scene_.background;
    }

    // Where the ray meets the ground plane, or infinity.
    double GroundDistance(const Ray& ray) const {
        if (!scene_.ground || ray.direction.y == 0) return std::numeric_limits<double>::infinity();
        const double t = (scene_.ground->height - ray.origin.y) / ray.direction.y;
        return t > epsilon_ ? t : std::numeric_limits<double>::infinity();
    }

    // Whether something lies within `distance` of origin along l: the model, or the ground.
    bool Shadowed(ThreadState& ts, const Vec3& origin, const Vec3& l, double distance) const {
        ++ts.stats.shadowRays;
        if (GroundDistance({origin, l}) < distance) return true;
        return ts.tracer.Occluded({origin, l}, 0, distance);
    }

    // The light arriving at p (normal n, rays leaving from origin) from every light, reflected
    // by a Lambert lobe of the given albedo and a GGX lobe of reflectance f0 and width alpha
    // (alpha 0: no specular lobe).
    Vec3 DirectLight(ThreadState& ts, const Ray& ray, const Vec3& p, const Vec3& n,
                     const Vec3& origin, const Vec3& albedo, const Vec3& f0, double alpha) const {
        Vec3 color(0);
        // One light sample, unless it is below the surface's horizon or in shadow.
        const auto add = [&](const LightSample& sample) {
            const double ndotl = glm::dot(n, sample.direction);
            if (ndotl <= 0 || Shadowed(ts, origin, sample.direction, sample.distance)) return;
            const Vec3 spec =
                alpha > 0 ? GgxSpecular(n, -ray.direction, sample.direction, alpha, f0) : Vec3(0);
            color += sample.radiance * (ndotl * albedo + spec);
        };
        bool anyAmbient = false;
        for (size_t k = 0; k < scene_.lights.size(); ++k) {
            const Light& light = scene_.lights[k];
            const Vec3 u = LightIsSampled(k) ? ts.lightOffsets[k][ts.sample] : Vec3(0.5);
            if (light.type == LightType::Ambient) {
                anyAmbient = true;
                const double reach =
                    light.occlusionDistance > 0 ? light.occlusionDistance : 0.25 * field_.Size();
                const bool occluded =
                    light.occlusion &&
                    Shadowed(ts, origin, CosineWeightedDirection(n, u.x, u.y), reach);
                if (!occluded) color += AmbientIrradiance(light, n) * albedo;
                continue;
            }
            if (const std::optional<LightSample> sample = SampleLight(light, p, u.x, u.y))
                add(*sample);
        }
        if (environment_) {  // one sample of the sky, drawn where it is bright
            const Vec3 u = ts.lightOffsets[scene_.lights.size()][ts.sample];
            add(environment_->Sample(u.x, u.y));
        }
        // Scenes lit by neither an ambient light nor the sky keep the renderer's constant
        // ambient term.
        if (!anyAmbient && !environment_) color += settings_.ambient * albedo;
        return color;
    }

    // The ground plane at p: its colour or texture at (u, v) = (x, z), lit like the model.
    Vec3 ShadeGround(ThreadState& ts, const Ray& ray, const Vec3& p, int depth) const {
        const Ground& ground = *scene_.ground;
        const Vec3 n(0, ray.origin.y >= ground.height ? 1 : -1, 0);
        const Vec3 origin(p.x, ground.height + epsilon_ * n.y, p.z);
        Vec3 albedo = ground.color;
        if (groundTexture_) {  // textures clamp in v; the ground repeats in both directions
            Uv uv = ground.placement.Apply({p.x, p.z});
            uv.v -= std::floor(uv.v);
            albedo = SampleTexture(*groundTexture_, uv);
        }
        Vec3 color = DirectLight(ts, ray, p, n, origin, albedo, Vec3(0), 0);
        if (ground.reflection > 0 && depth == 0) {
            ++ts.stats.reflectionRays;
            const Vec3 r(ray.direction.x, -ray.direction.y, ray.direction.z);
            const SampleValue mirror = Trace(ts, {origin, r}, depth + 1);
            color = (1 - ground.reflection) * color + ground.reflection * mirror.rgb;
        }
        return color;
    }

    // Shading at a hit on the model: the lights (soft where they have size), Lambert and GGX,
    // emission, one mirror bounce; eq.-3 attributes and textures.
    Vec3 ShadeLit(ThreadState& ts, const Ray& ray, const Vec3& p, Vec3 n, int depth) const {
        // Rays leave along the geometric normal; shading uses the bumped one.
        const Vec3 origin = p + epsilon_ * n;
        if (mapper_.HasBump() && settings_.mapping != MappingMode::None)
            n = mapper_.BumpNormal(p, n, 1e-4 * field_.Size());
        Attributes a = InterpolateAttributes(ts.weights);  // eq. 3
        // Textures looked up per primitive, then blended by eq. 3.
        a.color = mapper_.Color(ts.weights, p, &ts.mapping);
        // A metal's colour is its reflectance and it has no diffuse lobe; a dielectric
        // reflects 8 % × specular, untinted (render/microfacet.h).
        const double metallic = std::clamp(a.metallic, 0.0, 1.0);
        const Vec3 f0 = (1 - metallic) * Vec3(0.08 * a.specular) + metallic * a.color;
        Vec3 color = DirectLight(ts, ray, p, n, origin, (1 - metallic) * a.color, f0,
                                 AlphaOfRoughness(a.roughness)) +
                     a.emission;
        if (a.reflection > 0 && depth == 0) {
            ++ts.stats.reflectionRays;
            const Vec3 r = ray.direction - 2 * glm::dot(ray.direction, n) * n;
            const SampleValue mirror = Trace(ts, {origin, r}, depth + 1);
            color = (1 - a.reflection) * color + a.reflection * mirror.rgb;
        }
        return color;
    }

    const Scene& scene_;
    const RenderSettings& settings_;
    const CompiledField& field_;
    TextureMapper mapper_;
    const TextureSpec* groundTexture_ = nullptr;
    std::optional<EnvironmentLight> environment_;
    std::unordered_map<const Primitive*, size_t> index_;
    double epsilon_;
};

// Stratified sample offsets in the unit square: a jittered grid for square counts, else
// n strata in x with a shuffled stratum in y (Latin hypercube).
void StratifiedOffsets(Pcg32& rng, int n, std::vector<Vec3>& out) {
    out.clear();
    const int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
    if (k * k == n) {
        for (int j = 0; j < k; ++j)
            for (int i = 0; i < k; ++i)
                out.push_back({(i + rng.Uniform()) / k, (j + rng.Uniform()) / k, 0});
        return;
    }
    std::vector<int> perm(n);
    for (int i = 0; i < n; ++i) perm[i] = i;
    for (int i = n - 1; i > 0; --i)
        std::swap(perm[i], perm[rng.Next() % static_cast<uint32_t>(i + 1)]);
    for (int i = 0; i < n; ++i)
        out.push_back({(i + rng.Uniform()) / n, (perm[i] + rng.Uniform()) / n, 0});
}

// Maps t in [0, 1] onto black → blue → red → yellow → white.
Vec3 HeatColor(double t) {
    const Vec3 stops[5] = {{0, 0, 0}, {0.1, 0.1, 0.9}, {0.9, 0.1, 0.1}, {1, 0.9, 0.1}, {1, 1, 1}};
    t = std::clamp(t, 0.0, 1.0) * 4;
    const int i = std::min(3, static_cast<int>(t));
    return stops[i] + (t - i) * (stops[i + 1] - stops[i]);
}

}  // namespace

Vec3 FalseColor(size_t index) {
    // Golden-ratio hues, full saturation: neighbours in index differ strongly.
    const double h = std::fmod(0.13 + 0.61803398875 * static_cast<double>(index), 1.0) * 6;
    const int i = static_cast<int>(h);
    const double f = h - i;
    switch (i) {
        case 0:
            return {1, f, 0.1};
        case 1:
            return {1 - f, 1, 0.1};
        case 2:
            return {0.1, 1, f};
        case 3:
            return {0.1, 1 - f, 1};
        case 4:
            return {f, 0.1, 1};
        default:
            return {1, 0.1, 1 - f};
    }
}

namespace {

// What the pixel pass writes: colour, and for the scalar AOVs the value and whether it hit.
// What a pixel costs from here to the written file: the framebuffer, the result's copy, a
// scalar AOV's sorted values and the encoder's buffers (PNG, or OpenEXR's half or float).
constexpr size_t BytesPerPixel = 3 * sizeof(float) + sizeof(double) + 1 + 3 * sizeof(float) +
                                 sizeof(double) + 3 * sizeof(float) + 8;

struct Framebuffer {
    explicit Framebuffer(size_t pixels) : rgb(3 * pixels, 0.0f), scalar(pixels), hit(pixels) {}
    std::vector<float> rgb;
    std::vector<double> scalar;
    std::vector<uint8_t> hit;
};

// One pixel: its stratified samples through the camera, filtered.
void RenderPixel(const WhittedShader& shader, const PinholeCamera& camera,
                 const RenderSettings& settings, ThreadState& ts, int x, int y,
                 std::vector<Vec3>& offsets, Framebuffer& out) {
    Pcg32 rng(HashSeed(static_cast<uint64_t>(x), static_cast<uint64_t>(y), settings.seed));
    StratifiedOffsets(rng, settings.spp, offsets);
    // Each sampled light's positions: stratified over the light, and shuffled so that a light's
    // stratum does not follow the camera sample's (that would correlate them into patterns).
    ts.lightOffsets.resize(shader.LightCount());
    for (size_t k = 0; k < shader.LightCount(); ++k) {
        if (!shader.LightIsSampled(k)) continue;
        std::vector<Vec3>& set = ts.lightOffsets[k];
        StratifiedOffsets(rng, settings.spp, set);
        for (size_t i = set.size(); i > 1; --i)
            std::swap(set[i - 1], set[rng.Next() % static_cast<uint32_t>(i)]);
    }
    Vec3 sum(0);
    double sumScalar = 0, sumWeight = 0, hitScalar = 0, hitWeight = 0;
    bool anyHit = false;
    for (size_t j = 0; j < offsets.size(); ++j) {
        const Vec3& o = offsets[j];
        ts.sample = static_cast<int>(j);
        double ox = o.x, oy = o.y, w = 1;
        if (settings.filter == Filter::Gaussian) {
            // A 2-pixel footprint around the pixel centre, σ = 0.5 pixel.
            ox = 2 * o.x - 0.5;
            oy = 2 * o.y - 0.5;
            const double dx = ox - 0.5, dy = oy - 0.5;
            w = std::exp(-(dx * dx + dy * dy) / (2 * 0.25));
        }
        ++ts.stats.cameraRays;
        const SampleValue v = shader.Trace(ts, camera.Generate(x + ox, y + oy), 0);
        const Vec3 rgb = IsFinite(v.rgb) ? v.rgb : Vec3(0);  // never happens; never reaches a pixel
        sum += w * rgb;
        sumScalar += w * v.scalar;
        if (v.hit) hitScalar += w * v.scalar, hitWeight += w;
        sumWeight += w;
        anyHit |= v.hit;
    }
    const size_t idx = static_cast<size_t>(y) * settings.width + x;
    for (int c = 0; c < 3; ++c) out.rgb[3 * idx + c] = static_cast<float>(sum[c] / sumWeight);
    // Depth is averaged over the samples that hit: a miss has no depth, and counting it as 0
    // made a silhouette's pixels the nearest of the image.
    out.scalar[idx] = settings.aov == Aov::Depth ? (hitWeight > 0 ? hitScalar / hitWeight : 0)
                                                 : sumScalar / sumWeight;
    out.hit[idx] = anyHit;
}

void AddThreadStats(const ThreadState& ts, RenderStats& s) {
    s.secondsThreads += ts.stats.secondsThreads;
    s.secondsThreadsCpu += ts.stats.secondsThreadsCpu;
    s.secondsTexturing += ts.mapping.seconds;
    s.mapping += ts.mapping;
    s.cameraRays += ts.stats.cameraRays;
    s.shadowRays += ts.stats.shadowRays;
    s.reflectionRays += ts.stats.reflectionRays;
    s.fieldEvaluations += ts.stats.fieldEvaluations;
    s.boundEvaluations += ts.stats.boundEvaluations;
    s.sphereFallbacks += ts.tracer.SphereFallbacks();
    s.budgetFallbacks += ts.tracer.BudgetFallbacks();
}

// Scalar AOVs become false colour once their range is known.
void ColourScalarAov(Aov aov, Framebuffer& fb, RenderResult& result) {
    if (aov != Aov::Depth && aov != Aov::Steps && aov != Aov::TrajectorySteps) return;
    const size_t pixels = fb.scalar.size();
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    std::vector<double> values;
    for (size_t i = 0; i < pixels; ++i) {
        if (aov == Aov::Depth && !fb.hit[i]) continue;
        lo = std::min(lo, fb.scalar[i]);
        hi = std::max(hi, fb.scalar[i]);
        values.push_back(fb.scalar[i]);
    }
    if (aov != Aov::Depth && !values.empty()) {  // the 99th percentile as white
        std::nth_element(values.begin(),
                         values.begin() + static_cast<long>(values.size() * 99 / 100),
                         values.end());
        hi = std::max(1.0, values[values.size() * 99 / 100]);
    }
    result.aovLow = aov == Aov::Depth && std::isfinite(lo) ? lo : 0;
    result.aovHigh = hi;
    for (size_t i = 0; i < pixels; ++i) {
        Vec3 c(0);
        if (aov == Aov::Depth) {
            if (fb.hit[i]) c = Vec3(hi > lo ? 1 - 0.85 * (fb.scalar[i] - lo) / (hi - lo) : 1);
        } else {
            c = HeatColor(fb.scalar[i] / hi);
        }
        for (int k = 0; k < 3; ++k) fb.rgb[3 * i + k] = static_cast<float>(c[k]);
    }
}

}  // namespace

RenderResult Render(const Scene& scene, const RenderSettings& settings) {
    const auto start = Clock::now();
    RenderResult result;
    result.width = settings.width;
    result.height = settings.height;
    const size_t pixels = static_cast<size_t>(settings.width) * settings.height;
    CheckMemoryFor(pixels * BytesPerPixel, "a " + std::to_string(settings.width) + "×" +
                                               std::to_string(settings.height) + " image");
    Framebuffer fb(pixels);

    std::unique_ptr<tbb::global_control> limit;
    if (settings.threads > 0)
        limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      static_cast<size_t>(settings.threads));
    const CompiledField field(*scene.model, scene.iso, settings.evaluator);
    const PolynomialSpans polynomial(field);
    const TracePlan plan(*scene.model, field, polynomial, settings.evaluator);
    Camera view = settings.camera.value_or(scene.camera);
    if (view.autoFrame)
        if (const SurfaceBounds surface = FindSurfaceBounds(field); !surface.box.IsEmpty())
            view = FrameSurface(surface, view, settings.width, settings.height);
    const PinholeCamera camera(view, settings.width, settings.height);
    // The samples' density on the surface, for the end-point caches.
    RenderSettings shading = settings;
    shading.trajectory.sampleDensity =
        SampleDensity{view.eye,
                      2 * std::tan(0.5 * view.fov * Pi / 180) / settings.height /
                          std::sqrt(std::max(settings.spp, 1)),
                      0};
    const WhittedShader shader(scene, shading, field);
    tbb::enumerable_thread_specific<ThreadState> states([&] {
        ThreadState ts(plan, settings.intersector);
        ts.tracer.SetStepBudget(settings.stepBudget);
        ts.mapping.timed = settings.timeTexturing;
        return ts;
    });
    result.stats.secondsSetup = Seconds(Clock::now() - start);

    const int tilesX = (settings.width + TileSize - 1) / TileSize;
    const int tiles = tilesX * ((settings.height + TileSize - 1) / TileSize);
    // Progress counts tile rows, not tiles: a slow scene with few tiles still moves the bar.
    const long long rows = static_cast<long long>(tiles) * TileSize;
    std::atomic<long long> rowsDone{0};
    std::atomic<bool> stop{false};
    std::mutex progressMutex;
    tbb::parallel_for(
        tbb::blocked_range<int>(0, tiles, 1), [&](const tbb::blocked_range<int>& range) {
            ThreadState& ts = states.local();
            const EvaluationCounters before = ThreadEvaluationCounters();
            const auto tileStart = Clock::now();
            const double cpuStart = ThreadCpuSeconds();  // a task runs on one thread throughout
            std::vector<Vec3> offsets;
            for (int tile = range.begin(); tile != range.end(); ++tile) {
                const int x0 = (tile % tilesX) * TileSize, y0 = (tile / tilesX) * TileSize;
                for (int y = y0; y < y0 + TileSize; ++y) {
                    if (stop.load(std::memory_order_relaxed)) return;
                    if (settings.cancelled && settings.cancelled()) {
                        stop = true;
                        return;
                    }
                    if (y < settings.height)
                        for (int x = x0; x < std::min(x0 + TileSize, settings.width); ++x)
                            RenderPixel(shader, camera, settings, ts, x, y, offsets, fb);
                    const long long done = ++rowsDone;
                    if (settings.progress && progressMutex.try_lock()) {
                        settings.progress(static_cast<double>(done) / static_cast<double>(rows));
                        progressMutex.unlock();
                    }
                }
            }
            const EvaluationCounters& after = ThreadEvaluationCounters();
            ts.stats.fieldEvaluations += after.fields - before.fields;
            ts.stats.boundEvaluations += after.bounds - before.bounds;
            ts.stats.secondsThreads += Seconds(Clock::now() - tileStart);
            ts.stats.secondsThreadsCpu += ThreadCpuSeconds() - cpuStart;
        });

    result.camera = view;
    result.cancelled = stop;
    for (const ThreadState& ts : states) AddThreadStats(ts, result.stats);
    result.stats.cache = shader.Mapper().CacheCounts();
    ColourScalarAov(settings.aov, fb, result);
    result.rgb = std::move(fb.rgb);
    result.stats.secondsTotal = Seconds(Clock::now() - start);
    return result;
}

const NamedChoices<Aov>& AovNames() {
    static const NamedChoices<Aov> names = {{"none", Aov::None},
                                            {"normal", Aov::Normal},
                                            {"depth", Aov::Depth},
                                            {"weights", Aov::Weights},
                                            {"primitive", Aov::Primitive},
                                            {"steps", Aov::Steps},
                                            {"uv", Aov::Uv},
                                            {"trajectory-steps", Aov::TrajectorySteps}};
    return names;
}

const NamedChoices<Filter>& FilterNames() {
    static const NamedChoices<Filter> names = {{"box", Filter::Box},
                                               {"gaussian", Filter::Gaussian}};
    return names;
}

const NamedChoices<Intersector>& IntersectorNames() {
    static const NamedChoices<Intersector> names = {{"polynomial", Intersector::Polynomial},
                                                    {"segment", Intersector::Segment},
                                                    {"sphere", Intersector::Sphere}};
    return names;
}

StatFields FieldsOf(const RenderStats& s) {
    return {
        {"seconds_total", s.secondsTotal},
        {"seconds_setup", s.secondsSetup},
        {"seconds_threads", s.secondsThreads},
        {"seconds_threads_cpu", s.secondsThreadsCpu},
        {"seconds_texturing", s.secondsTexturing},
        {"rays", s.Rays()},
        {"camera_rays", s.cameraRays},
        {"shadow_rays", s.shadowRays},
        {"reflection_rays", s.reflectionRays},
        {"field_evaluations", s.fieldEvaluations},
        {"field_evaluations_per_ray", s.FieldEvaluationsPerRay()},
        {"bound_evaluations", s.boundEvaluations},
        {"sphere_fallbacks", s.sphereFallbacks},
        {"step_budget_fallbacks", s.budgetFallbacks},
        {"trajectories", s.mapping.trajectories},
        {"trajectory_steps", s.mapping.trajectorySteps},
        {"trajectory_evaluations", s.mapping.trajectoryEvaluations},
        {"trajectory_fallbacks", s.mapping.fallbacks},
        {"closed_form_mappings", s.mapping.closedForm},
        {"interpolated_mappings", s.mapping.interpolated},
        {"path_mappings", s.mapping.pathMappings},
        {"cache_blocks", s.cache.blocks},
        {"cache_blocks_accepted", s.cache.accepted},
        {"cache_paths", s.cache.nodePaths},
    };
}

}  // namespace blobtex
