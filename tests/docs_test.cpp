// The documentation that is generated from code is current.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "blobtex/blobtree/node_type.h"
#include "blobtex/skeleton/skeleton_type.h"

namespace blobtex {
namespace {

std::string ReadSourceFile(const std::string& relative) {
    std::ifstream in(std::string(BLOBTEX_SOURCE_DIR) + "/" + relative);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The block of docs/scene-format.md between the markers of `what` is `generated`.
void ExpectGeneratedBlock(const std::string& what, const std::string& generated) {
    const std::string doc = ReadSourceFile("docs/scene-format.md");
    const std::string begin = "<!-- " + what + " reference: generated from the registry -->\n";
    const std::string end = "<!-- end of " + what + " reference -->";
    const size_t b = doc.find(begin), e = doc.find(end);
    ASSERT_NE(b, std::string::npos) << "docs/scene-format.md lacks the marker " << begin;
    ASSERT_NE(e, std::string::npos) << "docs/scene-format.md lacks the marker " << end;
    const std::string expected = "\n" + generated;
    EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), expected)
        << "replace the block between the markers with:\n"
        << expected;
}

TEST(SceneFormatDoc, SkeletonReferenceMatchesTheRegistry) {
    ExpectGeneratedBlock("skeleton", SkeletonReference(BuiltInSkeletonTypes()));
}

TEST(SceneFormatDoc, NodeReferenceMatchesTheRegistry) {
    ExpectGeneratedBlock("node", NodeReference(BuiltInNodeTypes()));
}

}  // namespace
}  // namespace blobtex
