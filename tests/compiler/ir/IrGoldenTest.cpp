// `facetc --emit=ir` over tests/compiler/ir/golden/*.slang: the printed IR (and any diagnostics) must equal the
// sibling .ir file. A first line `//FACETC-ARGS: ...` gives extra options (-entry, -specialize). Every input
// must compile cleanly, and the IR is validated on the way (an invalid module is a diagnostic, so it shows in
// the golden text). FACET_UPDATE_GOLDEN=1 rewrites the .ir files.
#include <gtest/gtest.h>

#include "Golden.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "Facetc.h"

namespace facet::compiler::driver {
namespace {


TEST(IrGolden, PrintedIrMatchesGoldenFiles) {
    std::filesystem::current_path(FACET_SOURCE_DIR);
    size_t checked = 0;
    for (const auto& entry : std::filesystem::directory_iterator("tests/compiler/ir/golden")) {
        if (entry.path().extension() != ".slang") continue;
        const std::string file = entry.path().generic_string();
        std::vector<std::string> args = facet::test::facetcArgumentsOf(facet::test::readText(entry.path()));
        args.insert(args.begin(), {file, "--emit=ir"});
        auto options = parseOptions(args);
        ASSERT_TRUE(options.ok()) << file << ": " << options.message();
        FacetcResult result = runFacetc(options.value());
        EXPECT_TRUE(result.succeeded()) << file << ":\n" << result.diagnostics;
        EXPECT_EQ(result.diagnostics, "") << file;
        std::filesystem::path expectedPath = entry.path();
        expectedPath.replace_extension(".ir");
        facet::test::expectGolden(expectedPath, result.output);
        ++checked;
    }
    EXPECT_GE(checked, 4u);
}

}  // namespace
}  // namespace facet::compiler::driver
