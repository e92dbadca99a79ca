// Beyond the paper: eq. 7's end point, interpolated where it is smooth. The end point q(p) of
// the path from a start p is a smooth function of p wherever the paths are (their kinks at
// support boundaries make it C¹ at worst), and the samples of a render start a fraction of a
// texel apart: tracing each of them repeats nearly the same path. The cache covers S's space
// with a lattice of spacing h and fills, on first use, the block of 3×3×3 nodes (side 2h)
// around a start: it traces the 27 nodes' paths and two more from the centres of opposite
// sub-cells (all eight where straight paths meet bent ones), and accepts the block when the
// triquadratic interpolant of the nodes predicts those within the tolerance (the
// interpolant's error is third order, largest near the sub-cells' centres; a kink or a failed
// path inside the block shows there too). What is
// interpolated is the end point's correction over the straight radial end (docs/maths.md). A
// rejected block is covered by blocks of half the spacing (whose nodes include its own);
// starts in blocks rejected there are traced as before.
//
// Deterministic for any thread count: a node's end point is a function of the node alone, a
// block's verdict of its nodes and test points, so whichever thread fills a block fills it
// alike. Memory is bounded by a budget of blocks shared by a mapper's caches; beyond it starts
// are traced.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "blobtex/attrib/trajectory.h"
#include "blobtex/core/flat_key_map.h"

namespace blobtex {

class EndPointCache {
  public:
    // Blocks a mapper's caches may hold together (each ~2.1 kB with its nodes and the maps'
    // overhead: the default render's 2 045 blocks raised its peak memory from 21.3 to 25.6 MB).
    using Budget = std::atomic<int64_t>;
    EndPointCache(const PrimitiveContext& ctx, const TrajectorySettings& settings,
                  std::shared_ptr<Budget> budget);
    ~EndPointCache();
    EndPointCache(const EndPointCache&) = delete;
    EndPointCache& operator=(const EndPointCache&) = delete;

    // As TraceToSkeletonSurface(ctx, pWorld, settings): straight starts in closed form, others
    // interpolated in accepted blocks (`interpolated`; `paths` and `evaluations` count what
    // filling the block took, if this call filled it) or traced.
    TrajectoryResult Trace(const Vec3& pWorld) const;

    struct Counts {
        uint64_t blocks = 0, accepted = 0, nodePaths = 0;
    };
    Counts GetCounts() const;

  private:
    struct Block {
        bool accepted = false;
        bool straight = true;  // every node's and test point's path is straight
        // The nodes' end points on C's L = 0 surface less their straight paths' (C's space).
        std::array<Vec3, 27> end{};
    };
    // Blocks of side 2h at level 0; a level's rejected blocks are covered by the next level's
    // of half the side, whose nodes include theirs.
    static constexpr int Levels = 2;
    // Keyed by a mix of the lattice index (a bijection, never 0); a shard by the key's top
    // bits, a slot in its tables by the low ones.
    struct Shard {
        std::mutex mutex;
        std::array<FlatKeyMap<const Block*>, Levels> blocks;
        std::vector<std::unique_ptr<Block>> owned;  // the blocks' storage
        FlatKeyMap<Vec3> nodes;                     // by finest index; NaN: the path failed
    };
    static constexpr int ShardBits = 6;

    double Spacing(int level) const { return spacing_ / static_cast<double>(1 << level); }
    double FinestSpacing() const { return Spacing(Levels - 1); }
    // The block of a level whose lowest node is 2·index (in that level's spacings), filled on
    // first use; the paths and evaluations that took are added to r. Null beyond the budget.
    const Block* Find(int level, const std::array<int64_t, 3>& index, TrajectoryResult& r) const;
    // The end point of the path from the finest lattice's point n (NaN if it failed).
    Vec3 NodeEnd(const std::array<int64_t, 3>& n, TrajectoryResult& r) const;
    // The end point of the path from pS on C's L = 0 surface (NaN if it failed).
    Vec3 EndFrom(const Vec3& pS, TrajectoryResult& r) const;

    const PrimitiveContext& ctx_;
    TrajectorySettings settings_, nodeSettings_;
    const double spacing_, tolerance_;
    double blockSideWorld_ = 0;
    const uint64_t id_;  // tells this cache's blocks in the threads' memos from others'
    std::shared_ptr<Budget> budget_;
    mutable std::array<Shard, size_t{1} << ShardBits> shards_;
    mutable std::atomic<uint64_t> blocks_{0}, accepted_{0}, nodePaths_{0};
};

}  // namespace blobtex
