// Queries of a scene at many points at once, for callers that hold their points in arrays (the
// Python module, `blobtex bench queries`): the compiled field and its gradient, the eq.-3
// weights, projection onto the surface, a primitive's (u, v) under a mapping (eq. 7 in blends),
// the eq.-3 colour, and the eq.-7 path itself. Each point is answered exactly as `blobtex probe`
// answers it, independently of the others, and the points are spread over threads by oneTBB:
// the results do not depend on the thread count.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/blobtree/compiled_field.h"
#include "blobtex/scene/scene.h"

namespace blobtex {

// `count` points stored as x, y, z triples (a row-major (count, 3) array).
struct PointArray {
    const double* xyz = nullptr;
    size_t count = 0;
    Vec3 operator[](size_t i) const { return {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}; }
};

// The index of the first point of [begin, end) with a coordinate that is not finite.
std::optional<size_t> FirstNonFinite(PointArray p, size_t begin, size_t end);

// A primitive's mapping at each point: (u, v) pairs, the method (a MappingMethod, or
// UvOutside where the primitive has no eq.-3 weight: (u, v) and end are NaN there), the
// trajectory's accepted steps and the path's end point (PrimitiveMapping::end).
inline constexpr int8_t UvOutside = -1;
struct UvArrays {
    double* uv = nullptr;      // count × 2
    int8_t* method = nullptr;  // count
    int32_t* steps = nullptr;  // count
    double* end = nullptr;     // count × 3
};

struct QuerySettings {
    TrajectorySettings trajectory;
    AuxiliaryWeight auxiliaryWeight = AuxiliaryWeight::Linear;
};

class PointQueries {
  public:
    // The scene must outlive the queries; the field is compiled here, texture mappers on first
    // use of each mapping mode.
    explicit PointQueries(const Scene& scene, const QuerySettings& settings = {});
    ~PointQueries();

    const CompiledField& Field() const { return field_; }
    // The index in scene.primitives of the primitive named `name`.
    std::optional<size_t> FindPrimitive(std::string_view name) const;

    // Each writes one result per point; `threads` 0 means all cores. Each checks its points as
    // it goes (in the pass that reads them anyway) and returns the index of the first one with
    // a coordinate that is not finite, if any: the results are then incomplete.
    using Checked = std::optional<size_t>;
    Checked Values(PointArray p, double* out, int threads) const;
    Checked Gradients(PointArray p, double* out3, int threads) const;
    // out is count × primitives (the scene's primitives in file order); 0 where one has none.
    Checked Weights(PointArray p, double* out, int threads) const;
    // The point moved onto F = iso along the gradient (as `probe --onto-surface`); where that
    // fails, NaN and ok = 0.
    Checked Project(PointArray p, double* out3, uint8_t* ok, int threads) const;
    Checked Uvs(PointArray p, size_t primitive, MappingMode mode, const UvArrays& out,
                int threads) const;
    // The eq.-3 colour (linear RGB) of the mapped textures; NaN where no primitive has weight.
    Checked Colors(PointArray p, MappingMode mode, double* out3, int threads) const;
    // The eq.-7 path of primitive's trajectory from p in world space, start to end on its L = 0
    // surface (a straight finish included); just {p} where the primitive has no weight at p.
    std::vector<Vec3> Trajectory(const Vec3& p, size_t primitive) const;

    const TextureMapper& Mapper(MappingMode mode) const;

  private:
    const Scene& scene_;
    QuerySettings settings_;
    CompiledField field_;
    double projectionStep_ = 0;
    std::unordered_map<const Primitive*, size_t> index_;
    mutable std::mutex mappersMutex_;
    mutable std::map<MappingMode, std::unique_ptr<TextureMapper>> mappers_;
    mutable std::unique_ptr<PrimitiveContexts> contexts_;
};

}  // namespace blobtex
