// A skeleton type added in a test, as a new type would be: its class, its description and one
// registration line, with no edit anywhere else. The scene parser, the renderer (compiled field
// and ray tracer), both texturing methods, Zonenschein's baseline and the slice plot then take
// it like a built-in type.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "blobtex/io/povray_export.h"
#include "blobtex/io/scene.h"
#include "blobtex/plot/slice_plot.h"
#include "blobtex/render/renderer.h"
#include "blobtex/skeleton/skeleton.h"

namespace blobtex {
namespace {

// A flat disc of radius a through `center` perpendicular to `normal`; the support is R around
// it. The closest point clamps the in-plane offset to the rim.
class DiscSkeleton final : public Skeleton {
  public:
    DiscSkeleton(const Vec3& center, const Vec3& normal, double discRadius, double radius)
        : center_(center), normal_(glm::normalize(normal)), a_(discRadius), radius_(radius) {}

    static const SkeletonType& Description() {
        static const SkeletonType type{
            .name = "disc",
            .summary = "a flat disc",
            .keys = {{"center", KeyKind::Point, true, "its centre", ""},
                     {"normal", KeyKind::Direction, true, "its normal", ""},
                     {"disc_radius", KeyKind::Positive, true, "its radius a", ""},
                     {"radius", KeyKind::Positive, true, "the support radius R", ""}},
            .build = [](const TypeArgs& args) -> std::unique_ptr<Skeleton> {
                return std::make_unique<DiscSkeleton>(args.Vector("center"), args.Vector("normal"),
                                                      args.Number("disc_radius"),
                                                      args.Number("radius"));
            }};
        return type;
    }
    const SkeletonType& Type() const override { return Description(); }

    SkeletonQuery Closest(const Vec3& p) const noexcept override {
        const Vec3 d = p - center_;
        Vec3 inPlane = d - glm::dot(d, normal_) * normal_;
        const double rho = glm::length(inPlane);
        if (rho > a_) inPlane *= a_ / rho;
        SkeletonQuery q;
        q.closest = center_ + inPlane;
        q.distance = glm::length(p - q.closest);
        q.supportRadius = radius_;
        return q;
    }
    double MinSupportRadius() const noexcept override { return radius_; }
    double MaxSupportRadius() const noexcept override { return radius_; }
    Box SupportBox() const override { return Box::Around(center_, a_ + radius_); }
    // Distance to a convex set is convex along a segment: ternary search finds its minimum.
    bool SegmentMeetsSupport(const Vec3& a, const Vec3& b) const noexcept override {
        double lo = 0, hi = 1;
        for (int i = 0; i < 100; ++i) {
            const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
            if (Distance(a + m1 * (b - a)) < Distance(a + m2 * (b - a))) {
                hi = m2;
            } else {
                lo = m1;
            }
        }
        return Distance(a + 0.5 * (lo + hi) * (b - a)) < radius_;
    }
    // Polar coordinates about the centre for u, the angle above the plane for v.
    std::unique_ptr<Parametrization> MakeParametrization(
        const ParametrizationInputs& in) const override {
        struct Polar final : Parametrization {
            Vec3 c;
            detail::Frame f;
            Uv Map(const Vec3& p) const noexcept override {
                const Vec3 w = p - c;
                const double x = glm::dot(w, f.x), y = glm::dot(w, f.y), z = glm::dot(w, f.z);
                return {detail::AngleU(x, z), std::atan2(y, std::hypot(x, z)) / Pi + 0.5};
            }
        };
        auto m = std::make_unique<Polar>();
        m->c = center_;
        m->f = detail::AxisFrame(normal_, in.seam);
        return m;
    }
    EnclosingShape Enclosure() const override {
        return {.sphere = true, .center = center_, .radius = a_ + radius_};
    }
    std::vector<Vec3> Outline() const override {
        const detail::Frame f = detail::AxisFrame(normal_, Vec3(1, 0, 0));
        std::vector<Vec3> pts;
        for (int i = 0; i <= 32; ++i)
            pts.push_back(center_ +
                          a_ * (std::cos(2 * Pi * i / 32) * f.x + std::sin(2 * Pi * i / 32) * f.z));
        return pts;
    }

  private:
    Vec3 center_, normal_;
    double a_, radius_;
};

const bool registered = (RegisterSkeletonType(DiscSkeleton::Description()), true);

const char* const DiscScene = R"(
camera: {eye: [0, 1.5, 6], target: [0, 0, 0], fov: 40}
textures: {check: {procedural: checker, cells: [8, 4]}}
model:
  blend:
    - disc: {center: [0, 0, 0], normal: [0, 1, 0], disc_radius: 1, radius: 1, texture: check}
    - point: {center: [1.2, 0, 0], radius: 1.2}
)";

TEST(DiscSkeleton, ParsesWithItsKeysAndRejectsOthersAtTheirLine) {
    ASSERT_TRUE(registered);
    const Scene s = ParseScene(DiscScene, "<disc>", ".");
    ASSERT_EQ(s.primitives.size(), 2u);
    EXPECT_EQ(s.primitives[0]->Kind(), "disc");
    EXPECT_EQ(s.primitives[0]->Name(), "disc#1");
    try {
        ParseScene(
            "model:\n  disc: {center: [0, 0, 0], normal: [0, 0, 0], disc_radius: 1, "
            "radius: 1}\n",
            "<bad>", ".");
        FAIL() << "a zero normal was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("<bad>:2:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("disc 'normal'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(ParseScene("model: {disc: {center: [0, 0, 0], radius: 1}}", "<bad>", "."), Error);
    EXPECT_NE(SkeletonReference().find("`disc_radius`"), std::string::npos);
}

TEST(DiscSkeleton, RendersTexturedByEveryMethodWithoutNaN) {
    const Scene s = ParseScene(DiscScene, "<disc>", ".");
    RenderSettings plain;
    plain.width = 48;
    plain.height = 32;
    plain.spp = 1;
    plain.mapping = MappingMode::None;
    const RenderResult untextured = Render(s, plain);
    for (MappingMode mode :
         {MappingMode::Direct, MappingMode::Field, MappingMode::ZonenscheinGlobal,
          MappingMode::ZonenscheinPerPrimitive}) {
        RenderSettings settings;
        settings.width = 48;
        settings.height = 32;
        settings.spp = 1;
        settings.mapping = mode;
        const RenderResult r = Render(s, settings);
        // The model covers part of the frame: pixels that are not the background.
        int model = 0;
        for (size_t i = 0; i < r.rgb.size(); i += 3) {
            bool background = true;
            for (int c = 0; c < 3; ++c) {
                ASSERT_TRUE(std::isfinite(r.rgb[i + c])) << MappingModeName(mode);
                background &= std::abs(r.rgb[i + c] - static_cast<float>(s.background[c])) < 1e-3f;
            }
            model += !background;
        }
        EXPECT_GT(model, 100) << MappingModeName(mode);
        EXPECT_LT(model, 48 * 32 - 100) << MappingModeName(mode);
        EXPECT_NE(r.rgb, untextured.rgb) << MappingModeName(mode) << ": the checker is not seen";
    }
}

TEST(DiscSkeleton, IsPlottedAndRefusedByPovRayExportByName) {
    const Scene s = ParseScene(DiscScene, "<disc>", ".");
    PlotSettings plot;
    plot.axis = 2;
    plot.resolution = 80;
    plot.trajectories = 8;
    const std::string svg = PlotSlice(s, plot);
    EXPECT_NE(svg.find("<polyline"), std::string::npos);
    try {
        ExportPovRay(s, 32, 32);
        FAIL() << "a disc was exported";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("'disc'"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace blobtex
