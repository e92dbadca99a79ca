// A mapping per subtree: a node's `mapping:` maps its primitives its own way while the rest of
// the model keeps the scene's; checked against the closed forms of the auxiliary cylinder and
// of the primitives' own parametrizations, and for continuity of the blended colour across the
// boundary between two regions.
#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/blobtree/compiled_field.h"
#include "blobtex/blobtree/surface_projection.h"
#include "blobtex/io/scene.h"
#include "blobtex/math/vec.h"

namespace blobtex {
namespace {

// Two lines along y far apart (they do not blend): the left one in a zonenschein-global region
// with an explicit cylinder, the right one under the scene's default (field).
const char* const TwoHalves = R"(
textures: {t: {procedural: uv}}
model:
  union:
    - blend:
        name: left
        mapping: zonenschein-global
        auxiliary: {cylinder: {from: [-4, -4, 0], to: [-4, 4, 0], radius: 1.5}, texture: t}
        children:
          - line: {name: a, from: [-4, -1, 0], to: [-4, 1, 0], radius: 1.2}
    - line: {name: b, from: [4, -1, 0], to: [4, 1, 0], radius: 1.2, texture: t}
)";

double WrappedGap(double a, double b) {
    const double d = std::abs(a - b);
    return std::min(d, 1 - d);
}

// A point of the lone surface of a line along y through (x0, ·, 0): at angle φ from +x
// towards +z (u = φ/2π with the default seam), height y, its surface radius found along the
// ray from the axis.
Vec3 OnLoneLine(const Scene& s, double x0, double phi, double y) {
    const Vec3 dir(std::cos(phi), 0, std::sin(phi));
    const Vec3 axis(x0, y, 0);
    const SurfaceProjection proj = ProjectOntoSurface(*s.model, s.iso, axis + 0.6 * dir, 0.05);
    EXPECT_TRUE(proj.point);
    return proj.point.value_or(axis);
}

TEST(MappingRegions, EachHalfTakesItsRegionsMethod) {
    const Scene s = ParseScene(TwoHalves, "<test>", ".");
    ASSERT_EQ(s.regions.size(), 1u);
    EXPECT_EQ(s.regions[0].name, "left");
    ASSERT_EQ(s.regions[0].primitives.size(), 1u);
    EXPECT_EQ(s.regions[0].primitives[0]->Name(), "a");
    const CompiledField field(*s.model, s.iso);
    const TextureMapper mapper(*s.model, s.primitives, s.textures, s.iso, MappingMode::Field, {},
                               AuxiliaryMappingOf(s, AuxiliaryWeight::Linear), &field);
    for (int i = 0; i < 12; ++i) {
        const double phi = 0.3 + 0.5 * i, y = -0.6 + 0.1 * i;
        // Left: the lone line's field is radial and so is the cylinder's normal, so the flow
        // is the radial line out to the side at radius 1.5 (the side is nearer than the caps,
        // so its normal is n_G all the way): u = φ/2π, v = (y + 4)/8.
        {
            const Vec3 p = OnLoneLine(s, -4, phi, y);
            std::vector<PrimitiveWeight> w;
            field.SampleWithShares(p, w);
            ASSERT_EQ(w.size(), 1u);
            const PrimitiveMapping m = mapper.Map(w[0], p);
            EXPECT_EQ(m.method, MappingMethod::Auxiliary);
            EXPECT_EQ(mapper.RegionOf(w[0].primitive), "left");
            EXPECT_LT(WrappedGap(m.uv.u, std::fmod(phi / (2 * Pi), 1.0)), 1e-6) << phi;
            EXPECT_NEAR(m.uv.v, (p.y + 4) / 8, 1e-6);
            EXPECT_NEAR(std::hypot(m.end.x + 4, m.end.z), 1.5, 1e-6);
            // One texture for the region: the uv texture's colour is (u, v, 0).
            const Vec3 c = mapper.Color(w, p);
            EXPECT_NEAR(c.y, m.uv.v, 1e-6);
        }
        // Right: the line's own closed form (eqs. 4-5): u = φ/2π; in the cylindrical part
        // v = d + (1 - 2d) t with d = (π/2 r)/(l + π r), r the surface radius, t along the axis.
        {
            const Vec3 p = OnLoneLine(s, 4, phi, y);
            std::vector<PrimitiveWeight> w;
            field.SampleWithShares(p, w);
            ASSERT_EQ(w.size(), 1u);
            const PrimitiveMapping m = mapper.Map(w[0], p);
            EXPECT_EQ(m.method, MappingMethod::ClosedForm);
            EXPECT_EQ(mapper.RegionOf(w[0].primitive), "");
            const double r = std::hypot(p.x - 4, p.z), l = 2, d = (Pi / 2 * r) / (l + Pi * r);
            EXPECT_LT(WrappedGap(m.uv.u, std::fmod(phi / (2 * Pi), 1.0)), 1e-9);
            EXPECT_NEAR(m.uv.v, d + (1 - 2 * d) * (p.y + 1) / 2, 1e-9);
        }
    }
}

TEST(MappingRegions, ARegionUnderATransformMapsInItsOwnSpace) {
    // The same region moved by a transform gives the same (u, v) at the moved point.
    const char* const moved = R"(
textures: {t: {procedural: uv}}
model:
  union:
    - transform:
        translate: [0, 5, 3]
        child:
          blend:
            name: left
            mapping: zonenschein-global
            auxiliary: {cylinder: {from: [-4, -4, 0], to: [-4, 4, 0], radius: 1.5}, texture: t}
            children:
              - line: {name: a, from: [-4, -1, 0], to: [-4, 1, 0], radius: 1.2}
    - line: {name: b, from: [4, -1, 0], to: [4, 1, 0], radius: 1.2, texture: t}
)";
    const Scene a = ParseScene(TwoHalves, "<a>", "."), b = ParseScene(moved, "<b>", ".");
    ASSERT_EQ(b.regions.size(), 1u);
    const TextureMapper ma(*a.model, a.primitives, a.textures, a.iso, MappingMode::Field, {},
                           AuxiliaryMappingOf(a, AuxiliaryWeight::Linear));
    const TextureMapper mb(*b.model, b.primitives, b.textures, b.iso, MappingMode::Field, {},
                           AuxiliaryMappingOf(b, AuxiliaryWeight::Linear));
    for (int i = 0; i < 8; ++i) {
        const Vec3 p = OnLoneLine(a, -4, 0.7 * i, -0.5 + 0.12 * i);
        const Vec3 q = p + Vec3(0, 5, 3);
        std::vector<PrimitiveWeight> wa, wb;
        a.model->AccumulateWeights(p, 1, wa);
        b.model->AccumulateWeights(q, 1, wb);
        ASSERT_EQ(wa.size(), 1u);
        ASSERT_EQ(wb.size(), 1u);
        const PrimitiveMapping x = ma.Map(wa[0], p), y = mb.Map(wb[0], q);
        EXPECT_NEAR(x.uv.u, y.uv.u, 1e-9);
        EXPECT_NEAR(x.uv.v, y.uv.v, 1e-9);
    }
}

TEST(MappingRegions, TheNearestRegionWinsAndNoneLeavesItsPrimitivesUntextured) {
    const Scene s = ParseScene(R"(
textures: {t: {procedural: uv}}
model:
  blend:
    name: outer
    mapping: direct
    children:
      - point: {name: p, center: [0, 0, 0], radius: 1, texture: t, color: [1, 0, 0]}
      - blend:
          name: inner
          mapping: none
          children:
            - point: {name: q, center: [5, 0, 0], radius: 1, texture: t, color: [0, 1, 0]}
      - point: {name: r, center: [-5, 0, 0], radius: 1}
)",
                               "<test>", ".");
    ASSERT_EQ(s.regions.size(), 2u);
    EXPECT_EQ(s.regions[0].name, "inner");  // innermost first
    EXPECT_EQ(s.regions[1].primitives.size(), 2u);
    const TextureMapper m(*s.model, s.primitives, s.textures, s.iso, MappingMode::Field, {},
                          AuxiliaryMappingOf(s, AuxiliaryWeight::Linear));
    EXPECT_EQ(m.ModeOf(s.primitives[0]), MappingMode::Direct);
    EXPECT_EQ(m.ModeOf(s.primitives[1]), MappingMode::None);
    EXPECT_EQ(m.RegionOf(s.primitives[2]), "outer");
    // q keeps its colour (its region is untextured); p is its texture.
    std::vector<PrimitiveWeight> w;
    const Vec3 onQ(5, 0.5, 0);
    s.model->AccumulateWeights(onQ, 1, w);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(m.Color(w, onQ), Vec3(0, 1, 0));
    w.clear();
    const Vec3 onP(0, 0.5, 0);
    s.model->AccumulateWeights(onP, 1, w);
    const Vec3 c = m.Color(w, onP);
    EXPECT_EQ(c.z, 0.0);  // the uv texture, not red
    // `--mapping none` switches every region off.
    const TextureMapper off(*s.model, s.primitives, s.textures, s.iso, MappingMode::None, {},
                            AuxiliaryMappingOf(s, AuxiliaryWeight::Linear));
    EXPECT_EQ(off.Color(w, onP), Vec3(1, 0, 0));
}

TEST(MappingRegions, ColourIsContinuousAcrossARegionBoundary) {
    // A field-mapped cone (a spike) blends into a line in a zonenschein-global region; a walk
    // along the surface from the spike over the blend into the region changes the colour by at
    // most a constant times the step, and halving the step halves the largest jump.
    const Scene s = ParseScene(R"(
textures:
  smooth: {procedural: uv}
model:
  blend:
    - blend:
        name: whorl
        mapping: zonenschein-global
        texture: smooth
        children:
          - line: {name: body, from: [0, -2, 0], to: [0, 2, 0], radius: 1.6}
    - cone: {name: spike, from: [0.4, 0, 0], to: [3, 0.3, 0], radius_from: 1.0, radius_to: 0.5, texture: smooth}
)",
                               "<test>", ".");
    const CompiledField field(*s.model, s.iso);
    const TextureMapper m(*s.model, s.primitives, s.textures, s.iso, MappingMode::Field, {},
                          AuxiliaryMappingOf(s, AuxiliaryWeight::Linear), &field);
    const auto largestJump = [&](int samples, int* both) {
        double jump = 0;
        std::optional<Vec3> last;
        *both = 0;
        for (int i = 0; i <= samples; ++i) {
            // From the spike's tip region (x = 2.6) to the body's far side of the blend (x = 0).
            const double x = 2.6 - 2.6 * i / samples;
            const auto proj = ProjectOntoSurface(*s.model, s.iso, Vec3(x, 0.2, 1.5), 0.02);
            if (!proj.point) continue;
            std::vector<PrimitiveWeight> w;
            field.SampleWithShares(*proj.point, w);
            *both += w.size() == 2;
            const Vec3 c = m.Color(w, *proj.point);
            if (last) jump = std::max(jump, glm::length(c - *last));
            last = c;
        }
        return jump;
    };
    int both = 0, both2 = 0;
    const double coarse = largestJump(200, &both), fine = largestJump(400, &both2);
    EXPECT_GT(both, 10);  // the walk crosses the blend, where both regions' colours mix
    const double step = 2.6 / 200;
    EXPECT_LT(coarse, 0.5 * step) << "largest colour jump " << coarse;
    EXPECT_LT(fine, 0.7 * coarse);
}

}  // namespace
}  // namespace blobtex
