// The `points:` and `lines:` nodes: rows of a data file become primitives equal to the ones a
// scene would spell out; malformed rows, NaN and missing files exit 2 with FILE:LINE:COL and
// render nothing.
#include "blobtex/io/bulk_skeletons.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "blobtex/io/scene.h"
#include "blobtex/skeleton/line.h"
#include "blobtex/skeleton/point.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

TEST(BulkSkeletons, PointRowsAreThePrimitivesASceneWouldSpellOut) {
    const std::string dir = test::TempDir();
    test::WriteFile(dir, "atoms.csv",
                    "# a comment\nx,y,z,radius,r,g,b\n0,0,0,1.5,1,0,0\n\n 1.25, -2, 3e-1, 0.5, 0, "
                    "0.5, 1\n");
    const std::string scene =
        test::WriteFile(dir, "scene.yaml",
                        "model:\n  points: {file: atoms.csv, color: [0.2, 0.2, 0.2], strength: 2, "
                        "kernel: cubic}\n");
    const Scene s = LoadScene(scene);
    ASSERT_EQ(s.primitives.size(), 2u);
    const auto& p1 = dynamic_cast<const PointSkeleton&>(s.primitives[1]->GetSkeleton());
    EXPECT_EQ(p1.Center(), Vec3(1.25, -2, 0.3));
    EXPECT_EQ(p1.MaxSupportRadius(), 0.5);
    // Row colours are sRGB, like the scene's.
    EXPECT_EQ(s.primitives[1]->GetAttributes().color, Vec3(0, SrgbToLinear(0.5f), 1));
    EXPECT_EQ(s.primitives[1]->Strength(), 2);
    EXPECT_EQ(s.primitives[1]->GetKernel().Name(), "cubic");
    EXPECT_EQ(s.primitives[0]->Name(), "point#1");
    // The same field as the scene written out by hand.
    const Scene by = ParseScene(
        "model:\n  blend:\n    - point: {center: [0, 0, 0], radius: 1.5, strength: 2, "
        "kernel: cubic}\n    - point: {center: [1.25, -2, 0.3], radius: 0.5, strength: "
        "2, kernel: cubic}\n",
        "<test>", ".");
    test::Rng rng(3);
    for (int i = 0; i < 200; ++i) {
        const Vec3 p = rng.InBox(Box{Vec3(-2, -3, -2), Vec3(2, 2, 2)});
        EXPECT_EQ(s.model->Value(p), by.model->Value(p)) << p;
    }
}

TEST(BulkSkeletons, WhitespaceLinesAndPositionalColumns) {
    const std::string dir = test::TempDir();
    const std::string file = test::WriteFile(dir, "sticks.xyz", "0 0 0  0 1 0\n1 0 0\t1 2 0\n");
    const BulkSkeletons b = ReadBulkSkeletons(file, BulkKind::Lines);
    ASSERT_EQ(b.Count(), 2u);
    EXPECT_EQ(b.to[1], Vec3(1, 2, 0));
    EXPECT_TRUE(b.radius.empty());
    EXPECT_TRUE(b.color.empty());
}

TEST(BulkSkeletons, PlyAsciiAndBinaryAgree) {
    const std::string dir = test::TempDir();
    test::WriteFile(dir, "a.ply",
                    "ply\nformat ascii 1.0\ncomment two points\nelement vertex 2\nproperty float "
                    "x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar "
                    "green\nproperty uchar blue\nelement face 0\nproperty list uchar int "
                    "vertex_indices\nend_header\n0 1 2 255 0 51\n-1 0.5 4 0 255 0\n");
    std::string binary =
        "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty double x\nproperty "
        "double y\nproperty double z\nproperty uchar red\nproperty uchar green\nproperty uchar "
        "blue\nend_header\n";
    const double xyz[2][3] = {{0, 1, 2}, {-1, 0.5, 4}};
    const unsigned char rgb[2][3] = {{255, 0, 51}, {0, 255, 0}};
    for (int v = 0; v < 2; ++v) {
        binary.append(reinterpret_cast<const char*>(xyz[v]), sizeof xyz[v]);
        binary.append(reinterpret_cast<const char*>(rgb[v]), 3);
    }
    test::WriteFile(dir, "b.ply", binary);
    const BulkSkeletons a = ReadBulkSkeletons(dir + "/a.ply", BulkKind::Points);
    const BulkSkeletons b = ReadBulkSkeletons(dir + "/b.ply", BulkKind::Points);
    ASSERT_EQ(a.Count(), 2u);
    ASSERT_EQ(b.Count(), 2u);
    for (int v = 0; v < 2; ++v) {
        EXPECT_EQ(a.from[v], b.from[v]);
        EXPECT_EQ(a.color[v], b.color[v]);
    }
    EXPECT_EQ(a.from[1], Vec3(-1, 0.5, 4));
    EXPECT_NEAR(a.color[0].z, 0.2, 1e-15);
}

struct BadBulk {
    std::string label, file, text, where, message;
};
void PrintTo(const BadBulk& b, std::ostream* os) { *os << b.label; }

class BadBulkFile : public ::testing::TestWithParam<BadBulk> {};

TEST_P(BadBulkFile, ExitsTwoWithFileLineColumnAndRendersNothing) {
    const BadBulk& c = GetParam();
    const std::string dir = test::TempDir();
    if (!c.text.empty()) test::WriteFile(dir, c.file, c.text);
    const std::string scene =
        test::WriteFile(dir, "scene.yaml", "model:\n  points: {file: " + c.file + ", radius: 1}\n");
    const std::string out = dir + "/out.png";
    const test::CommandResult r =
        test::RunBlobtex("render '" + scene + "' -o '" + out + "' --width 8 --height 8 --spp 1 -q");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    // "SCENE:L:C" and "DATA:L:C" stand for the scene's and the data file's paths.
    std::string at = c.where;
    if (at.rfind("SCENE", 0) == 0) at = scene + at.substr(5);
    if (at.rfind("DATA", 0) == 0) at = dir + "/" + c.file + at.substr(4);
    EXPECT_NE(r.err.find("blobtex: " + at + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadBulkFile,
    ::testing::Values(
        BadBulk{"missing_file", "nowhere.csv", "", "SCENE:2:18", "does not exist"},
        BadBulk{"not_a_number", "a.csv", "0,0,0\n1,x2,3\n", "DATA:2:3",
                "expected a number, got 'x2'"},
        BadBulk{"nan", "a.xyz", "0 0 0\n1 nan 3\n", "DATA:2:3", "expected a finite number"},
        // Found by fuzzing: an element counting more rows than the file holds looped over
        // the end of the file for ever.
        BadBulk{"ply_count_beyond_the_file", "a.ply",
                "ply\nformat ascii 1.0\nelement face 1000000000000\nproperty float x\n"
                "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                "end_header\n0 0 0\n",
                "DATA:10:1", "PLY element 'face' ends before its 1000000000000 rows"},
        BadBulk{"overflowing", "a.xyz", "0 0 0\n1 1e200 3\n", "DATA:2:3",
                "magnitude at most 1e150"},
        BadBulk{"short_row", "a.xyz", "0 0 0\n1 2\n", "DATA:2:3", "expected 3 columns"},
        BadBulk{"bad_count", "a.csv", "0,0\n", "DATA:1:1", "x y z [radius] [r g b]"},
        BadBulk{"negative_radius", "a.csv", "0,0,0,-1\n", "DATA:1:7", "positive radius"},
        BadBulk{"negative_color", "a.csv", "0,0,0,1,0.5,-0.1,0\n", "DATA:1:13",
                "non-negative colour"},
        BadBulk{"unknown_header", "a.csv", "x,y,w\n", "DATA:1:5", "unknown column 'w'"},
        BadBulk{"empty", "a.csv", "# nothing\n", "DATA:1:1", "no rows"},
        BadBulk{"truncated_ply", "a.ply",
                "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float "
                "x\nproperty float y\nproperty float z\nend_header\nabcdefghijkl",
                "DATA:7:1", "binary PLY data ends at vertex 1"},
        BadBulk{"unknown_type", "a.dat", "0 0 0\n", "DATA", "unknown data file type"}),
    [](const auto& testInfo) { return testInfo.param.label; });

}  // namespace
}  // namespace blobtex
