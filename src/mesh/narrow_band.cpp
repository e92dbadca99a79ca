#include "blobtex/mesh/narrow_band.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <unordered_map>

#include "blobtex/core/error.h"
#include "blobtex/mesh/lattice_volume.h"

namespace blobtex {

namespace {

// Cells per block side: OpenVDB's leaf nodes are 8³ lattice points.
constexpr int BlockSide = LatticeLeaf::Side;
// Leaves per chunk of the lattice handed to OpenVDB (about 1.3 MB): the plugin frees each
// chunk once copied, so the peak exceeds OpenVDB's own grid by about one chunk.
constexpr size_t LeavesPerChunk = 512;

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

struct BlockIndex {
    int x = 0, y = 0, z = 0;
    bool operator==(const BlockIndex&) const = default;
    auto operator<=>(const BlockIndex&) const = default;
    BlockIndex operator+(const BlockIndex& o) const { return {x + o.x, y + o.y, z + o.z}; }
};
struct BlockIndexHash {
    size_t operator()(const BlockIndex& b) const noexcept {
        return (static_cast<size_t>(static_cast<uint32_t>(b.x)) * 73856093u) ^
               (static_cast<size_t>(static_cast<uint32_t>(b.y)) * 19349663u) ^
               (static_cast<size_t>(static_cast<uint32_t>(b.z)) * 83492791u);
    }
};

// Blocks [lo, hi), half-open in every axis.
struct BlockRange {
    BlockIndex lo, hi;
    int64_t Count() const {
        return static_cast<int64_t>(hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
    }
};

struct Classification {
    std::vector<BlockIndex> straddling;  // blocks whose cells can hold the surface
    std::vector<BlockRange> inside;      // ranges wholly inside (F > T)
    void Append(const Classification& o) {
        straddling.insert(straddling.end(), o.straddling.begin(), o.straddling.end());
        inside.insert(inside.end(), o.inside.begin(), o.inside.end());
    }
};

class BandBuilder {
  public:
    BandBuilder(const CompiledField& field, double cell) : field_(field), cell_(cell) {}

    // The octree over blocks: a range whose ball the field's bounds keep on one side of T
    // is decided whole; the others are split until single blocks. Large ranges split in
    // parallel, their children's results concatenated in order (deterministic).
    void Classify(const BlockRange& r, Classification& out) const {
        const Box box{cell_ * BlockSide * Vec3(r.lo.x, r.lo.y, r.lo.z),
                      cell_ * BlockSide * Vec3(r.hi.x, r.hi.y, r.hi.z)};
        const RegionBound bound = field_.Bound(Ball::Bounding(box));
        const double iso = field_.Iso();
        if (bound.value.hi < iso) return;
        if (bound.value.lo > iso) {
            out.inside.push_back(r);
            return;
        }
        if (r.Count() == 1) {
            out.straddling.push_back(r.lo);
            return;
        }
        std::vector<BlockRange> children;
        const BlockIndex mid{(r.lo.x + r.hi.x) / 2, (r.lo.y + r.hi.y) / 2, (r.lo.z + r.hi.z) / 2};
        for (int c = 0; c < 8; ++c) {
            BlockRange child = r;
            const auto split = [&](int bit, int lo, int m, int hi, int& childLo, int& childHi) {
                if (hi - lo < 2) return bit == 0;  // not split on this axis: only the lower
                if (bit)
                    childLo = m;
                else
                    childHi = m;
                return true;
            };
            if (split(c & 1, r.lo.x, mid.x, r.hi.x, child.lo.x, child.hi.x) &&
                split(c & 2, r.lo.y, mid.y, r.hi.y, child.lo.y, child.hi.y) &&
                split(c & 4, r.lo.z, mid.z, r.hi.z, child.lo.z, child.hi.z))
                children.push_back(child);
        }
        if (r.Count() < 512) {
            for (const BlockRange& child : children) Classify(child, out);
            return;
        }
        std::vector<Classification> parts(children.size());
        tbb::parallel_for(size_t{0}, children.size(),
                          [&](size_t i) { Classify(children[i], parts[i]); });
        for (const Classification& part : parts) out.Append(part);
    }

    // Block b's lattice points (its lower corner is point 8b) that are corners of cells of a
    // straddling block: all of them when b straddles; for a straddling lower neighbour b - d
    // (d ∈ {0, 1}³), the face, edge or corner of b it touches. `neighbours` has bit
    // d.x + 2 d.y + 4 d.z set when b - d straddles. Evaluates them (F − T stored as T − F, so
    // inside is negative, OpenVDB's convention) and gives the others the sign of an evaluated
    // one: a block that does not straddle has one sign over its closed box.
    uint64_t FillLeaf(const BlockIndex& b, uint8_t neighbours, LatticeLeaf& leaf,
                      std::vector<uint32_t>& active) const {
        const Vec3 lo = cell_ * BlockSide * Vec3(b.x, b.y, b.z);
        field_.ActiveOver(Box{lo, lo + Vec3(cell_ * (BlockSide - 1))}, active);
        const double iso = field_.Iso();
        leaf.origin = {BlockSide * b.x, BlockSide * b.y, BlockSide * b.z};
        uint64_t evaluated = 0;
        float knownSign = 0;
        for (int i = 0; i < BlockSide; ++i)
            for (int j = 0; j < BlockSide; ++j)
                for (int k = 0; k < BlockSide; ++k) {
                    bool need = false;
                    for (int d = 0; d < 8 && !need; ++d)
                        need = (neighbours >> d & 1) && (!(d & 1) || i == 0) &&
                               (!(d & 2) || j == 0) && (!(d & 4) || k == 0);
                    if (!need) continue;
                    const int n = LatticeLeaf::Index(i, j, k);
                    const Vec3 p = lo + cell_ * Vec3(i, j, k);
                    leaf.values[n] = static_cast<float>(iso - field_.Value(p, active));
                    leaf.active[n] = true;
                    knownSign = leaf.values[n] < 0 ? -1.0f : 1.0f;
                    ++evaluated;
                }
        const float fill = knownSign * static_cast<float>(std::max(iso, 1e-3));
        for (int n = 0; n < LatticeLeaf::Size; ++n)
            if (!leaf.active[n]) leaf.values[n] = fill;
        return evaluated;
    }

  private:
    const CompiledField& field_;
    double cell_;
};

int FloorDiv(int64_t a, int b) { return static_cast<int>(a >= 0 ? a / b : -((-a + b - 1) / b)); }

}  // namespace

NarrowBandPolygons PolygonizeNarrowBand(const CompiledField& field, double cell,
                                        NarrowBandStats* stats,
                                        const std::function<void(double)>& progress) {
    NarrowBandStats local;
    NarrowBandStats& s = stats ? *stats : local;
    s = {};
    NarrowBandPolygons out;
    const Box& bounds = field.Bounds();
    if (bounds.IsEmpty()) return out;
    const Vec3 across = bounds.Extent() / cell;
    const double most = std::max({across.x, across.y, across.z});
    if (!(most <= MaxCellsAcross))
        throw Error("the lattice would be " + std::to_string(static_cast<long long>(most)) +
                    " cells across the model; at most " + std::to_string(MaxCellsAcross) +
                    " (use a larger --cell or a smaller --resolution)");
    // One cell of margin on each side, so the surface never touches the lattice's edge.
    const auto blockOf = [&](double x) {
        return FloorDiv(static_cast<int64_t>(std::floor(x / cell)), BlockSide);
    };
    const BlockRange all{
        {blockOf(bounds.lo.x - cell), blockOf(bounds.lo.y - cell), blockOf(bounds.lo.z - cell)},
        {blockOf(bounds.hi.x + cell) + 1, blockOf(bounds.hi.y + cell) + 1,
         blockOf(bounds.hi.z + cell) + 1}};

    auto start = Clock::now();
    const BandBuilder builder(field, cell);
    Classification classes;
    builder.Classify(all, classes);
    std::sort(classes.straddling.begin(), classes.straddling.end());
    s.blocksStraddling = classes.straddling.size();
    s.secondsClassify = SecondsSince(start);

    start = Clock::now();
    // The blocks whose points are corners of a straddling block's cells: each straddling
    // block and its 7 upper neighbours.
    std::unordered_map<BlockIndex, uint8_t, BlockIndexHash> neighbourMasks;
    neighbourMasks.reserve(classes.straddling.size() * 2);
    for (const BlockIndex& b : classes.straddling)
        for (int d = 0; d < 8; ++d)
            neighbourMasks[b + BlockIndex{d & 1, (d >> 1) & 1, (d >> 2) & 1}] |=
                static_cast<uint8_t>(1u << d);
    std::vector<std::pair<BlockIndex, uint8_t>> blocks(neighbourMasks.begin(),
                                                       neighbourMasks.end());
    std::sort(blocks.begin(), blocks.end());

    LatticeVolume volume;
    volume.background = static_cast<float>(std::max(field.Iso(), 1e-3));
    for (const BlockRange& r : classes.inside)
        volume.inside.push_back(
            {{BlockSide * r.lo.x, BlockSide * r.lo.y, BlockSide * r.lo.z},
             {BlockSide * r.hi.x - 1, BlockSide * r.hi.y - 1, BlockSide * r.hi.z - 1}});
    for (size_t first = 0; first < blocks.size(); first += LeavesPerChunk)
        volume.leafChunks.emplace_back(std::min(LeavesPerChunk, blocks.size() - first));
    const auto leafOf = [&](size_t i) -> LatticeLeaf& {
        return volume.leafChunks[i / LeavesPerChunk][i % LeavesPerChunk];
    };
    std::atomic<uint64_t> evaluated{0}, done{0};
    std::mutex progressMutex;
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, blocks.size(), 16),
        [&](const tbb::blocked_range<size_t>& range) {
            std::vector<uint32_t> items;
            uint64_t n = 0;
            for (size_t i = range.begin(); i != range.end(); ++i)
                n += builder.FillLeaf(blocks[i].first, blocks[i].second, leafOf(i), items);
            evaluated += n;
            const uint64_t finished = done += range.size();
            if (progress && progressMutex.try_lock()) {
                progress(static_cast<double>(finished) / static_cast<double>(blocks.size()));
                progressMutex.unlock();
            }
        });
    s.pointsEvaluated = evaluated;
    s.voxelsActive = evaluated;  // every evaluated point is stored active
    s.secondsEvaluate = SecondsSince(start);

    start = Clock::now();
    const LatticePolygons polygons = VolumeToMesh(volume);
    out.points.reserve(polygons.points.size());
    for (const auto& p : polygons.points) out.points.push_back(cell * Vec3(p[0], p[1], p[2]));
    // With negative values inside, volumeToMesh winds its polygons counter-clockwise seen
    // from outside: the order glTF, PLY and OBJ take (Mesher tests check it).
    out.quads = polygons.quads;
    out.triangles = polygons.triangles;
    s.secondsPolygonize = SecondsSince(start);
    return out;
}

}  // namespace blobtex
