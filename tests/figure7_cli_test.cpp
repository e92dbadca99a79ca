// Figure 7 and Table 1 through the executable: `bench table1`, `figure fig7`, the Zonenschein
// mappings in `render`.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "testutil/testutil.h"

namespace blobtex {
namespace {

TEST(NodesBenchCommand, RendersEveryCaseBesideItsCounterpartAndWritesJson) {
    const std::string dir = test::TempDir();
    const std::string json = dir + "/nodes.json";
    const test::CommandResult r =
        test::RunBlobtex("bench nodes --width 24 --height 18 --spp 1 --rounds 1 --dir '" + dir +
                         "' --json '" + json + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* row : {"| union |", "| taper |", "| polyline (200 points) |", "| snowman |",
                            "| cup |", "targets missed"})
        EXPECT_NE(r.out.find(row), std::string::npos) << row << "\n" << r.out;
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_EQ(j["nodes"].size(), 11u);
    ASSERT_EQ(j["artist"].size(), 3u);
    // The table reports what each scene's own `blobtex render` measured (its --stats file), and
    // each rendered image has the size asked for.
    const auto measured = [&](const std::string& tag) {
        std::ifstream stats(dir + "/" + tag + ".stats.json");
        const nlohmann::json js = nlohmann::json::parse(stats);
        int w = 0, h = 0, n = 0;
        EXPECT_EQ(stbi_info((dir + "/" + tag + ".png").c_str(), &w, &h, &n), 1) << tag;
        EXPECT_EQ(w, 24) << tag;
        EXPECT_EQ(h, 18) << tag;
        return js["field_evaluations_per_ray"].get<double>();
    };
    for (const auto& n : j["nodes"]) {
        const std::string name = n["node"], tag = name.substr(0, name.find(' '));
        EXPECT_DOUBLE_EQ(n["evaluations_per_ray"].get<double>(), measured(tag)) << name;
        EXPECT_DOUBLE_EQ(n["plain_evaluations_per_ray"].get<double>(), measured(tag + "-blend"))
            << name;
    }
    for (const auto& a : j["artist"])
        EXPECT_DOUBLE_EQ(a["evaluations_per_ray"].get<double>(), measured(a["scene"]))
            << a["scene"];
}

TEST(Table1Command, MeasuresEveryMethodInOneRunAndWritesJson) {
    const std::string dir = test::TempDir();
    const std::string json = dir + "/table1.json";
    const test::CommandResult r = test::RunBlobtex(
        "bench table1 --width 48 --height 64 --spp 1 --rounds 1 --json '" + json + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* row : {"| none |", "| direct |", "| field |", "| zonenschein-per-primitive |",
                            "| zonenschein-global |", "7(a): 0.95, 25.78", "7(c): 0.27, 1.52"})
        EXPECT_NE(r.out.find(row), std::string::npos) << row << "\n" << r.out;
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_EQ(j["methods"].size(), 5u);
    for (const auto& m : j["methods"])
        for (const char* key :
             {"name", "seconds_total", "seconds_texturing", "trajectories", "trajectory_steps"})
            EXPECT_TRUE(m.contains(key)) << key;
    // Counts, not times: no trajectories without textures or with direct mapping; every
    // textured shading point follows one in zonenschein-global; field needs fewer than
    // zonenschein-per-primitive, which traces every textured look-up.
    const auto& methods = j["methods"];
    EXPECT_EQ(methods[0]["trajectories"].get<int>(), 0);
    EXPECT_EQ(methods[1]["trajectories"].get<int>(), 0);
    const int field = methods[2]["trajectories"], perPrimitive = methods[3]["trajectories"];
    EXPECT_GT(field, 0);
    EXPECT_LT(field, perPrimitive);
    EXPECT_EQ(methods[3]["closed_form"].get<int>(), 0);
    EXPECT_GT(methods[4]["trajectories"].get<int>(), 0);
}

TEST(FigureCommand, Fig7PutsTheFourMappingsSideBySide) {
    const std::string dir = test::TempDir();
    const std::string out = dir + "/fig7.png";
    const test::CommandResult r = test::RunBlobtex(
        "figure fig7 --no-povray --width 40 --height 60 "
        "--spp 1 -o '" +
        out + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    int w, h, n;
    unsigned char* px = stbi_load(out.c_str(), &w, &h, &n, 3);
    ASSERT_NE(px, nullptr);
    EXPECT_EQ(w, 12 + 4 * (40 + 12));  // four panels and the gaps around them
    EXPECT_GT(h, 60);                  // and the captions below
    // Each panel shows the model (pixels off the white page), and the four mappings differ:
    // the same model and texture, laid on by four methods.
    const auto panelPixel = [&](int panel, int x, int y, int c) {
        return static_cast<int>(px[3 * ((12 + y) * w + 12 + panel * 52 + x) + c]);
    };
    for (int a = 0; a < 4; ++a) {
        int model = 0;
        for (int y = 0; y < 60; ++y)
            for (int x = 0; x < 40; ++x) model += panelPixel(a, x, y, 0) < 200;
        EXPECT_GT(model, 200) << "panel " << a << " is nearly empty";
        for (int b = a + 1; b < 4; ++b) {
            long diff = 0;
            for (int y = 0; y < 60; ++y)
                for (int x = 0; x < 40; ++x)
                    for (int c = 0; c < 3; ++c)
                        diff += std::abs(panelPixel(a, x, y, c) - panelPixel(b, x, y, c));
            // Field and direct agree away from the blend: they differ least.
            EXPECT_GT(diff, a == 2 && b == 3 ? 1500 : 40 * 60 * 3)
                << "panels " << a << " and " << b << " are alike";
        }
    }
    stbi_image_free(px);
    EXPECT_NE(test::RunBlobtex("figure fig10 -o '" + out + "'").exitCode, 0);
}

TEST(RenderCommand, SceneMappingIsTheDefaultAndTheFlagOverridesIt) {
    const std::string dir = test::TempDir();
    const std::string stats = dir + "/s.json";
    const auto trajectories = [&](const std::string& args) {
        const test::CommandResult r = test::RunBlobtex("render fig7a -o '" + dir +
                                                       "/x.png' --width 24 --height 32 --spp 1 "
                                                       "-q --stats '" +
                                                       stats + "' " + args);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        std::ifstream in(stats);
        const nlohmann::json j = nlohmann::json::parse(in);
        return j["trajectories"].get<long>() + j["closed_form_mappings"].get<long>();
    };
    EXPECT_GT(trajectories(""), 0);  // fig7a says zonenschein-global
    EXPECT_EQ(trajectories("--mapping none"), 0);
}

}  // namespace
}  // namespace blobtex
