// The diagnostics corpus through the driver, exactly as `facetc FILE` runs it from the repository root: for
// each tests/diagnostics/<folder>/*.slang the formatted diagnostics must equal the sibling .expected file.
// FACET_UPDATE_GOLDEN=1 rewrites the .expected files instead.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "Facetc.h"

namespace facet::compiler::driver {
namespace {

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

class DriverGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(DriverGolden, DiagnosticsMatchExpectedFiles) {
    std::filesystem::current_path(FACET_SOURCE_DIR);
    const bool update = std::getenv("FACET_UPDATE_GOLDEN") != nullptr;
    size_t checked = 0;
    for (const auto& entry : std::filesystem::directory_iterator("tests/diagnostics/" + GetParam())) {
        if (entry.path().extension() != ".slang") continue;
        Options options;
        options.inputFiles = {entry.path().generic_string()};
        FacetcResult result = runFacetc(options);
        std::filesystem::path expectedPath = entry.path();
        expectedPath.replace_extension(".expected");
        if (update) {
            std::ofstream(expectedPath, std::ios::binary) << result.diagnostics;
        } else {
            EXPECT_EQ(result.diagnostics, readFile(expectedPath)) << "for " << options.inputFiles[0];
        }
        EXPECT_FALSE(result.diagnostics.empty()) << options.inputFiles[0] << " reports nothing";
        ++checked;
    }
    EXPECT_GT(checked, 0u);
}

INSTANTIATE_TEST_SUITE_P(Corpus, DriverGolden, ::testing::Values("lexer", "preprocessor"));

}  // namespace
}  // namespace facet::compiler::driver
