// Every diagnostic code has a test: a corpus file tests/diagnostics/<phase>/E<code>-<name>.slang with its
// expected output (checked by each phase's golden test), or, for the few codes no source file can produce, a
// named unit test listed here. The driver's own codes are checked here through runFrontEnd, as facetc runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "Facetc.h"
#include "facet/compiler/Diagnostics.h"

namespace facet::compiler::driver {
namespace {

/// Codes that no .slang file can trigger, and the test that covers each instead.
const std::set<DiagCode> kCoveredByUnitTests = {
    DiagCode::CannotOpenFile,   // FrontEnd.MissingInputFileIsE0001 below
    DiagCode::NotAvailableYet,  // GlslDiagnostics.* (tests/compiler/glsl): constructs the targets cannot express
    DiagCode::NoSuchEntryPoint,             // Facetc.EntryPointErrorsAreLocated below
    DiagCode::SpecializationArgumentCount,  // Facetc.EntryPointErrorsAreLocated below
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
    options.inputFiles = {"/nonexistent/shader.slang"};
    FacetcResult result = runFacetc(options);
    EXPECT_FALSE(result.succeeded());
    EXPECT_EQ(result.diagnostics,
              "/nonexistent/shader.slang: error E0001: cannot open '/nonexistent/shader.slang'\n");
}

// The driver's own codes, through runFacetc as the binary runs them: each names the input file or the
// declaration it is about, never <unknown>.
TEST(Facetc, EntryPointErrorsAreLocated) {
    std::string path = (std::filesystem::temp_directory_path() / "facet-driver-entry.slang").string();
    FILE* file = std::fopen(path.c_str(), "w");
    ASSERT_NE(file, nullptr);
    std::fputs("float4 main() : SV_Target { return float4(1, 0, 0, 1); }\n"
               "[shader(\"compute\")] [numthreads(1, 1, 1)] void g<let N : int>() {}\n", file);
    std::fclose(file);
    auto run = [&](std::vector<std::string> args) {
        args.insert(args.begin(), path);
        auto options = parseOptions(args);
        EXPECT_TRUE(options.ok()) << options.message();
        return runFacetc(options.value());
    };
    FacetcResult missing = run({"-target", "glsl", "-entry", "nothere"});
    EXPECT_FALSE(missing.succeeded());
    EXPECT_EQ(missing.diagnostics, path + ": error E0003: module 'facet-driver-entry' has no entry point named "
                                          "'nothere' (a function with [shader(\"...\")] or [numthreads]; give -stage "
                                          "for another function)\n");
    FacetcResult count = run({"-target", "glsl", "-entry", "g"});
    EXPECT_FALSE(count.succeeded());
    EXPECT_NE(count.diagnostics.find(path + ":2:48: error E0004: the program's entry points take 1 specialization "
                                            "argument(s) (g 1), 0 given"),
              std::string::npos)
        << count.diagnostics;
    FacetcResult withStage = run({"-target", "glsl", "-entry", "main", "-stage", "fragment"});
    EXPECT_TRUE(withStage.succeeded()) << withStage.diagnostics;
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace facet::compiler::driver
