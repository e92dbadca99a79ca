// Auto framing: the surface bounds contain the surface and little more, and the framed image
// shows all of it inside the margin.
#include "blobtex/render/framing.h"

#include <gtest/gtest.h>

#include "blobtex/io/scene.h"
#include "blobtex/render/renderer.h"

namespace blobtex {
namespace {

TEST(Framing, SurfaceBoundsOfALoneSphereAreItsBoxWithinOneStep) {
    // A point of support radius 2 has its surface at r = 1: bounds ±1 about the centre, where
    // the supports reach ±2.
    const Scene scene = ParseScene("model: {point: {center: [1, 2, 3], radius: 2}}", "<t>", ".");
    const CompiledField field(*scene.model, scene.iso);
    const SurfaceBounds b = FindSurfaceBounds(field, 64);
    ASSERT_FALSE(b.box.IsEmpty());
    EXPECT_NEAR(b.spacing, 4.0 / 64, 1e-12);
    for (int k = 0; k < 3; ++k) {
        const double c = Vec3(1, 2, 3)[k];
        EXPECT_LE(b.box.lo[k], c - 1);  // holds the surface
        EXPECT_GE(b.box.hi[k], c + 1);
        EXPECT_GE(b.box.lo[k], c - 1 - 2 * b.spacing);  // and little more
        EXPECT_LE(b.box.hi[k], c + 1 + 2 * b.spacing);
    }
}

TEST(Framing, TheFramedSurfaceFillsTheImageInsideItsMargin) {
    // An elongated, off-centre model: every pixel that sees it lies inside the image less its
    // margin, and it reaches near the margin on at least one side.
    for (const char* size : {"width: 200, height: 120", "width: 120, height: 200"}) {
        const Scene scene = ParseScene(
            std::string("camera: {auto: true, fov: 30}\nimage: {") + size +
                "}\nmodel: {blend: [{line: {from: [10, 0, 0], to: [16, 1, 0], radius: 1}}, "
                "{point: {center: [10, 0, 0], radius: 2.5}}]}\n",
            "<t>", ".");
        RenderSettings s;
        s.width = scene.image.width;
        s.height = scene.image.height;
        s.spp = 1;
        s.aov = Aov::Primitive;
        const RenderResult r = Render(scene, s);
        int x0 = s.width, x1 = -1, y0 = s.height, y1 = -1;
        for (int y = 0; y < s.height; ++y)
            for (int x = 0; x < s.width; ++x) {
                const float* c = &r.rgb[3 * (y * s.width + x)];
                if (c[0] + c[1] + c[2] == 0) continue;
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y),
                y1 = std::max(y1, y);
            }
        ASSERT_GE(x1, 0) << "the model is not in view: " << size;
        const double mx = 0.5 * FramingMargin * s.width, my = 0.5 * FramingMargin * s.height;
        EXPECT_GE(x0, mx - 1) << size;
        EXPECT_LE(x1, s.width - mx) << size;
        EXPECT_GE(y0, my - 1) << size;
        EXPECT_LE(y1, s.height - my) << size;
        const double fillX = (x1 - x0 + 1) / (s.width - 2 * mx),
                     fillY = (y1 - y0 + 1) / (s.height - 2 * my);
        // The surface's samples (grown by a grid step) touch the margin, not a box's corners.
        EXPECT_GT(std::max(fillX, fillY), 0.8) << size;  // 0.73 framing the box; 0.84 now
    }
}

}  // namespace
}  // namespace blobtex
