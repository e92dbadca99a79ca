// `blobtex render` through the executable: outputs, statistics, interruption, bad usage.
#include <ImfRgbaFile.h>
#include <gtest/gtest.h>
#include <stb_image.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "testutil/testutil.h"

namespace blobtex {
namespace {

// Scene colours are sRGB, as a colour picker gives them, and a PNG is sRGB: with the camera
// looking away from the model every pixel is the background, written back exactly: 0.5 as the
// byte 128 (round(0.5 · 255)), "#336699" as those bytes, and {linear: ...} as its encoding.
TEST(RenderCommand, PngBackgroundIsTheSceneColourAsWritten) {
    const std::string dir = test::TempDir();
    const struct {
        const char* background;
        unsigned char expected[3];
    } cases[] = {{"[0, 1, 0]", {0, 255, 0}},
                 {"[0.5, 0.5, 0.5]", {128, 128, 128}},
                 {"\"#336699\"", {0x33, 0x66, 0x99}},
                 {"{linear: [0.21586, 1, 0]}", {128, 255, 0}}};
    for (const auto& c : cases) {
        const std::string scene = test::WriteFile(
            dir, "bg.yaml",
            std::string("camera: {eye: [0, 0, 8], target: [0, 0, 20]}\nbackground: ") +
                c.background + "\nmodel: {point: {center: [0, 0, 0], radius: 1}}\n");
        const std::string out = dir + "/bg.png";
        const test::CommandResult r =
            test::RunBlobtex("render '" + scene + "' -o '" + out + "' --width 16 --height 8 -q");
        ASSERT_EQ(r.exitCode, 0) << r.err;
        int w, h, n;
        unsigned char* px = stbi_load(out.c_str(), &w, &h, &n, 3);
        ASSERT_NE(px, nullptr);
        EXPECT_EQ(w, 16);
        EXPECT_EQ(h, 8);
        for (int i = 0; i < w * h; ++i)
            for (int k = 0; k < 3; ++k) ASSERT_EQ(px[3 * i + k], c.expected[k]) << c.background;
        stbi_image_free(px);
    }
}

TEST(RenderCommand, ExrIsLinearAndStatsAreWritten) {
    const std::string dir = test::TempDir();
    const std::string out = dir + "/img.exr", stats = dir + "/stats.json";
    const test::CommandResult r = test::RunBlobtex(
        "render -o '" + out + "' --width 40 --height 30 --spp 1 --stats '" + stats + "' -q");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    Imf::RgbaInputFile file(out.c_str());
    const Imath::Box2i dw = file.dataWindow();
    EXPECT_EQ(dw.max.x - dw.min.x + 1, 40);
    std::vector<Imf::Rgba> px(40 * 30);
    file.setFrameBuffer(px.data() - dw.min.x - dw.min.y * 40, 1, 40);
    file.readPixels(dw.min.y, dw.max.y);
    // The top-left corner is the default scene's background, linear [0.9, 0.9, 1.0].
    EXPECT_NEAR(static_cast<float>(px[0].r), 0.9f, 1e-3);
    EXPECT_NEAR(static_cast<float>(px[0].b), 1.0f, 1e-3);
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const char* key : {"seconds_total", "seconds_threads", "seconds_texturing", "rays",
                            "field_evaluations", "field_evaluations_per_ray"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["camera_rays"].get<int>(), 40 * 30);
    EXPECT_GT(j["field_evaluations_per_ray"].get<double>(), 1.0);
}

TEST(RenderCommand, InterruptedRenderLeavesNoFile) {
    const std::string dir = test::TempDir();
    const std::string out = dir + "/big.png";
    const std::string cmd = std::string("timeout -s KILL 0.5 '") + BLOBTEX_CLI_PATH +
                            "' render --width 4000 --height 4000 --spp 64 -q -o '" + out +
                            "' 2>/dev/null";
    const int status = std::system(cmd.c_str());
    EXPECT_NE(status, 0);  // killed
    EXPECT_TRUE(std::filesystem::is_empty(dir)) << "something was left in " << dir;
}

TEST(RenderCommand, BadOptionsAreBadUsage) {
    EXPECT_EQ(test::RunBlobtex("render --aov nonsense -o /tmp/x.png").exitCode, 2);
    EXPECT_EQ(test::RunBlobtex("render --intersector magic").exitCode, 2);
    EXPECT_EQ(test::RunBlobtex("render --width 0").exitCode, 2);
    const test::CommandResult r =
        test::RunBlobtex("render -o /tmp/blobtex_test_image.bmp --width 8 --height 8 -q");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("expected .png or .exr"), std::string::npos) << r.err;
}

// Both embedded pairs texture the default scene; the statistics count eq. 7's direction
// evaluations, and Bogacki–Shampine's three a step are fewer than Dormand–Prince's six.
TEST(RenderCommand, StatsCountTrajectoryEvaluationsForEachIntegrator) {
    const std::string dir = test::TempDir();
    double perTrajectory[2] = {0, 0};
    const char* integrators[2] = {"rk45", "rk23"};
    for (int i = 0; i < 2; ++i) {
        const std::string stats = dir + "/" + integrators[i] + ".json";
        const test::CommandResult r =
            test::RunBlobtex(std::string("render -q --width 24 --height 32 --integrator ") +
                             integrators[i] + " -o '" + dir + "/x.png' --stats '" + stats + "'");
        ASSERT_EQ(r.exitCode, 0) << r.err;
        std::ifstream in(stats);
        const nlohmann::json j = nlohmann::json::parse(in);
        const double trajectories = j["trajectories"].get<double>();
        ASSERT_GT(trajectories, 50) << integrators[i];
        perTrajectory[i] = j["trajectory_evaluations"].get<double>() / trajectories;
        // At least the first direction and one step's stages.
        EXPECT_GE(perTrajectory[i], i == 0 ? 7 : 4) << integrators[i];
    }
    EXPECT_LT(perTrajectory[1], perTrajectory[0]);
}

// An image larger than the memory the process may take is refused before any pixel work, in
// one line, with the size it needs. (AddressSanitizer needs far more address space than the
// limit, so the sanitized build skips this.)
TEST(RenderCommand, AnImageTooLargeForMemoryIsRefusedAtOnce) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "address-space limits do not apply under AddressSanitizer";
#endif
    const std::string dir = test::TempDir();
    const test::CommandResult r = test::RunBlobtex(
        "render -q --width 16384 --height 4096 -o '" + dir + "/big.png'", "", "ulimit -v 600000; ");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_EQ(r.err.rfind("blobtex: a 16384×4096 image needs about ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("available to this process"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_LT(r.seconds, 5);
    EXPECT_FALSE(std::filesystem::exists(dir + "/big.png"));
}

// A texture whose header claims more pixels than the memory left can hold is refused at load,
// before it is decoded: a PNG signature and an IHDR chunk of 8192×8192 (1 GB decoded) under a
// 600 MB address-space limit.
TEST(RenderCommand, ATextureTooLargeForMemoryIsRefusedBeforeDecoding) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "address-space limits do not apply under AddressSanitizer";
#endif
    const std::string dir = test::TempDir();
    const unsigned char header[] = {0x89, 'P', 'N',  'G', '\r', '\n', 0x1a, '\n',  // signature
                                    0,    0,   0,    13,  'I',  'H',  'D',  'R',   // IHDR, 13 bytes
                                    0,    0,   0x20, 0,   0,    0,    0x20, 0,     // 8192 × 8192
                                    8,    2,   0,    0,   0,                       // 8-bit RGB
                                    0,    0,   0,    0};                           // CRC (unread)
    test::WriteFile(dir, "big.png",
                    std::string(reinterpret_cast<const char*>(header), sizeof header));
    const std::string scene = test::WriteFile(
        dir, "scene.yaml",
        "textures: {big: {file: big.png}}\nmodel: {point: {center: [0, 0, 0], radius: 1, "
        "texture: big}}\n");
    const test::CommandResult r =
        test::RunBlobtex("check '" + scene + "'", "", "ulimit -v 600000; ");
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("a 8192×8192 image needs about 1.0 GB"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("available to this process"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
}  // namespace blobtex
