#include "blobtex/plot/slice_plot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "blobtex/io/examples.h"
#include "testutil/testutil.h"

namespace blobtex {
namespace {

size_t Count(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

TEST(SlicePlot, Figure6HasContourSkeletonsAndTrajectories) {
    const Scene scene = LoadExample("fig6");
    PlotSettings settings;
    settings.primitive = "C";
    settings.resolution = 200;
    PlotStats stats;
    const std::string svg = PlotSlice(scene, settings, &stats);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    EXPECT_EQ(Count(svg, "r=\"4\""), 3u);  // the three point skeletons
    // Trajectories: some straight (C alone), some bent through the blends, none failed.
    EXPECT_GT(stats.trajectories, 20);
    EXPECT_GT(stats.straight, 3);
    EXPECT_LT(stats.straight, stats.trajectories);
    EXPECT_EQ(stats.fallbacks, 0);
    EXPECT_EQ(Count(svg, "<polyline"), static_cast<size_t>(stats.trajectories));
}

TEST(PlotCommand, WritesSvgAndRejectsBadPlanes) {
    const std::string out = test::TempDir() + "/fig6.svg";
    const test::CommandResult r =
        test::RunBlobtex("plot fig6 --plane z=0 --primitive C -o '" + out + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // The file is the figure: an SVG with the three skeletons and one polyline per trajectory
    // the summary line counts.
    std::ifstream in(out);
    const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_EQ(Count(svg, "r=\"4\""), 3u);
    const size_t at = r.err.find(": ", r.err.find("wrote"));
    ASSERT_NE(at, std::string::npos) << r.err;
    EXPECT_EQ(Count(svg, "<polyline"), std::stoul(r.err.substr(at + 2))) << r.err;
    EXPECT_EQ(test::RunBlobtex("plot fig6 --plane w=0").exitCode, 2);
    EXPECT_EQ(test::RunBlobtex("plot fig6 --plane z=abc").exitCode, 2);
    EXPECT_EQ(test::RunBlobtex("plot fig6 --primitive nobody -o '" + out + "'").exitCode, 2);
}

}  // namespace
}  // namespace blobtex
