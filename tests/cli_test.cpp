// The command line: check, examples and probe, through the real executable.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "blobtex/attrib/attribute.h"
#include "blobtex/io/examples.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

std::vector<nlohmann::json> JsonLines(const std::string& text) {
    std::vector<nlohmann::json> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) out.push_back(nlohmann::json::parse(line));
    return out;
}

// Every usage error is one line: `blobtex: `, the option or argument at fault, what was
// expected — exit 2, and no work done. The table gives the command line and a phrase the
// message must contain.
struct BadCommand {
    std::string label, args, phrase;
};
void PrintTo(const BadCommand& c, std::ostream* os) { *os << c.label; }

class BadCommandLine : public ::testing::TestWithParam<BadCommand> {};

TEST_P(BadCommandLine, GivesOneLineAndExitsTwo) {
    const BadCommand& c = GetParam();
    const test::CommandResult r = test::RunBlobtex(c.args);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_EQ(r.err.rfind("blobtex: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(c.phrase), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 240u) << r.err;  // numbers printed readably, not 309 digits
    EXPECT_TRUE(r.out.empty()) << r.out;
}

std::vector<BadCommand> BadCommands() {
    const std::string dir = test::TempDir();
    const std::string same = dir + "/same.png";
    return {
        {"negative_width", "render --width -5", "--width"},
        {"zero_step", "render --step 0 -q --width 8 --height 8 -o '" + dir + "/a.png'",
         "--step: expected a finite number > 0, got '0'"},
        {"nan_step", "render --step nan -q --width 8 --height 8 -o '" + dir + "/a.png'",
         "--step: expected a finite number > 0, got 'nan'"},
        {"unknown_option", "render --bogus", "--bogus"},
        {"zero_tolerance", "render --tolerance 0 -q --width 8 --height 8 -o '" + dir + "/a.png'",
         "--tolerance: expected a finite number > 0, got '0'"},
        {"unknown_command", "rendr", "unknown command 'rendr'"},
        {"no_command", "", "a command is required"},
        {"empty_scene", "check ''", "not an empty string"},
        {"points_directory", "probe fig2 --points '" + dir + "'", "a directory, not a file"},
        {"points_device", "probe fig2 --points /dev/zero", "not a regular file"},
        {"scene_device", "check /dev/zero", "not a regular file"},
        {"stats_over_image",
         "render -q --width 8 --height 8 -o '" + same + "' --stats '" + same + "'",
         "the same file as -o"},
        {"no_output_folder", "render -q --width 8 --height 8 -o '" + dir + "/nowhere/a.png'",
         "no folder"},
    };
}

INSTANTIATE_TEST_SUITE_P(Table, BadCommandLine, ::testing::ValuesIn(BadCommands()),
                         [](const auto& p) { return p.param.label; });

TEST(CheckCommand, SummarisesTheDefaultScene) {
    const test::CommandResult r = test::RunBlobtex("check");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("scene: <builtin:fig7c>"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("primitives: 2 (line 1, point 1)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("support bounds:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("mapping: field\n"), std::string::npos) << r.out;
}

TEST(CheckCommand, ShowsTheSceneMappingAndItsAuxiliarySurface) {
    const test::CommandResult r = test::RunBlobtex("check fig7a");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("mapping: zonenschein-global\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("auxiliary: cylinder [0, -3.8, 0] .. [0, 3.2, 0], radius 2, texture fig7"),
              std::string::npos)
        << r.out;
}

TEST(CheckCommand, ShowsTheSkyGroundAndSurfaceBounds) {
    const test::CommandResult r = test::RunBlobtex("check '" + std::string(BLOBTEX_SOURCE_DIR) +
                                                   "/examples/scenes/cup.yaml'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("sky: gradient, strength 0.45\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("ground: y = 0, texture wood\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("surface bounds: ["), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("camera: auto"), std::string::npos) << r.out;
}

TEST(ExamplesCommand, ListsAndPrintsParsableYaml) {
    const test::CommandResult list = test::RunBlobtex("examples");
    ASSERT_EQ(list.exitCode, 0);
    EXPECT_NE(list.out.find("fig7c"), std::string::npos);
    EXPECT_NE(list.out.find("[default]"), std::string::npos);
    const test::CommandResult one = test::RunBlobtex("examples fig2");
    ASSERT_EQ(one.exitCode, 0);
    const std::string path = test::WriteFile(test::TempDir(), "fig2.yaml", one.out);
    const test::CommandResult check = test::RunBlobtex("check '" + path + "'");
    EXPECT_EQ(check.exitCode, 0) << check.err;
}

TEST(CheckCommand, SummarisesThePapersPracticalModels) {
    const test::CommandResult cup = test::RunBlobtex("check fig8");
    ASSERT_EQ(cup.exitCode, 0) << cup.err;
    EXPECT_NE(cup.out.find("primitives: 3 (circle 1, line 2), 1 textured"), std::string::npos)
        << cup.out;
    EXPECT_NE(cup.out.find("difference 1"), std::string::npos) << cup.out;
    EXPECT_NE(cup.out.find("taper 1"), std::string::npos) << cup.out;
    const test::CommandResult shell = test::RunBlobtex("check fig9");
    ASSERT_EQ(shell.exitCode, 0) << shell.err;
    EXPECT_NE(shell.out.find("primitives: 151 (cone 46, line 45, point 60), 151 textured"),
              std::string::npos)
        << shell.out;
    EXPECT_NE(shell.out.find("regions: 15\n  whorl.0 (blend): zonenschein-global, 3 primitive(s)"),
              std::string::npos)
        << shell.out;
    // The printed example is the scene itself: it checks the same from a file.
    const std::string dir = test::TempDir();
    const std::string file =
        test::WriteFile(dir, "fig9.yaml", test::RunBlobtex("examples fig9").out);
    const test::CommandResult again = test::RunBlobtex("check '" + file + "'");
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_EQ(again.out.substr(again.out.find('\n')), shell.out.substr(shell.out.find('\n')));
}

TEST(ProbeCommand, ReportsFieldGradientAndEq3Weights) {
    const Scene scene = LoadExample("fig2");
    const test::CommandResult r =
        test::RunBlobtex("probe fig2", "0 0 0\n# comment\n\n-1 0.5 0.2\n9 9 9\n");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto lines = JsonLines(r.out);
    ASSERT_EQ(lines.size(), 3u);
    for (const auto& j : lines) {
        const Vec3 p(j["point"][0], j["point"][1], j["point"][2]);
        const FieldSample s = scene.model->Sample(p);
        EXPECT_DOUBLE_EQ(j["field"].get<double>(), s.value);
        EXPECT_DOUBLE_EQ(j["gradient"][0].get<double>(), s.gradient.x);
        double sum = 0;
        for (const auto& w : j["primitives"]) sum += w["weight"].get<double>();
        if (s.value > 0) {
            EXPECT_NEAR(sum, 1, 1e-12);
            const Vec3 c = InterpolateAttributes(AttributeWeights(*scene.model, p)).color;
            EXPECT_DOUBLE_EQ(j["color"][2].get<double>(), c.z);
        } else {
            EXPECT_TRUE(j["primitives"].empty());
            EXPECT_TRUE(j["color"].is_null());
        }
    }
    // At the midpoint of the two equal points the weights are 1/2 each.
    EXPECT_NEAR(lines[0]["primitives"][0]["weight"].get<double>(), 0.5, 1e-12);
}

TEST(ProbeCommand, OntoSurfaceLandsOnTheIsoSurface) {
    const std::string dir = test::TempDir();
    const std::string pts =
        test::WriteFile(dir, "points.txt", "0 0 0.1\n0.3 -1 0.2\n0 2.5 0\n20 0 0\n");
    const test::CommandResult r =
        test::RunBlobtex("probe fig7c --onto-surface --points '" + pts + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto lines = JsonLines(r.out);
    ASSERT_EQ(lines.size(), 4u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_FALSE(lines[i].contains("error")) << lines[i].dump();
        EXPECT_NEAR(lines[i]["field"].get<double>(), 0.5, 1e-9) << lines[i].dump();
    }
    // Far outside every support the field is zero: no gradient to follow.
    EXPECT_TRUE(lines[3].contains("error"));
    EXPECT_EQ(lines[3]["input"][0].get<double>(), 20);
}

TEST(ProbeCommand, ReportsEachPrimitivesRegionAndMethod) {
    const std::string dir = test::TempDir();
    const std::string scene = test::WriteFile(dir, "regions.yaml", R"(
textures: {t: {procedural: uv}}
model:
  union:
    - blend:
        name: whorl
        mapping: zonenschein-global
        texture: t
        children: [{line: {name: a, from: [-4, -2, 0], to: [-4, 2, 0], radius: 1.2}}]
    - line: {name: b, from: [4, -2, 0], to: [4, 2, 0], radius: 1.2, texture: t}
)");
    const test::CommandResult r = test::RunBlobtex("probe '" + scene + "'", "-4 0 0.6\n4 0 0.6\n");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto lines = JsonLines(r.out);
    ASSERT_EQ(lines.size(), 2u);
    const auto& a = lines[0]["primitives"][0];
    EXPECT_EQ(a["region"], "whorl");
    EXPECT_EQ(a["mapping"], "zonenschein-global");
    EXPECT_EQ(a["method"], "auxiliary");
    const auto& b = lines[1]["primitives"][0];
    EXPECT_TRUE(b["region"].is_null());
    EXPECT_EQ(b["mapping"], "field");
    EXPECT_EQ(b["method"], "closed-form");
    const test::CommandResult check = test::RunBlobtex("check '" + scene + "'");
    ASSERT_EQ(check.exitCode, 0) << check.err;
    EXPECT_NE(check.out.find("regions: 1\n  whorl (blend): zonenschein-global, 1 primitive(s), "
                             "auxiliary fitted to the subtree, texture t"),
              std::string::npos)
        << check.out;
}

TEST(ProbeCommand, BadPointLineIsBadInputWithLocation) {
    const test::CommandResult r = test::RunBlobtex("probe fig2", "0 0 0\n  1 2 x\n");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("blobtex: <stdin>:2:3: expected three finite numbers"), std::string::npos)
        << r.err;
}

}  // namespace
}  // namespace blobtex
