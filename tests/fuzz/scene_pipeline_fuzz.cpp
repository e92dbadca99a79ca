// libFuzzer harness: a scene from arbitrary bytes, then what a user runs on it — probes of a few
// points with every texture mapping, an 8×8 render and a mesh of 8 cells across with a small
// atlas. Bad input must end in blobtex::Error;
// a valid scene must give finite numbers everywhere, within libFuzzer's per-input time bound.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/blobtree/compiled_field.h"
#include "blobtex/blobtree/surface_projection.h"
#include "blobtex/core/error.h"
#include "blobtex/io/scene.h"
#include "blobtex/mesh/mesher.h"
#include "blobtex/render/renderer.h"

namespace {
void Expect(bool ok) {
    if (!ok) __builtin_trap();  // a finding: a NaN reached a probe or a pixel
}
bool Finite(const blobtex::Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace blobtex;
    const std::string text(reinterpret_cast<const char*>(data), size);
    Scene scene;
    try {
        scene = ParseScene(text, "<fuzz>", "/nonexistent");
    } catch (const Error&) {
        return 0;
    }
    // A `repeat` makes a model of up to ~100 000 primitives from a few bytes: valid, but its
    // set-up alone outlasts the per-input time bound under the sanitizers. Size is the
    // benchmarks' business; this harness looks for wrong numbers.
    if (scene.primitives.size() > 2000) return 0;
    const CompiledField field(*scene.model, scene.iso);
    const Box bounds = field.Bounds();
    std::vector<Vec3> points = {Vec3(0), bounds.IsEmpty() ? Vec3(1) : bounds.Center()};
    if (!bounds.IsEmpty()) points.push_back(bounds.lo + 0.3 * (bounds.hi - bounds.lo));
    for (const Vec3& p : std::vector<Vec3>(points)) {
        const SurfaceProjection proj = ProjectOntoSurface(*scene.model, scene.iso, p, 0.1);
        if (proj.point) points.push_back(*proj.point);
    }
    for (MappingMode mode :
         {MappingMode::None, MappingMode::Direct, MappingMode::Field,
          MappingMode::ZonenscheinGlobal, MappingMode::ZonenscheinPerPrimitive}) {
        const TextureMapper mapper(*scene.model, scene.primitives, scene.textures, scene.iso, mode,
                                   {}, AuxiliaryMappingOf(scene, AuxiliaryWeight::Linear), &field);
        std::vector<PrimitiveWeight> weights;
        for (const Vec3& p : points) {
            const FieldSample s = field.SampleWithShares(p, weights);
            Expect(std::isfinite(s.value) && Finite(s.gradient));
            Expect(Finite(mapper.Color(weights, p)));
        }
    }
    RenderSettings settings;
    settings.width = settings.height = 8;
    settings.spp = 1;
    settings.threads = 1;
    // A ray's work is bounded by the step budget and the march after it (~40 000 evaluations
    // of the items in reach): a degenerate model (a cone 5 units wide at one end, 0.14 long,
    // in a repeated controlled blend) took 47 s for this 8×8 under the sanitizers, running
    // out of steps on most rays. This harness looks for wrong numbers, not slow ones: a
    // smaller budget keeps such inputs within the time bound, and marching still refines a
    // sign change exactly.
    settings.stepBudget = 1024;
    settings.mapping = scene.mapping.value_or(MappingMode::Field);
    const RenderResult r = Render(scene, settings);
    for (float x : r.rgb) Expect(std::isfinite(x));
    MeshSettings mesh;
    mesh.resolution = 8;
    mesh.textureSize = 64;
    mesh.threads = 1;
    mesh.mapping = settings.mapping;
    try {
        const MeshResult m = BuildMesh(scene, mesh);
        for (size_t v = 0; v < m.mesh.positions.size(); ++v)
            Expect(Finite(m.mesh.positions[v]) && Finite(Vec3(m.mesh.normals[v])) &&
                   Finite(Vec3(m.mesh.colors[v])));
        for (const auto& t : m.mesh.triangles)
            for (uint32_t i : t) Expect(i < m.mesh.positions.size());
        for (float x : m.mesh.atlas.rgb) Expect(std::isfinite(x));
    } catch (const Error&) {  // no surface, or a lattice beyond the bound: bad input
    }
    return 0;
}
