#include "blobtex/query/point_queries.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include "blobtex/blobtree/surface_projection.h"
#include "blobtex/blobtree/warp.h"
#include "blobtex/skeleton/skeleton.h"

namespace blobtex {

namespace {

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

// Calls body(begin, end) over the points in chunks of at least `grain` points (chunks start at
// multiples of `align`), on `threads` threads (0: all cores), after checking each chunk's
// points; returns the first point that is not finite (its chunk is skipped).
template <class Body>
std::optional<size_t> ForCheckedChunks(PointArray p, int threads, const Body& body,
                                       size_t grain = 64, size_t align = 1) {
    constexpr size_t None = std::numeric_limits<size_t>::max();
    std::atomic<size_t> firstBad{None};
    const size_t blocks = (p.count + align - 1) / align;
    const auto run = [&] {
        tbb::parallel_for(
            tbb::blocked_range<size_t>(0, blocks, std::max<size_t>(1, grain / align)),
            [&](const tbb::blocked_range<size_t>& r) {
                const size_t begin = r.begin() * align;
                const size_t end = std::min(p.count, r.end() * align);
                if (const auto bad = FirstNonFinite(p, begin, end)) {
                    size_t seen = firstBad.load();
                    while (*bad < seen && !firstBad.compare_exchange_weak(seen, *bad)) {
                    }
                    return;
                }
                body(begin, end);
            });
    };
    if (threads > 0) {
        tbb::task_arena arena(threads);
        arena.execute(run);
    } else {
        run();
    }
    const size_t bad = firstBad.load();
    return bad == None ? std::nullopt : std::optional<size_t>(bad);
}

// The point whose image under the node's space change (Node::ToChild) is q: exact for affine
// transforms; for warps, Newton's method on ToChild(x) = q with the warp's own Jacobian.
Vec3 FromChild(const Node& node, const Vec3& q) {
    if (const Affine* a = node.AffineToChild()) return a->Inverse().Apply(q);
    const Warp* warp = node.WarpToChild();
    if (!warp) return q;
    Vec3 x = q;
    for (int i = 0; i < 50; ++i) {
        const Vec3 r = warp->Inverse(x) - q;
        if (glm::length(r) <= 1e-13 * (1 + glm::length(q))) break;
        const Mat3 j = warp->InverseJacobian(x);
        if (!(std::abs(glm::determinant(j)) > 0)) break;
        x -= glm::inverse(j) * r;
    }
    return x;
}

// A point of the innermost space of `path` (outermost first) in the space above it.
Vec3 OutOf(const std::vector<const Node*>& path, Vec3 p) {
    for (auto it = path.rbegin(); it != path.rend(); ++it) p = FromChild(**it, p);
    return p;
}

}  // namespace

std::optional<size_t> FirstNonFinite(PointArray p, size_t begin, size_t end) {
    // Exponent bits all set: an infinity or a NaN. Integer tests over the whole range first (a
    // loop the compiler vectorises); the point itself only when there is one.
    constexpr uint64_t Exponent = 0x7ff0000000000000ull;
    uint64_t any = 0;
    for (size_t i = 3 * begin; i < 3 * end; ++i) {
        uint64_t bits;
        std::memcpy(&bits, p.xyz + i, sizeof bits);
        any |= static_cast<uint64_t>((bits & Exponent) == Exponent);
    }
    if (!any) return std::nullopt;
    for (size_t i = begin; i < end; ++i)
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(p.xyz[3 * i + k])) return i;
    return std::nullopt;
}

PointQueries::PointQueries(const Scene& scene, const QuerySettings& settings)
    : scene_(scene), settings_(settings), field_(*scene.model, scene.iso) {
    double minRadius = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < scene.primitives.size(); ++i) {
        index_.emplace(scene.primitives[i], i);
        minRadius = std::min(minRadius, scene.primitives[i]->GetSkeleton().MinSupportRadius());
    }
    projectionStep_ = 0.25 * minRadius;  // as `probe --onto-surface`
}

PointQueries::~PointQueries() = default;

std::optional<size_t> PointQueries::FindPrimitive(std::string_view name) const {
    for (size_t i = 0; i < scene_.primitives.size(); ++i)
        if (scene_.primitives[i]->Name() == name) return i;
    return std::nullopt;
}

const TextureMapper& PointQueries::Mapper(MappingMode mode) const {
    const std::lock_guard lock(mappersMutex_);
    std::unique_ptr<TextureMapper>& m = mappers_[mode];
    if (!m)
        m = std::make_unique<TextureMapper>(
            *scene_.model, scene_.primitives, scene_.textures, scene_.iso, mode,
            settings_.trajectory, AuxiliaryMappingOf(scene_, settings_.auxiliaryWeight), &field_);
    return *m;
}

PointQueries::Checked PointQueries::Values(PointArray p, double* out, int threads) const {
    // Whole batches of the field's per task, so that the batches (and the order in which each
    // point's terms are summed) do not depend on the thread count.
    return ForCheckedChunks(
        p, threads,
        [&](size_t begin, size_t end) {
            field_.Values(p.xyz + 3 * begin, end - begin, out + begin);
        },
        4 * CompiledField::ValuesBatch, CompiledField::ValuesBatch);
}

PointQueries::Checked PointQueries::Gradients(PointArray p, double* out3, int threads) const {
    return ForCheckedChunks(p, threads, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            const Vec3 g = field_.Sample(p[i]).gradient;
            out3[3 * i] = g.x, out3[3 * i + 1] = g.y, out3[3 * i + 2] = g.z;
        }
    });
}

PointQueries::Checked PointQueries::Weights(PointArray p, double* out, int threads) const {
    const size_t n = scene_.primitives.size();
    return ForCheckedChunks(p, threads, [&](size_t begin, size_t end) {
        std::vector<PrimitiveWeight> weights;
        for (size_t i = begin; i < end; ++i) {
            double* row = out + i * n;
            std::fill(row, row + n, 0.0);
            field_.SampleWithShares(p[i], weights);
            for (const PrimitiveWeight& w : weights) row[index_.at(w.primitive)] += w.weight;
        }
    });
}

PointQueries::Checked PointQueries::Project(PointArray p, double* out3, uint8_t* ok,
                                            int threads) const {
    return ForCheckedChunks(p, threads, [&](size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) {
            const SurfaceProjection s =
                ProjectOntoSurface(*scene_.model, scene_.iso, p[i], projectionStep_);
            const Vec3 q = s.point.value_or(Vec3(NaN));
            out3[3 * i] = q.x, out3[3 * i + 1] = q.y, out3[3 * i + 2] = q.z;
            ok[i] = s.point.has_value();
        }
    });
}

PointQueries::Checked PointQueries::Uvs(PointArray p, size_t primitive, MappingMode mode,
                                        const UvArrays& out, int threads) const {
    const Primitive* c = scene_.primitives.at(primitive);
    const TextureMapper& mapper = Mapper(mode);
    return ForCheckedChunks(p, threads, [&](size_t begin, size_t end) {
        std::vector<PrimitiveWeight> weights;
        for (size_t i = begin; i < end; ++i) {
            field_.SampleWithShares(p[i], weights);
            const PrimitiveWeight* w = nullptr;
            for (const PrimitiveWeight& x : weights)
                if (x.primitive == c) w = &x;
            PrimitiveMapping m;
            m.uv = {NaN, NaN};
            m.end = Vec3(NaN);
            if (w) m = mapper.Map(*w, p[i]);
            out.uv[2 * i] = m.uv.u, out.uv[2 * i + 1] = m.uv.v;
            out.method[i] = w ? static_cast<int8_t>(m.method) : UvOutside;
            out.steps[i] = m.steps;
            out.end[3 * i] = m.end.x, out.end[3 * i + 1] = m.end.y, out.end[3 * i + 2] = m.end.z;
        }
    });
}

PointQueries::Checked PointQueries::Colors(PointArray p, MappingMode mode, double* out3,
                                           int threads) const {
    const TextureMapper& mapper = Mapper(mode);
    return ForCheckedChunks(p, threads, [&](size_t begin, size_t end) {
        std::vector<PrimitiveWeight> weights;
        for (size_t i = begin; i < end; ++i) {
            field_.SampleWithShares(p[i], weights);
            const Vec3 c = weights.empty() ? Vec3(NaN) : mapper.Color(weights, p[i]);
            out3[3 * i] = c.x, out3[3 * i + 1] = c.y, out3[3 * i + 2] = c.z;
        }
    });
}

std::vector<Vec3> PointQueries::Trajectory(const Vec3& p, size_t primitive) const {
    const Primitive* c = scene_.primitives.at(primitive);
    std::vector<PrimitiveWeight> weights;
    field_.SampleWithShares(p, weights);
    bool weighted = false;
    for (const PrimitiveWeight& w : weights) weighted |= w.primitive == c;
    if (!weighted) return {p};
    {
        const std::lock_guard lock(mappersMutex_);
        if (!contexts_) contexts_ = std::make_unique<PrimitiveContexts>(*scene_.model, scene_.iso);
    }
    const PrimitiveContext ctx = contexts_->Of(*c);
    std::vector<Vec3> path;  // in the blend's space
    const TrajectoryResult r = TraceToSkeletonSurface(ctx, p, settings_.trajectory, &path);
    // The end on C's L = 0 surface, reached straight from the last point when the §4.2 cull
    // (or C blending with nothing) ended the integration early.
    const Vec3 endLocal = OntoSupportBoundary(c->GetSkeleton().Closest(r.endLocal), r.endLocal);
    const Vec3 end =
        ctx.rigid ? ctx.blendFromPrimitive.Apply(endLocal) : OutOf(ctx.blendToPrimitive, endLocal);
    if (path.empty() || glm::length(end - path.back()) > 1e-12 * (1 + glm::length(end)))
        path.push_back(end);
    for (Vec3& q : path) q = OutOf(ctx.rootToBlend, q);
    path.front() = p;  // exactly the start, not its round trip through the spaces
    return path;
}

}  // namespace blobtex
