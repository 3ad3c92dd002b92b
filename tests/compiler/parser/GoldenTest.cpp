// Golden AST dumps: every golden/*.slang parses without diagnostics to exactly its .ast (printAst of the
// module). FACET_UPDATE_GOLDEN=1 rewrites the .ast files instead.
#include <gtest/gtest.h>

#include "Golden.h"
#include "ParserTestUtil.h"

namespace facet::compiler::test {
namespace {

using namespace facet::test;

const char* kGoldenDir = "tests/compiler/parser/golden";

class GoldenAst : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenAst, MatchesTheExpectedDump) {
    const std::string name = GetParam();
    std::string source;
    ASSERT_TRUE(readText(sourcePath(kGoldenDir) / name, source));
    Parsed parsed(source, std::string(kGoldenDir) + "/" + name);
    EXPECT_TRUE(parsed.diagnostics.diagnostics().empty()) << parsed.diags();
    const std::string actual = parsed.ast();
    const std::filesystem::path expectedPath = sourcePath(kGoldenDir) / (name.substr(0, name.size() - 6) + ".ast");
    expectGolden(expectedPath, actual);
}

INSTANTIATE_TEST_SUITE_P(Files, GoldenAst, ::testing::ValuesIn(listFiles(sourcePath(kGoldenDir), ".slang")),
                         [](const ::testing::TestParamInfo<std::string>& info) { return testNameOf(info.param); });

TEST(GoldenAstFiles, CoverThePaperListingsAndEveryFeatureArea) {
    std::vector<std::string> inputs = listFiles(sourcePath(kGoldenDir), ".slang");
    for (const char* required :
         {"paper-listing3-forward-pass.slang", "paper-listing4-interfaces.slang", "paper-listing5-materials.slang",
          "paper-listing6-lights.slang", "paper-listing7-composite-lights.slang", "paper-listing8-quad-light.slang",
          "structs.slang", "interfaces-generics.slang", "extensions.slang", "hlsl-globals.slang", "modules.slang",
          "enums-aliases.slang", "statements.slang", "expressions.slang", "ambiguities.slang", "hlsl-shaders.slang",
          "slang-members.slang"})
        EXPECT_NE(std::find(inputs.begin(), inputs.end(), required), inputs.end()) << required;
    // Every expected dump has its input (a renamed input leaves no stale .ast behind).
    for (const std::string& dump : listFiles(sourcePath(kGoldenDir), ".ast"))
        EXPECT_NE(std::find(inputs.begin(), inputs.end(), dump.substr(0, dump.size() - 4) + ".slang"), inputs.end())
            << dump;
}

}  // namespace
}  // namespace facet::compiler::test
