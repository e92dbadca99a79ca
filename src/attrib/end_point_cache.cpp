#include "blobtex/attrib/end_point_cache.h"

#include <cmath>
#include <limits>

#include "blobtex/blobtree/primitive.h"

namespace blobtex {

namespace {

// Samples along a coarse block's side for its paths to pay: at 15-20 (a render of the default
// scene at 240×320, 4 spp) filling blocks costs what it saves; at 22-31 (360×480) it saves 9%
// of the render's instructions, at 29-41 (480×640) 13%.
constexpr double MinSamplesAcross = 20;
constexpr int64_t IndexLimit = (int64_t{1} << 20) - 4;  // 21 bits a coordinate in a key

uint64_t Pack(const std::array<int64_t, 3>& n) {
    uint64_t key = 0;
    for (int a = 0; a < 3; ++a) key |= static_cast<uint64_t>(n[a] + (int64_t{1} << 20)) << (21 * a);
    return key;
}

// The quadratic Lagrange weights of the nodes at 0, 1, 2 at s.
std::array<double, 3> QuadraticWeights(double s) {
    return {0.5 * (s - 1) * (s - 2), s * (2 - s), 0.5 * s * (s - 1)};
}

// The triquadratic interpolant of a block's 27 node values at s ∈ [0, 2]³ (in spacings).
Vec3 Interpolate(const std::array<Vec3, 27>& v, const Vec3& s) {
    const std::array<double, 3> wx = QuadraticWeights(s.x), wy = QuadraticWeights(s.y),
                                wz = QuadraticWeights(s.z);
    Vec3 sum(0);
    for (int i = 0; i < 3; ++i) {
        Vec3 plane(0);
        for (int j = 0; j < 3; ++j) {
            const Vec3* row = &v[(i * 3 + j) * 3];
            plane += wy[j] * (wz[0] * row[0] + wz[1] * row[1] + wz[2] * row[2]);
        }
        sum += wx[i] * plane;
    }
    return sum;
}

bool IsNan(const Vec3& v) { return std::isnan(v.x); }

std::atomic<uint64_t> nextCacheId{1};

// The nodes' paths at a hundredth of the samples' tolerance: their errors, not the
// interpolant's, would otherwise decide the blocks' tests (smooth blocks' interpolants are
// within 1e-5 R of the nodes), and the end points interpolated are then closer to the exact
// ones than traced ones are (Bogacki–Shampine's error at 1e-3 R reaches 1e-4 R near the neck of the
// default scene; at 1e-5 R, 1e-6 R).
TrajectorySettings NodeSettings(const PrimitiveContext& ctx, TrajectorySettings s) {
    const OdeMethod method = OdeMethodOf(s.integrator.value_or(DefaultIntegrator(ctx)));
    s.toleranceScale = 0.01 * s.toleranceScale.value_or(DefaultToleranceScale(method));
    return s;
}

// The last blocks a thread ended in, so that consecutive samples (a pixel's, a tile's) find
// theirs without a lock: where the block sits in S's space and its spacing.
struct Memo {
    uint64_t cache = 0;
    Vec3 lo{0};
    double spacing = 0;  // the block's side is 2 spacings
    const void* block = nullptr;
    bool Holds(const Vec3& p) const {
        const Vec3 hi = lo + 2 * spacing;
        return p.x >= lo.x && p.y >= lo.y && p.z >= lo.z && p.x < hi.x && p.y < hi.y && p.z < hi.z;
    }
};
thread_local std::array<Memo, 4> memos;
thread_local unsigned nextMemo = 0;

}  // namespace

EndPointCache::EndPointCache(const PrimitiveContext& ctx, const TrajectorySettings& settings,
                             std::shared_ptr<Budget> budget)
    : ctx_(ctx),
      settings_(settings),
      nodeSettings_(NodeSettings(ctx, settings)),
      spacing_(settings.cacheSpacingScale * ctx.supportRadiusInBlend),
      tolerance_(settings.cacheToleranceScale * ctx.primitive->GetSkeleton().MaxSupportRadius()),
      id_(nextCacheId.fetch_add(1)),
      budget_(std::move(budget)) {
    // A block's side in world space, through the transforms above S (warps: as in S's space).
    Affine blendFromWorld;
    bool affine = true;
    for (const Node* n : ctx.rootToBlend) {
        const Affine* down = n->AffineToChild();
        affine &= down != nullptr;
        if (down) blendFromWorld = Compose(*down, blendFromWorld);
    }
    blockSideWorld_ = 2 * spacing_ * (affine ? SpectralNorm(blendFromWorld.Inverse().linear) : 1.0);
}

EndPointCache::~EndPointCache() = default;

EndPointCache::Counts EndPointCache::GetCounts() const {
    return {blocks_.load(), accepted_.load(), nodePaths_.load()};
}

Vec3 EndPointCache::EndFrom(const Vec3& pS, TrajectoryResult& r) const {
    constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
    const Skeleton& skeleton = ctx_.primitive->GetSkeleton();
    const Vec3 pC = PrimitiveFromBlend(ctx_, pS);
    const SkeletonQuery q = skeleton.Closest(pC);
    if (!(q.distance > 0)) return Vec3(NaN);
    // Beyond C's L = 0 surface the path would run radially out (k = 0 there): the end point's
    // continuation is the radial projection.
    const Vec3 radial = OntoSupportBoundary(q, pC);
    if (q.distance >= q.supportRadius) return Vec3(0);
    const TrajectoryResult t = TraceFromBlend(ctx_, pS, nodeSettings_);
    r.paths += t.paths;
    r.steps += t.steps;
    r.evaluations += t.evaluations;
    nodePaths_.fetch_add(static_cast<uint64_t>(t.paths), std::memory_order_relaxed);
    if (t.status == TrajectoryStatus::Fallback) return Vec3(NaN);
    const SkeletonQuery e = skeleton.Closest(t.endLocal);
    return e.distance > 0 ? OntoSupportBoundary(e, t.endLocal) - radial : Vec3(NaN);
}

Vec3 EndPointCache::NodeEnd(const std::array<int64_t, 3>& n, TrajectoryResult& r) const {
    const uint64_t key = MixKey(Pack(n));
    Shard& shard = shards_[key >> (64 - ShardBits)];
    {
        std::lock_guard<std::mutex> lock(shard.mutex);
        if (const Vec3* end = shard.nodes.Find(key)) return *end;
    }
    const double h = FinestSpacing();
    const Vec3 p(static_cast<double>(n[0]) * h, static_cast<double>(n[1]) * h,
                 static_cast<double>(n[2]) * h);
    const Vec3 end = EndFrom(p, r);
    std::lock_guard<std::mutex> lock(shard.mutex);
    shard.nodes.Insert(key, end);
    return end;
}

const EndPointCache::Block* EndPointCache::Find(int level, const std::array<int64_t, 3>& index,
                                                TrajectoryResult& r) const {
    const uint64_t key = MixKey(~Pack(index) + static_cast<uint64_t>(level));  // never 0
    Shard& shard = shards_[key >> (64 - ShardBits)];
    {
        std::lock_guard<std::mutex> lock(shard.mutex);
        if (const Block* const* block = shard.blocks[level].Find(key)) return *block;
    }
    if (budget_ && budget_->fetch_sub(1, std::memory_order_relaxed) <= 0) return nullptr;
    auto block = std::make_unique<Block>();
    block->accepted = true;
    bool someStraight = false;  // some node's correction is 0 (block->straight: every node's)
    const int64_t stride = int64_t{1} << (Levels - 1 - level);  // in the finest lattice
    for (int i = 0; i < 27 && block->accepted; ++i) {
        const std::array<int64_t, 3> n = {(2 * index[0] + i / 9) * stride,
                                          (2 * index[1] + i / 3 % 3) * stride,
                                          (2 * index[2] + i % 3) * stride};
        block->end[i] = NodeEnd(n, r);
        block->accepted = !IsNan(block->end[i]);
        block->straight &= block->end[i] == Vec3(0);
        someStraight |= block->end[i] == Vec3(0);
    }
    // The interpolant's error is largest near the sub-cells' centres: test two opposite ones.
    // Where corrections of 0 (straight paths, or starts beyond C's L = 0 surface) meet
    // non-zero ones, the correction leaves 0 with a jump in its second derivative: the
    // interpolant's error is then a band across the block that the two centres can miss
    // (1.06e-4 R at a start between them on the default scene), so all eight are tested.
    const int tests = someStraight && !block->straight ? 8 : 2;
    const double h = Spacing(level);
    const Vec3 origin = 2.0 * h *
                        Vec3(static_cast<double>(index[0]), static_cast<double>(index[1]),
                             static_cast<double>(index[2]));
    for (int k = 0; k < tests && block->accepted; ++k) {
        const Vec3 s = tests == 2 ? Vec3(k == 0 ? 0.5 : 1.5)
                                  : Vec3(k & 1 ? 1.5 : 0.5, k & 2 ? 1.5 : 0.5, k & 4 ? 1.5 : 0.5);
        const Vec3 end = EndFrom(origin + s * h, r);
        block->straight &= end == Vec3(0);
        block->accepted =
            !IsNan(end) && glm::length(Interpolate(block->end, s) - end) <= tolerance_;
    }
    blocks_.fetch_add(1, std::memory_order_relaxed);
    accepted_.fetch_add(block->accepted, std::memory_order_relaxed);
    std::lock_guard<std::mutex> lock(shard.mutex);
    const Block* stored = shard.blocks[level].Insert(key, block.get());
    if (stored == block.get()) shard.owned.push_back(std::move(block));  // else another thread's
    return stored;
}

TrajectoryResult EndPointCache::Trace(const Vec3& pWorld) const {
    TrajectoryResult r;
    // Where the samples are too sparse for a block's paths to pay, every path is traced.
    const SampleDensity* density = settings_.sampleDensity ? &*settings_.sampleDensity : nullptr;
    if (!density || !density->AtMost(pWorld, blockSideWorld_ / MinSamplesAcross))
        return TraceToSkeletonSurface(ctx_, pWorld, settings_);
    const Vec3 pS = BlendFromWorld(ctx_, pWorld);
    r.endLocal = PrimitiveFromBlend(ctx_, pS);
    if (!ctx_.blend) return r;

    // The thread's last blocks first; then down the levels from the coarsest block around pS
    // until one is accepted.
    const Memo* memo = nullptr;
    for (const Memo& m : memos)
        if (m.cache == id_ && m.Holds(pS)) memo = &m;
    Memo found;
    if (!memo) {
        for (int level = 0; level < Levels; ++level) {
            const double h = Spacing(level);
            std::array<int64_t, 3> index{};
            bool inRange = true;
            for (int a = 0; a < 3; ++a) {
                const double b = std::floor(0.5 * pS[a] / h);
                inRange &= std::abs(b) < static_cast<double>(IndexLimit >> (Levels - level));
                index[a] = inRange ? static_cast<int64_t>(b) : 0;
            }
            const Block* block = inRange ? Find(level, index, r) : nullptr;
            if (!block) break;  // out of the lattice's range, or of the budget
            if (!block->accepted && level + 1 < Levels) continue;
            found = {id_,
                     2 * h *
                         Vec3(static_cast<double>(index[0]), static_cast<double>(index[1]),
                              static_cast<double>(index[2])),
                     h, block};
            memos[nextMemo++ % memos.size()] = found;
            memo = &found;
            break;
        }
    }
    const Block* block = memo ? static_cast<const Block*>(memo->block) : nullptr;
    if (block && block->accepted) {
        if (block->straight) return r;  // every path there straight: C's closed form
        r.status = TrajectoryStatus::Converged;
        const Vec3 pC = r.endLocal;  // the start in C's space
        r.endLocal = OntoSupportBoundary(ctx_.primitive->GetSkeleton().Closest(pC), pC) +
                     Interpolate(block->end, (pS - memo->lo) / memo->spacing);
        r.interpolated = true;
        return r;
    }
    TrajectoryResult t = TraceFromBlend(ctx_, pS, settings_);
    t.paths += r.paths;
    t.steps += r.steps;
    t.evaluations += r.evaluations;
    return t;
}

}  // namespace blobtex
