// A node type added from outside the library — the test's own `pair`, two named children
// blended — is parsed, checked, named in errors and documented like a built-in one: the node
// registry is the one place a new node type is added.
#include "blobtex/blobtree/node_type.h"

#include <gtest/gtest.h>

#include "blobtex/blobtree/sum_blend.h"
#include "blobtex/io/scene.h"

namespace blobtex {
namespace {

const bool registered = [] {
    RegisterNodeType(
        NodeType{.name = "pair",
                 .summary = "the sum of two fields",
                 .keys = {{"first", KeyKind::Child, true, "one node", ""},
                          {"second", KeyKind::Child, true, "the other", ""},
                          {"gap", KeyKind::Positive, false, "unused, but checked", "1"}},
                 .build = [](NodeArgs& a) -> std::unique_ptr<Node> {
                     std::vector<std::unique_ptr<Node>> both;
                     both.push_back(a.TakeChild("first"));
                     both.push_back(a.TakeChild("second"));
                     return std::make_unique<SumBlend>(std::move(both));
                 }});
    return true;
}();

constexpr const char* PairScene = R"(model:
  pair:
    first: {point: {center: [-0.5, 0, 0], radius: 2}}
    second: {point: {center: [0.5, 0, 0], radius: 2}}
)";

TEST(NodeRegistry, AnAddedTypeParsesLikeABuiltInOne) {
    ASSERT_TRUE(registered);
    const Scene pair = ParseScene(PairScene, "<pair>", ".");
    const Scene blend = ParseScene(R"(model:
  blend:
    - point: {center: [-0.5, 0, 0], radius: 2}
    - point: {center: [0.5, 0, 0], radius: 2}
)",
                                   "<blend>", ".");
    ASSERT_EQ(pair.primitives.size(), 2u);
    for (const Vec3 p : {Vec3(0, 0, 0), Vec3(0.3, 0.8, -0.2), Vec3(-1.4, 0.1, 0.5)})
        EXPECT_EQ(pair.model->Value(p), blend.model->Value(p));
}

TEST(NodeRegistry, AnAddedTypeGetsLocatedErrors) {
    const auto errorOf = [](const std::string& text) {
        try {
            ParseScene(text, "s.yaml", ".");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string misspelt =
        "model:\n  pair:\n    first: {point: {center: [0, 0, 0], radius: 1}}\n"
        "    secnd: {point: {center: [1, 0, 0], radius: 1}}\n";
    EXPECT_EQ(errorOf(misspelt), "s.yaml:3:5: missing key 'second' in 'pair'");
    const std::string extra =
        "model:\n  pair:\n    first: {point: {center: [0, 0, 0], radius: 1}}\n"
        "    second: {point: {center: [1, 0, 0], radius: 1}}\n    gaps: 1\n";
    EXPECT_NE(errorOf(extra).find("s.yaml:5:5: unknown key 'gaps' in 'pair'"), std::string::npos)
        << errorOf(extra);
    const std::string badGap =
        "model:\n  pair:\n    first: {point: {center: [0, 0, 0], radius: 1}}\n"
        "    second: {point: {center: [1, 0, 0], radius: 1}}\n    gap: -1\n";
    EXPECT_NE(errorOf(badGap).find("s.yaml:5:10: expected a positive number for pair 'gap'"),
              std::string::npos)
        << errorOf(badGap);
    // The unknown-type message lists it with the built-in types.
    EXPECT_NE(errorOf("model: {pear: {}}\n").find(", pair"), std::string::npos);
}

TEST(NodeRegistry, AnAddedTypeIsInTheReference) {
    const std::string reference = NodeReference();
    EXPECT_NE(reference.find("#### `pair`: the sum of two fields"), std::string::npos);
    EXPECT_NE(reference.find("| `gap` | number > 0 | 1 | unused, but checked |"),
              std::string::npos);
    EXPECT_EQ(NodeReference(BuiltInNodeTypes()).find("`pair`"), std::string::npos);
}

}  // namespace
}  // namespace blobtex
