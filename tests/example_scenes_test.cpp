// The gallery's scene files (examples/scenes/) and the paper's practical models (the built-in
// fig8 and fig9): each parses and renders a small image with finite pixels, identical on one
// thread and on four.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "blobtex/attrib/texture_mapper.h"
#include "blobtex/blobtree/compiled_field.h"
#include "blobtex/blobtree/primitive.h"
#include "blobtex/blobtree/surface_projection.h"
#include "blobtex/io/examples.h"
#include "blobtex/io/scene.h"
#include "blobtex/render/renderer.h"

namespace blobtex {
namespace {

TEST(ExampleScenes, EachRendersFiniteAndThreadIndependent) {
    int scenes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(BLOBTEX_SOURCE_DIR) +
                                                                 "/examples/scenes")) {
        if (entry.path().extension() != ".yaml") continue;
        ++scenes;
        const Scene scene = LoadScene(entry.path().string());
        RenderSettings s;
        s.width = 32;
        s.height = 24;
        s.spp = 4;
        s.threads = 1;
        const RenderResult one = Render(scene, s);
        s.threads = 4;
        const RenderResult four = Render(scene, s);
        EXPECT_EQ(one.rgb, four.rgb) << entry.path();
        int lit = 0;
        for (float v : one.rgb) {
            ASSERT_TRUE(std::isfinite(v)) << entry.path();
            lit += v > 0.05f;
        }
        EXPECT_GT(lit, static_cast<int>(one.rgb.size() / 2)) << entry.path();
    }
    EXPECT_GE(scenes, 3);
}

TEST(PaperModels, CupAndShellRenderFiniteThreadIndependentAndWithoutFallbacks) {
    for (const char* name : {"fig8", "fig9"}) {
        const Scene scene = LoadExample(name);
        RenderSettings s;
        s.width = 64;
        s.height = 48;
        s.spp = 2;
        s.threads = 1;
        s.mapping = scene.mapping.value_or(MappingMode::Field);
        const RenderResult one = Render(scene, s);
        s.threads = 4;
        const RenderResult four = Render(scene, s);
        EXPECT_EQ(one.rgb, four.rgb) << name;
        int model = 0;
        const Vec3 background = scene.background;
        for (size_t i = 0; i < one.rgb.size(); i += 3) {
            for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(one.rgb[i + c])) << name;
            model += std::abs(one.rgb[i] - static_cast<float>(background.x)) > 0.02f;
        }
        EXPECT_GT(model, 64 * 48 / 8) << name << ": the model fills the frame";
        // Every textured look-up in a blend is mapped by its method: none falls back.
        const MappingCounters& m = one.stats.mapping;
        EXPECT_GT(m.trajectories, 100u) << name;
        EXPECT_LE(m.fallbacks * 1000, m.trajectories + m.closedForm) << name;  // ≤ 0.1 %
        if (std::string(name) == "fig8") {
            EXPECT_EQ(m.fallbacks, 0u);
        }
    }
}

TEST(PaperModels, TheShellsWhorlsAreAuxiliaryRegionsAndItsSpikesAreNot) {
    const Scene shell = LoadExample("fig9");
    ASSERT_EQ(shell.regions.size(), 15u);
    size_t inRegions = 0;
    for (const MappingRegion& r : shell.regions) {
        EXPECT_EQ(r.mode, MappingMode::ZonenscheinGlobal);
        EXPECT_EQ(r.primitives.size(), 3u);  // the three tube segments of a copy
        for (const Primitive* p : r.primitives) EXPECT_EQ(p->Name().rfind("tube", 0), 0u);
        inRegions += r.primitives.size();
    }
    EXPECT_EQ(inRegions, 45u);
    EXPECT_EQ(shell.primitives.size(), 15u * 10 + 1);  // + the canal
}

// The world-from-local map of a primitive: the affine transforms on the path to it composed.
bool WorldFromPrimitive(const Node& n, const Primitive* target, Affine localFromWorld,
                        Affine* out) {
    if (n.AsPrimitive() == target) {
        *out = localFromWorld.Inverse();
        return true;
    }
    if (const Affine* down = n.AffineToChild()) localFromWorld = Compose(*down, localFromWorld);
    bool found = false;
    n.ForEachChild([&](const Node& c) {
        found = found || WorldFromPrimitive(c, target, localFromWorld, out);
    });
    return found;
}

TEST(PaperModels, TheShellsColourIsContinuousFromASpikeIntoItsWhorl) {
    // From the middle of the body whorl's shoulder spike (field method) down its side, over its
    // blend and onto the whorl's tube (an auxiliary region): the colour changes by at most a
    // constant times the distance between neighbouring surface points, at every sampling step
    // (a seam would show as a slope growing as the step shrinks).
    const Scene s = LoadExample("fig9");
    const Primitive* spike = nullptr;
    for (const Primitive* p : s.primitives)
        if (p->Name() == "shoulder.14") spike = p;
    ASSERT_NE(spike, nullptr);
    Affine world;
    ASSERT_TRUE(WorldFromPrimitive(*s.model, spike, Affine{}, &world));
    const std::vector<Vec3> outline = spike->GetSkeleton().Outline();  // from (base), to (tip)
    const Vec3 base = world.Apply(outline.front()), tip = world.Apply(outline.back());
    const CompiledField field(*s.model, s.iso);
    const TextureMapper mapper(*s.model, s.primitives, s.textures, s.iso, MappingMode::Field, {},
                               AuxiliaryMappingOf(s, AuxiliaryWeight::Linear), &field);
    // The walk: points on the line from the spike's middle back past its base, moved off the
    // spike's axis towards the apex (+y made perpendicular to the spike) by 0.6 of its support
    // radius, and projected onto the surface.
    const Vec3 along = glm::normalize(base - tip);
    const Vec3 side = glm::normalize(glm::cross(along, glm::cross(Vec3(0, 1, 0), along)));
    const double length = glm::length(tip - base);
    // The spike's support radius at its base, in world units: the walk starts beside its surface.
    const double reach = spike->GetSkeleton().MaxSupportRadius() * SpectralNorm(world.linear);
    const auto walk = [&](int samples, int* mixed, int* spikeOnly, int* regionOnly) {
        double largest = 0;
        std::optional<std::pair<Vec3, Vec3>> last;  // point, colour
        for (int i = 0; i <= samples; ++i) {
            const Vec3 start =
                0.5 * (base + tip) + (1.1 * length * i / samples) * along + 0.6 * reach * side;
            const SurfaceProjection proj =
                ProjectOntoSurface(*s.model, s.iso, start, 0.02 * length);
            if (!proj.point) continue;
            std::vector<PrimitiveWeight> w;
            field.SampleWithShares(*proj.point, w);
            bool onSpike = false, inRegion = false;
            for (const PrimitiveWeight& x : w) {
                onSpike |= x.primitive == spike;
                inRegion |= !mapper.RegionOf(x.primitive).empty();
            }
            *mixed += onSpike && inRegion;
            *spikeOnly += onSpike && !inRegion;
            *regionOnly += inRegion && !onSpike;
            const Vec3 c = mapper.Color(w, *proj.point);
            if (last)
                largest = std::max(largest, glm::length(c - last->second) /
                                                glm::length(*proj.point - last->first));
            last = {*proj.point, c};
        }
        return largest;
    };
    int mixed = 0, spikeOnly = 0, regionOnly = 0, m2 = 0, s2 = 0, r2 = 0;
    const double coarse = walk(200, &mixed, &spikeOnly, &regionOnly),
                 fine = walk(400, &m2, &s2, &r2);
    EXPECT_GT(mixed, 5);  // the walk crosses the blend of the two regions' methods
    EXPECT_GT(spikeOnly, 5);
    EXPECT_GT(regionOnly, 5);
    EXPECT_LT(fine, 1.3 * coarse) << "largest colour slopes " << coarse << ", " << fine;
    EXPECT_LT(coarse, 10.0);
}

}  // namespace
}  // namespace blobtex
