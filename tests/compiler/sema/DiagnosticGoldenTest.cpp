// The reject corpus: every file in tests/diagnostics/sema is checked and its formatted diagnostics compared
// with the sibling .expected file. FACET_UPDATE_GOLDEN=1 rewrites the .expected files instead. Every sema
// code (E03xx, E04xx, E05xx) must have its file, and a file must report its own code (as its first error).
#include <gtest/gtest.h>

#include "Golden.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "SemaTestUtil.h"

namespace facet::compiler::testing {
namespace {

namespace fs = std::filesystem;

const char* kDir = "tests/diagnostics/sema";


std::vector<fs::path> corpus() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(fs::path(FACET_SOURCE_DIR) / kDir))
        if (entry.path().extension() == ".slang") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

// The modules the corpus may import: tests/diagnostics/sema/modules/NAME.slang is module NAME, and the
// file `__include "NAME.slang";` finds.
ModuleSources modules() {
    ModuleSources out;
    fs::path dir = fs::path(FACET_SOURCE_DIR) / kDir / "modules";
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().extension() == ".slang") {
            std::pair<std::string, std::string> file = {std::string(kDir) + "/modules/" + entry.path().filename().string(),
                                                        facet::test::readText(entry.path())};
            out[entry.path().stem().string()] = file;
            out[entry.path().filename().string()] = file;
        }
    return out;
}

TEST(SemaDiagnosticFiles, EachMatchesItsExpectedOutput) {
    auto files = corpus();
    ASSERT_FALSE(files.empty());
    for (const fs::path& file : files) {
        std::string shown = std::string(kDir) + "/" + file.filename().string();
        auto c = checkSource(facet::test::readText(file), shown, modules());
        std::string got = c->diagnostics();
        fs::path expectedPath = file;
        expectedPath.replace_extension(".expected");
        facet::test::expectGolden(expectedPath, got);
        if (facet::test::updatingGoldens()) continue;
        std::string code = file.filename().string().substr(0, 5);
        ASSERT_FALSE(c->sink.diagnostics().empty()) << shown;
        EXPECT_EQ(diagCodeName(c->sink.diagnostics()[0].code), code) << shown << " must report its own code first";
    }
}

TEST(SemaDiagnosticFiles, EverySemaCodeHasAFile) {
    std::set<std::string> covered;
    for (const fs::path& f : corpus()) covered.insert(f.filename().string().substr(0, 5));
    // Codes the lowering reports (interface-typed values) have their files in tests/diagnostics/lower, which
    // the driver's golden test runs through the lowering; codes of the program's specialization (E0421-E0423)
    // need a compile: their files are in tests/diagnostics/program.
    for (const char* dir : {"tests/diagnostics/lower", "tests/diagnostics/program"})
        for (const auto& entry : fs::directory_iterator(fs::path(FACET_SOURCE_DIR) / dir))
            if (entry.path().extension() == ".slang") covered.insert(entry.path().filename().string().substr(0, 5));
    for (DiagCode code : allDiagCodes()) {
        unsigned n = unsigned(code);
        if (n < 300 || n >= 600) continue;
        EXPECT_TRUE(covered.count(diagCodeName(code))) << diagCodeName(code) << " has no file in " << kDir;
    }
}

}  // namespace
}  // namespace facet::compiler::testing
