// Every diagnostic code has a test: a corpus file tests/diagnostics/<phase>/E<code>-<name>.slang with its
// expected output (checked by each phase's golden test), or, for the few codes no source file can produce, a
// named unit test listed here. The driver's own codes are checked here through runFrontEnd, as facetc runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "FrontEnd.h"
#include "facet/compiler/Diagnostics.h"

namespace facet::compiler::driver {
namespace {

/// Codes that no .slang file can trigger, and the test that covers each instead.
const std::set<DiagCode> kCoveredByUnitTests = {
    DiagCode::CannotOpenFile,   // FrontEnd.MissingInputFileIsE0001 below
    DiagCode::NotAvailableYet,  // FrontEnd.CodeGenerationIsNotAvailableYet below
    DiagCode::TooManyErrors,    // Diagnostics.ErrorLimitStopsOutput (tests/compiler/core)
    DiagCode::InternalError,    // reserved for compiler bugs: no valid or invalid input may produce it
};

TEST(DiagnosticCoverage, EveryCodeHasACorpusFileOrANamedTest) {
    std::set<unsigned> withFiles;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(FACET_SOURCE_DIR "/tests/diagnostics")) {
        std::string name = entry.path().filename().string();
        if (entry.path().extension() != ".slang" || name.size() < 5 || name[0] != 'E') continue;
        withFiles.insert(unsigned(std::stoul(name.substr(1, 4))));
        std::filesystem::path expected = entry.path();
        expected.replace_extension(".expected");
        EXPECT_TRUE(std::filesystem::exists(expected)) << name << " has no .expected file";
    }
    for (DiagCode code : allDiagCodes()) {
        if (kCoveredByUnitTests.count(code)) continue;
        EXPECT_TRUE(withFiles.count(unsigned(code)))
            << diagCodeName(code) << " (" << diagSummary(code) << ") has no file in tests/diagnostics";
    }
}

TEST(FrontEnd, MissingInputFileIsE0001) {
    Options options;
    options.inputFile = "/nonexistent/shader.slang";
    FrontEndResult result = runFrontEnd(options);
    EXPECT_FALSE(result.succeeded);
    EXPECT_EQ(result.diagnostics,
              "/nonexistent/shader.slang: error E0001: cannot open '/nonexistent/shader.slang'\n");
}

TEST(FrontEnd, CodeGenerationIsNotAvailableYet) {
    std::string path = (std::filesystem::temp_directory_path() / "facet-driver-target.slang").string();
    FILE* file = std::fopen(path.c_str(), "w");
    ASSERT_NE(file, nullptr);
    std::fputs("float4 main() : SV_Target { return float4(1, 0, 0, 1); }\n", file);
    std::fclose(file);
    Options options;
    options.inputFile = path;
    options.target = Target::Spirv;
    FrontEndResult result = runFrontEnd(options);
    EXPECT_FALSE(result.succeeded);
    // Code generation exists now (tests/compiler/glsl); what it cannot do yet is still E0002, such as a -target
    // without an entry point to generate.
    EXPECT_NE(result.diagnostics.find("error E0002: -target needs at least one -entry"),
              std::string::npos)
        << result.diagnostics;
    options.target.reset();
    EXPECT_TRUE(runFrontEnd(options).succeeded) << runFrontEnd(options).diagnostics;
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace facet::compiler::driver
