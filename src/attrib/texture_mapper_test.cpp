#include "blobtex/attrib/texture_mapper.h"

#include <gtest/gtest.h>

#include <cmath>

#include "blobtex/blobtree/surface_projection.h"
#include "blobtex/io/examples.h"
#include "blobtex/io/scene.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

TEST(BumpMap, NormalTiltsByTheClosedFormHeightGradient) {
    // A lone point (surface radius r = 1) with the uv texture as height H = s·lum(u, v, 0) =
    // s(0.2126 u + 0.7152 v). At p = (0, 0, 1): du/dx = -1/(2π r), dv/dy = 1/(π r).
    const double s = 0.05;
    const Scene scene = ParseScene(
        "textures: {ramp: {procedural: uv}}\n"
        "model: {point: {center: [0, 0, 0], radius: 2, bump: ramp, bump_scale: 0.05}}",
        "<test>", ".");
    for (MappingMode mode : {MappingMode::Direct, MappingMode::Field}) {
        const TextureMapper mapper(*scene.model, scene.primitives, scene.textures, scene.iso, mode);
        ASSERT_TRUE(mapper.HasBump());
        const Vec3 p(0, 0, 1), n(0, 0, 1);
        const Vec3 grad(s * 0.2126 * (-1 / (2 * Pi)), s * 0.7152 / Pi, 0);
        const Vec3 expected = glm::normalize(n - grad);
        const Vec3 bumped = mapper.BumpNormal(p, n, 1e-5);
        EXPECT_NEAR(glm::length(bumped - expected), 0, 1e-6) << bumped;
        EXPECT_NEAR(glm::length(bumped), 1, 1e-12);
    }
}

TEST(BumpMap, NoBumpLeavesTheNormal) {
    const Scene scene = ParseScene("model: {point: {center: [0, 0, 0], radius: 2}}", "<test>", ".");
    const TextureMapper mapper(*scene.model, scene.primitives, scene.textures, scene.iso,
                               MappingMode::Field);
    EXPECT_FALSE(mapper.HasBump());
    EXPECT_EQ(mapper.BumpNormal({0, 0, 1}, {0, 0, 1}, 1e-5), Vec3(0, 0, 1));
}

TEST(ZonenscheinMapping, PerPrimitiveOnALonePointIsItsClosedForm) {
    // A lone point: n_F and its sphere's n_G are both radial, so the path to the sphere is
    // straight and G's (u, v) are the point's own.
    const Scene s = ParseScene(
        "textures: {t: {procedural: uv}}\n"
        "model: {point: {name: p, center: [0.5, 0, 0], radius: 2, texture: t}}\n",
        "<test>", ".");
    const TextureMapper z(*s.model, s.primitives, s.textures, s.iso,
                          MappingMode::ZonenscheinPerPrimitive);
    const TextureMapper d(*s.model, s.primitives, s.textures, s.iso, MappingMode::Direct);
    test::Rng rng(3);
    for (int i = 0; i < 50; ++i) {
        const Vec3 p = Vec3(0.5, 0, 0) + 1.0 * rng.UnitVector();  // on the lone surface r = R/2
        std::vector<PrimitiveWeight> w;
        s.model->AccumulateWeights(p, 1.0, w);
        ASSERT_EQ(w.size(), 1u);
        const PrimitiveMapping a = z.Map(w[0], p), b = d.Map(w[0], p);
        EXPECT_EQ(a.method, MappingMethod::Auxiliary);
        EXPECT_NEAR(std::min(std::abs(a.uv.u - b.uv.u), 1 - std::abs(a.uv.u - b.uv.u)), 0, 1e-7);
        EXPECT_NEAR(a.uv.v, b.uv.v, 1e-7);
        EXPECT_NEAR(glm::length(a.end - Vec3(0.5, 0, 0)), 2, 1e-8);  // on the sphere of radius R
    }
}

TEST(ZonenscheinMapping, GlobalColourIsTheAuxiliaryTextureWhereThePathCrossesG) {
    const Scene s = LoadExample("fig7a");
    const TextureMapper m(*s.model, s.primitives, s.textures, s.iso, MappingMode::ZonenscheinGlobal,
                          {}, AuxiliaryMappingOf(s, AuxiliaryWeight::Linear));
    ASSERT_TRUE(m.GlobalSurface());
    const AuxiliarySurface& g = *m.GlobalSurface();
    EXPECT_DOUBLE_EQ(g.radius, 2.0);  // the scene's cylinder, not a fitted one
    test::Rng rng(6);
    int checked = 0;
    while (checked < 20) {
        const auto proj =
            ProjectOntoSurface(*s.model, s.iso, rng.InBox(s.model->SupportBox()), 0.1);
        if (!proj.point) continue;
        const Vec3 p = *proj.point;
        std::vector<PrimitiveWeight> w;
        s.model->AccumulateWeights(p, 1.0, w);
        const AuxiliaryTrace t = TraceToAuxiliarySurface(*s.model, s.iso, g, p);
        const Vec3 expected = SampleTexture(s.textures.at("fig7"), g.Map(t.end));
        EXPECT_LT(glm::length(m.Color(w, p) - expected), 1e-12) << p;
        ++checked;
    }
}

}  // namespace
}  // namespace blobtex

namespace blobtex {
namespace {

TEST(TextureMapper, KeepsStateOnlyForTexturedPrimitives) {
    // 200 blending points, one textured: the mapper holds one entry up front; a probe of an
    // untextured point builds that one on first use, and only that one.
    std::string yaml = "textures: {chk: {procedural: checker}}\nmodel:\n  blend:\n";
    for (int i = 0; i < 200; ++i)
        yaml += "    - point: {center: [" + std::to_string(0.8 * i) + ", 0, 0], radius: 1" +
                (i == 7 ? ", texture: chk" : "") + "}\n";
    const Scene s = ParseScene(yaml, "<test>", ".");
    const TextureMapper mapper(*s.model, s.primitives, s.textures, s.iso, MappingMode::Field);
    EXPECT_EQ(mapper.EntryCount(), 1u);
    const Vec3 p(0.8 * 3, 0.45, 0);  // near point 3, untextured
    const PrimitiveWeight w{s.primitives[3], 1.0, p};
    mapper.Map(w, p);
    mapper.Map(w, p);
    EXPECT_EQ(mapper.EntryCount(), 2u);
}

}  // namespace
}  // namespace blobtex
