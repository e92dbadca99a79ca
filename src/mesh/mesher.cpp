#include "blobtex/mesh/mesher.h"

#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <optional>

#include "blobtex/core/error.h"
#include "blobtex/core/memory_guard.h"
#include "blobtex/mesh/narrow_band.h"
#include "blobtex/mesh/sharp_features.h"
#include "blobtex/mesh/texture_atlas.h"
#include "blobtex/mesh/vertex_projection.h"

namespace blobtex {

namespace {

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// The lattice of the coarse pass that measures the surface's extent.
constexpr int CoarseCellsAcross = 64;

std::string Number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", x);
    return text;
}

// Vertices are projected and coloured in runs of this many consecutive ones, sharing one
// look-up of the items active around them.
constexpr size_t Run = 64;

// The job's phases and their shares of the progress bar.
struct Phase {
    double from, to;
};
constexpr Phase BandPhase{0.0, 0.4}, ColorPhase{0.4, 0.55}, BakePhase{0.55, 1.0};

std::function<void(double)> Within(const std::function<void(double)>& progress, Phase phase) {
    if (!progress) return {};
    return [progress, phase](double f) { progress(phase.from + f * (phase.to - phase.from)); };
}

// The vertex normal where ∇F vanishes (or is not finite): the area-weighted mean of the normals
// of the triangles around it.
void FillMissingNormals(SurfaceMesh& mesh) {
    bool any = false;
    for (const glm::vec3& n : mesh.normals) any = any || n == glm::vec3(0);
    if (!any) return;
    std::vector<Vec3> sums(mesh.positions.size(), Vec3(0));
    for (const auto& t : mesh.triangles) {
        const Vec3 n = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                  mesh.positions[t[2]] - mesh.positions[t[0]]);
        for (uint32_t v : t) sums[v] += n;
    }
    for (size_t v = 0; v < mesh.normals.size(); ++v) {
        if (mesh.normals[v] != glm::vec3(0)) continue;
        const double l = glm::length(sums[v]);
        mesh.normals[v] = glm::vec3(l > 0 && std::isfinite(l) ? sums[v] / l : Vec3(0, 0, 1));
    }
}

// --sharp: the vertices whose cells hold a crease moved onto it (sharp_features.h). A cell
// with more than one vertex (two sheets of the surface crossing it) is left alone: its
// crossings belong to different vertices. Returns how many moved.
uint64_t MoveOntoCreases(const CompiledField& field, const std::vector<Vec3>& latticeVertices,
                         double cell, SurfaceMesh& mesh) {
    const auto cellOf = [&](const Vec3& p) {
        const glm::dvec3 c = glm::floor(p / cell);
        return std::array<int64_t, 3>{static_cast<int64_t>(c.x), static_cast<int64_t>(c.y),
                                      static_cast<int64_t>(c.z)};
    };
    std::map<std::array<int64_t, 3>, int> perCell;
    for (const Vec3& p : latticeVertices) ++perCell[cellOf(p)];
    std::vector<uint8_t> moved(latticeVertices.size());
    tbb::parallel_for(size_t{0}, latticeVertices.size(), [&](size_t v) {
        if (perCell.at(cellOf(latticeVertices[v])) != 1) return;
        if (const auto crease = FindCreaseVertex(field, latticeVertices[v], cell)) {
            mesh.positions[v] = crease->point;
            mesh.normals[v] = glm::vec3(crease->normal);
            moved[v] = 1;
        }
    });
    uint64_t count = 0;
    for (uint8_t m : moved) count += m;
    return count;
}

}  // namespace

double MeshCell(const CompiledField& field, const MeshSettings& settings) {
    if (settings.cell > 0) return settings.cell;
    const Box& supports = field.Bounds();
    if (supports.IsEmpty()) throw Error("the model has no primitives, so no surface to mesh");
    const Vec3 e = supports.Extent();
    const double supportSize = std::max({e.x, e.y, e.z});
    if (!(supportSize > 0) || !std::isfinite(supportSize))
        throw Error("the model's supports have no extent to mesh");
    const NarrowBandPolygons coarse = PolygonizeNarrowBand(field, supportSize / CoarseCellsAcross);
    Box surface;
    for (const Vec3& p : coarse.points) surface.Extend(p);
    // A surface thinner than the coarse cell is not seen: then the supports' extent is used.
    double size = supportSize;
    if (!surface.IsEmpty()) {
        const Vec3 s = surface.Extent();
        size = std::max({s.x, s.y, s.z, supportSize / CoarseCellsAcross});
    }
    return size / settings.resolution;
}

MeshResult BuildMesh(const Scene& scene, const MeshSettings& settings) {
    const auto start = Clock::now();
    std::unique_ptr<tbb::global_control> limit;
    if (settings.threads > 0)
        limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      static_cast<size_t>(settings.threads));
    MeshResult result;
    MeshStats& stats = result.stats;
    SurfaceMesh& mesh = result.mesh;
    const CompiledField field(*scene.model, scene.iso);
    const double cell = MeshCell(field, settings);
    stats.cell = cell;

    // 1. The narrow band and its polygons.
    NarrowBandStats band;
    NarrowBandPolygons polygons =
        PolygonizeNarrowBand(field, cell, &band, Within(settings.progress, BandPhase));
    stats.blocksStraddling = band.blocksStraddling;
    stats.voxelsActive = band.voxelsActive;
    stats.pointsEvaluated = band.pointsEvaluated;
    stats.secondsBand = band.secondsClassify + band.secondsEvaluate;
    stats.secondsPolygonize = band.secondsPolygonize;
    if (polygons.points.empty())
        throw Error("the model has no surface (F ≥ " + Number(scene.iso) +
                    " nowhere) on a lattice of cell " + Number(cell));

    // The grid's many small leaves are freed now; hand their pages back before the mesh grows.
    ReleaseFreedMemory();

    // 2. Every vertex onto the exact surface, with its analytic normal (in place: the band's
    // points become the positions).
    auto phaseStart = Clock::now();
    mesh.positions = std::move(polygons.points);
    const size_t n = mesh.positions.size();
    std::vector<Vec3> latticeVertices;  // --sharp: where the lattice put them
    if (settings.sharp) latticeVertices = mesh.positions;
    mesh.normals.resize(n);
    enum : uint8_t { Bisected = 1, Unconverged = 2 };
    std::vector<uint8_t> outcome(n);
    tbb::combinable<double> worstResidual([] { return 0.0; });
    // In runs of consecutive vertices (volumeToMesh emits them leaf by leaf, so a run is a few
    // neighbouring cells), with the items active over the run's reach fetched once.
    tbb::parallel_for(size_t{0}, (n + Run - 1) / Run, [&](size_t run) {
        const size_t begin = run * Run, end = std::min(n, begin + Run);
        Box reach;
        for (size_t v = begin; v < end; ++v) reach.Extend(mesh.positions[v]);
        std::vector<uint32_t> active;
        field.ActiveOver(reach.Expanded(ProjectionReachCells * cell * 1.01), active);
        for (size_t v = begin; v < end; ++v) {
            const VertexProjection p =
                ProjectVertex(field, mesh.positions[v], cell, VertexTolerance * cell, &active);
            mesh.positions[v] = p.point;
            mesh.normals[v] = glm::vec3(p.normal);
            outcome[v] = (p.bisected ? Bisected : 0) | (p.converged ? 0 : Unconverged);
            if (p.converged && std::isfinite(p.residual))
                worstResidual.local() = std::max(worstResidual.local(), p.residual / cell);
        }
    });
    for (const uint8_t o : outcome) {
        stats.verticesBisected += (o & Bisected) != 0;
        stats.verticesUnconverged += (o & Unconverged) != 0;
    }
    outcome = {};
    stats.maxResidualCells =
        worstResidual.combine([](double a, double b) { return std::max(a, b); });
    if (settings.sharp) stats.creaseVertices = MoveOntoCreases(field, latticeVertices, cell, mesh);

    // 3. Faces and their triangles (quads split along their shorter diagonal). The faces are
    // kept only for the atlas, whose size bounds their number.
    const size_t faceCount = polygons.quads.size() + polygons.triangles.size();
    std::optional<AtlasLayout> layout;
    if (settings.textureSize == AutoTextureSize) {
        const auto perRow =
            static_cast<int64_t>(std::ceil(std::sqrt(static_cast<double>(faceCount))));
        const int64_t needed =
            std::clamp<int64_t>(perRow * MinTileTexels, AutoTextureSmallest, AutoTextureLargest);
        layout = LayOutAtlas(faceCount, static_cast<int>(needed), &stats.atlasNote);
    } else if (settings.textureSize > 0) {
        layout = LayOutAtlas(faceCount, settings.textureSize, &stats.atlasNote);
    }
    std::vector<AtlasFace> faces;
    if (layout) faces.reserve(faceCount);
    mesh.triangles.reserve(2 * polygons.quads.size() + polygons.triangles.size());
    const auto addFace = [&](const AtlasFace& f) {
        AppendFaceTriangles(f, mesh.triangles);
        if (layout) faces.push_back(f);
    };
    for (const auto& q : polygons.quads) {
        const auto& P = mesh.positions;
        addFace({q, true, glm::distance(P[q[0]], P[q[2]]) <= glm::distance(P[q[1]], P[q[3]])});
    }
    for (const auto& t : polygons.triangles) addFace({{t[0], t[1], t[2], 0}, false, true});
    polygons = {};
    FillMissingNormals(mesh);
    stats.vertices = mesh.positions.size();
    stats.triangles = mesh.triangles.size();
    stats.secondsProjection = SecondsSince(phaseStart);

    // 4. Colours: the renderer's eq.-3 blend through each primitive's mapping.
    phaseStart = Clock::now();
    TrajectorySettings trajectory = settings.trajectory;
    trajectory.sampleDensity = SampleDensity{Vec3(0), 0, cell};  // vertices a cell apart
    const TextureMapper mapper(*scene.model, scene.primitives, scene.textures, scene.iso,
                               settings.mapping, trajectory,
                               AuxiliaryMappingOf(scene, settings.auxiliaryWeight), &field);
    tbb::enumerable_thread_specific<MappingCounters> counters;
    tbb::enumerable_thread_specific<std::vector<PrimitiveWeight>> weightBuffers;
    // The colour at p from the eq.-3 weights there, over `active` when given (items that can
    // be non-zero at p), else through the BVH.
    const auto colourOver = [&](const Vec3& p, const std::vector<uint32_t>* active) {
        std::vector<PrimitiveWeight>& weights = weightBuffers.local();
        if (active)
            field.SampleWithShares(p, *active, weights);
        else
            field.SampleWithShares(p, weights);
        const Vec3 c = mapper.Color(weights, p, &counters.local());
        return std::isfinite(c.x + c.y + c.z) ? c : Vec3(0);  // no NaN reaches a vertex
    };
    mesh.colors.resize(n);
    tbb::parallel_for(size_t{0}, (n + Run - 1) / Run, [&](size_t run) {  // as the projection
        const size_t begin = run * Run, end = std::min(n, begin + Run);
        Box box;
        for (size_t v = begin; v < end; ++v) box.Extend(mesh.positions[v]);
        std::vector<uint32_t> active;
        field.ActiveOver(box, active);
        for (size_t v = begin; v < end; ++v)
            mesh.colors[v] = glm::vec3(colourOver(mesh.positions[v], &active));
    });
    if (settings.progress) settings.progress(ColorPhase.to);
    stats.secondsColoring = SecondsSince(phaseStart);

    // 5. The atlas.
    phaseStart = Clock::now();
    if (layout) {
        CheckMemoryFor(static_cast<uint64_t>(layout->size) * layout->size * 3 * sizeof(float),
                       "a " + std::to_string(layout->size) + "² texture atlas");
        // A tile's points, over the items active within reach of them (fetched once per face).
        const auto shade = [&](const std::vector<Vec3>& points, std::vector<Vec3>& colours) {
            Box box;
            for (const Vec3& p : points) box.Extend(p);
            std::vector<uint32_t> active;
            field.ActiveOver(box.Expanded(ProjectionReachCells * cell * 1.01), active);
            for (size_t i = 0; i < points.size(); ++i)
                colours[i] = colourOver(
                    ProjectVertex(field, points[i], cell, 1e-4 * cell, &active).point, &active);
        };
        BakeAtlas(*layout, faces, shade, mesh, Within(settings.progress, BakePhase));
        stats.atlasSize = layout->size;
        stats.atlasTile = layout->tile;
    }
    stats.secondsBaking = SecondsSince(phaseStart);
    for (const MappingCounters& c : counters) stats.mapping += c;
    stats.secondsTotal = SecondsSince(start);
    return result;
}

StatFields FieldsOf(const MeshStats& s) {
    StatFields f = {
        {"seconds_total", s.secondsTotal},
        {"seconds_band", s.secondsBand},
        {"seconds_polygonize", s.secondsPolygonize},
        {"seconds_projection", s.secondsProjection},
        {"seconds_coloring", s.secondsColoring},
        {"seconds_baking", s.secondsBaking},
        {"cell", s.cell},
        {"blocks_straddling", s.blocksStraddling},
        {"voxels_active", s.voxelsActive},
        {"points_evaluated", s.pointsEvaluated},
        {"vertices", s.vertices},
        {"triangles", s.triangles},
        {"vertices_bisected", s.verticesBisected},
        {"vertices_unconverged", s.verticesUnconverged},
        {"max_residual_cells", s.maxResidualCells},
        {"crease_vertices", s.creaseVertices},
        {"atlas_size", int64_t{s.atlasSize}},
        {"atlas_tile", int64_t{s.atlasTile}},
    };
    if (!s.atlasNote.empty()) f.push_back({"atlas_note", s.atlasNote});
    const StatFields mapping = {
        {"trajectories", s.mapping.trajectories},
        {"trajectory_steps", s.mapping.trajectorySteps},
        {"trajectory_evaluations", s.mapping.trajectoryEvaluations},
        {"trajectory_fallbacks", s.mapping.fallbacks},
        {"closed_form_mappings", s.mapping.closedForm},
        {"interpolated_mappings", s.mapping.interpolated},
        {"path_mappings", s.mapping.pathMappings},
    };
    f.insert(f.end(), mapping.begin(), mapping.end());
    return f;
}

}  // namespace blobtex
