// Every parse diagnostic has a test file: tests/diagnostics/parser/E02NN-name.slang whose diagnostics, as
// formatDiagnostics prints them, are exactly its .expected. FACET_UPDATE_GOLDEN=1 rewrites the .expected files.
#include <gtest/gtest.h>

#include "Golden.h"
#include "ParserTestUtil.h"

namespace facet::compiler::test {
namespace {

using namespace facet::test;

const char* kDiagnosticsDir = "tests/diagnostics/parser";

bool isParseCode(DiagCode code) { return unsigned(code) >= 201 && unsigned(code) <= 299; }

class DiagnosticFile : public ::testing::TestWithParam<std::string> {};

TEST_P(DiagnosticFile, ReportsExactlyTheExpectedDiagnostics) {
    const std::string name = GetParam();
    std::string source;
    ASSERT_TRUE(readText(sourcePath(kDiagnosticsDir) / name, source));
    Parsed parsed(source, std::string(kDiagnosticsDir) + "/" + name);
    const std::string actual = parsed.diags();
    // The file is about the code in its name: that code is the first one reported.
    ASSERT_FALSE(parsed.diagnostics.diagnostics().empty()) << name << " reports nothing";
    EXPECT_EQ(diagCodeName(parsed.diagnostics.diagnostics()[0].code), name.substr(0, 5)) << actual;
    for (const Diagnostic& d : parsed.diagnostics.diagnostics())
        EXPECT_TRUE(isParseCode(d.code)) << "only parse diagnostics belong here: " << actual;
    const std::filesystem::path expectedPath =
        sourcePath(kDiagnosticsDir) / (name.substr(0, name.size() - 6) + ".expected");
    expectGolden(expectedPath, actual);
}

INSTANTIATE_TEST_SUITE_P(Files, DiagnosticFile, ::testing::ValuesIn(listFiles(sourcePath(kDiagnosticsDir), ".slang")),
                         [](const ::testing::TestParamInfo<std::string>& info) { return testNameOf(info.param); });

TEST(DiagnosticFiles, EveryParseCodeHasExactlyOneFile) {
    std::vector<std::string> files = listFiles(sourcePath(kDiagnosticsDir), ".slang");
    size_t parseCodes = 0;
    for (DiagCode code : allDiagCodes()) {
        if (!isParseCode(code)) continue;
        ++parseCodes;
        std::string prefix = diagCodeName(code) + "-";
        long count =
            std::count_if(files.begin(), files.end(), [&](const std::string& f) { return f.rfind(prefix, 0) == 0; });
        EXPECT_EQ(count, 1) << prefix << "*.slang (" << diagSummary(code) << ")";
    }
    EXPECT_EQ(files.size(), parseCodes) << "a file names no parse code";
    EXPECT_GE(parseCodes, 19u);
}

}  // namespace
}  // namespace facet::compiler::test
