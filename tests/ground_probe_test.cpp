// The ground plane, the sky and the lights are outside the field: `probe` cannot tell them.
#include <gtest/gtest.h>

#include "testutil/testutil.h"

namespace blobtex {
namespace {

TEST(Ground, TheGroundSkyAndLightsNeverEnterTheField) {
    // `probe` reports the field, its gradient and the eq.-3 weights: the same, byte for byte,
    // with and without a ground plane right through the model, a sky and other lights.
    const std::string dir = test::TempDir();
    const std::string model =
        "model: {blend: [{point: {center: [0, 0, 0], radius: 2}}, {line: "
        "{from: [0, 0, 0], to: [1, 1, 0], radius: 1.2}}]}\n";
    const std::string plain = test::WriteFile(dir, "plain.yaml", model);
    const std::string staged = test::WriteFile(
        dir, "staged.yaml",
        "ground: {height: 0.2}\nsky: {zenith: [0, 0, 1], horizon: [1, 1, 1]}\nlights: [{type: "
        "sun, direction: [0, -1, 0], angle: 3}]\n" +
            model);
    const std::string points = "0 0.2 0\n0.5 0.1 0.3\n-0.7 0.2 0.2\n1 1 0\n0 -0.9 0\n";
    const test::CommandResult a = test::RunBlobtex("probe '" + plain + "'", points);
    const test::CommandResult b = test::RunBlobtex("probe '" + staged + "'", points);
    ASSERT_EQ(a.exitCode, 0) << a.err;
    ASSERT_EQ(b.exitCode, 0) << b.err;
    EXPECT_EQ(a.out, b.out);
    EXPECT_NE(a.out.find("\"field\""), std::string::npos);
}

}  // namespace
}  // namespace blobtex
