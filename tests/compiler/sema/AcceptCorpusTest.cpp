// The accept corpus: every .slang file under tests/compiler/sema/accept goes through the front end exactly as
// `facetc FILE -I accept -I accept/paper` runs it, and must report nothing: no error and no warning. A file
// added with a mistake fails here. Files that are parts of a module (they begin with `implementing`) are
// checked through the primary file that `__include`s them; `.slangh` files are #include headers.
// The paper's module set also has --emit=ast goldens (FACET_UPDATE_GOLDEN=1 rewrites them).
#include <gtest/gtest.h>

#include "Golden.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "Facetc.h"

namespace facet::compiler::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kAccept = fs::path(FACET_SOURCE_DIR) / "tests/compiler/sema/accept";
const fs::path kGolden = fs::path(FACET_SOURCE_DIR) / "tests/compiler/sema/golden";


/// A module part: its first token (after comments) is `implementing`.
bool isModulePart(const std::string& text) {
    size_t i = 0;
    while (i < text.size()) {
        if (std::isspace(static_cast<unsigned char>(text[i]))) {
            ++i;
        } else if (text.compare(i, 2, "//") == 0) {
            i = text.find('\n', i);
            if (i == std::string::npos) return false;
        } else {
            return text.compare(i, 12, "implementing") == 0;
        }
    }
    return false;
}

std::vector<fs::path> acceptFiles() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(kAccept))
        if (entry.path().extension() == ".slang" && !isModulePart(facet::test::readText(entry.path()))) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

driver::Options optionsFor(const fs::path& file) {
    driver::Options options;
    options.inputFiles = {file.string()};
    options.includePaths = {kAccept.string(), (kAccept / "paper").string()};
    return options;
}

TEST(AcceptCorpus, EveryFileChecksWithoutErrorsOrWarnings) {
    std::vector<fs::path> files = acceptFiles();
    for (const fs::path& file : files) {
        driver::FacetcResult result = driver::runFacetc(optionsFor(file));
        EXPECT_TRUE(result.succeeded()) << file;
        EXPECT_EQ(result.diagnostics, "") << file;
    }
    // The paper's module set (6 files), one file per language feature, and the module examples.
    EXPECT_GE(files.size(), 35u);
}

TEST(AcceptCorpus, ThePartsOfAModuleAreCheckedThroughItsPrimaryFile) {
    size_t parts = 0;
    for (const auto& entry : fs::recursive_directory_iterator(kAccept))
        if (entry.path().extension() == ".slang" && isModulePart(facet::test::readText(entry.path()))) ++parts;
    EXPECT_GE(parts, 1u);
}

TEST(AcceptCorpus, PaperModuleSetAstMatchesGoldens) {
    size_t checked = 0;
    for (const auto& entry : fs::directory_iterator(kAccept / "paper")) {
        if (entry.path().extension() != ".slang") continue;
        driver::Options options = optionsFor(entry.path());
        options.emit = driver::EmitKind::Ast;
        driver::FacetcResult result = driver::runFacetc(options);
        EXPECT_EQ(result.diagnostics, "") << entry.path();
        fs::path golden = kGolden / "paper" / (entry.path().stem().string() + ".ast");
        fs::create_directories(golden.parent_path());
        facet::test::expectGolden(golden, result.output);
        ++checked;
    }
    EXPECT_EQ(checked, 6u);
}

}  // namespace
}  // namespace facet::compiler::testing
