// The diagnostics corpus through the driver, exactly as `facetc FILE` runs it from the repository root: for
// each tests/diagnostics/<folder>/*.slang the formatted diagnostics must equal the sibling .expected file. A
// file whose first line is `//FACETC-ARGS: ...` runs with those options (the program corpus compiles);
// tests/diagnostics/lower runs as `facetc FILE --emit=ir` (the lowering reports them). FACET_UPDATE_GOLDEN=1
// rewrites the .expected files instead.
#include <gtest/gtest.h>

#include "Golden.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "Facetc.h"

namespace facet::compiler::driver {
namespace {


class DriverGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(DriverGolden, DiagnosticsMatchExpectedFiles) {
    std::filesystem::current_path(FACET_SOURCE_DIR);
    size_t checked = 0;
    for (const auto& entry : std::filesystem::directory_iterator("tests/diagnostics/" + GetParam())) {
        if (entry.path().extension() != ".slang") continue;
        // A program's codes (tests/diagnostics/program) need a compile: its first line gives the options.
        std::vector<std::string> args = facet::test::facetcArgumentsOf(facet::test::readText(entry.path()));
        args.insert(args.begin(), entry.path().generic_string());
        auto parsed = parseOptions(args);
        ASSERT_TRUE(parsed.ok()) << entry.path() << ": " << parsed.message();
        Options options = parsed.value();
        // The lowering's diagnostics (interface-typed values, LowerExistentials.cpp) need the lowered module.
        if (GetParam() == "lower") options.emit = EmitKind::Ir;
        FacetcResult result = runFacetc(options);
        std::filesystem::path expectedPath = entry.path();
        expectedPath.replace_extension(".expected");
        facet::test::expectGolden(expectedPath, result.diagnostics);
        EXPECT_FALSE(result.diagnostics.empty()) << options.inputFiles[0] << " reports nothing";
        ++checked;
    }
    EXPECT_GT(checked, 0u);
}

INSTANTIATE_TEST_SUITE_P(Corpus, DriverGolden, ::testing::Values("lexer", "preprocessor", "lower", "program"));

}  // namespace
}  // namespace facet::compiler::driver
