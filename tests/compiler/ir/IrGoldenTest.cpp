// `facetc --emit=ir` over tests/compiler/ir/golden/*.slang: the printed IR (and any diagnostics) must equal the
// sibling .ir file. A first line `//FACETC-ARGS: ...` gives extra options (-entry, -specialize). Every input
// must compile cleanly, and the IR is validated on the way (an invalid module is a diagnostic, so it shows in
// the golden text). FACET_UPDATE_GOLDEN=1 rewrites the .ir files.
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

std::vector<std::string> argumentsOf(const std::string& source) {
    const std::string marker = "//FACETC-ARGS:";
    std::vector<std::string> args;
    if (source.rfind(marker, 0) != 0) return args;
    std::istringstream line(source.substr(marker.size(), source.find('\n') - marker.size()));
    for (std::string word; line >> word;) args.push_back(word);
    return args;
}

TEST(IrGolden, PrintedIrMatchesGoldenFiles) {
    std::filesystem::current_path(FACET_SOURCE_DIR);
    const bool update = std::getenv("FACET_UPDATE_GOLDEN") != nullptr;
    size_t checked = 0;
    for (const auto& entry : std::filesystem::directory_iterator("tests/compiler/ir/golden")) {
        if (entry.path().extension() != ".slang") continue;
        const std::string file = entry.path().generic_string();
        std::vector<std::string> args = argumentsOf(readFile(entry.path()));
        args.insert(args.begin(), {file, "--emit=ir"});
        auto options = parseOptions(args);
        ASSERT_TRUE(options.ok()) << file << ": " << options.message();
        FacetcResult result = runFacetc(options.value());
        EXPECT_TRUE(result.succeeded()) << file << ":\n" << result.diagnostics;
        EXPECT_EQ(result.diagnostics, "") << file;
        std::filesystem::path expectedPath = entry.path();
        expectedPath.replace_extension(".ir");
        if (update)
            std::ofstream(expectedPath, std::ios::binary) << result.output;
        else
            EXPECT_EQ(result.output, readFile(expectedPath)) << "for " << file << " (FACET_UPDATE_GOLDEN=1 rewrites)";
        ++checked;
    }
    EXPECT_GE(checked, 4u);
}

}  // namespace
}  // namespace facet::compiler::driver
