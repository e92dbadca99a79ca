#include "blobtex/io/povray_export.h"

#include <gtest/gtest.h>

#include "blobtex/io/examples.h"

namespace blobtex {
namespace {

TEST(PovRayExport, ComponentsCarryColoursOrTheirOwnImageMaps) {
    const Scene s = LoadExample("fig7c");
    const std::string plain = ExportPovRay(s, 480, 640);
    EXPECT_NE(plain.find("threshold 0.5625"), std::string::npos);
    EXPECT_NE(plain.find("cylinder { <0, -2.4, -0>, <0, -0.2, -0>, 1.4, 1 pigment { color rgb"),
              std::string::npos)
        << plain;
    EXPECT_EQ(plain.find("image_map"), std::string::npos);
    const std::map<std::string, std::string> images = {{"fig7", "/textures/fig7.png"}};
    const std::string mapped = ExportPovRay(s, 480, 640, &images);
    // The point: spherical about its centre. The line: cylindrical, local y spanning the lone
    // surface from pole to pole (l + 2r = 2.2 + 2·0.7), starting at the bottom pole y = -3.1.
    EXPECT_NE(mapped.find("png \"/textures/fig7.png\" map_type 1 interpolate 2 } scale <1, 1, "
                          "-1> translate <0, 1.2, -0>"),
              std::string::npos)
        << mapped;
    EXPECT_NE(mapped.find("map_type 2 once interpolate 2 } matrix <1, 0, -0, 0, 3.6, -0, 0, 0, "
                          "-1, 0, -3.1, -0>"),
              std::string::npos)
        << mapped;
}

TEST(PovRayExport, RefusesWhatPovRayBlobsCannotExpress) {
    const Scene s = ParseScene(
        "model: {circle: {center: [0, 0, 0], normal: [0, 1, 0], "
        "circle_radius: 1, radius: 0.5}}\n",
        "<t>", ".");
    EXPECT_THROW(ExportPovRay(s, 10, 10), Error);
}

}  // namespace
}  // namespace blobtex
