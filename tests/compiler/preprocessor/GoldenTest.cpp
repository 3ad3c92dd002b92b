// The golden corpus in tests/diagnostics/preprocessor: every .slang file there is preprocessed (with default
// options, from the repository root, so paths in messages read tests/diagnostics/preprocessor/...) and its
// formatted diagnostics must equal its .expected file. FACET_UPDATE_GOLDEN=1 rewrites the .expected files
// instead. Also checked: every preprocessor code (E0110-E0199) has a file named after it that reports it, and
// no file leaves tokens behind (so a runner through the whole compiler sees only preprocessor diagnostics).
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "Golden.h"
#include "PreprocessorTestUtil.h"

namespace facet::compiler::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFolder = "tests/diagnostics/preprocessor";

fs::path root() { return fs::path(FACET_SOURCE_DIR); }

std::vector<fs::path> corpus() {
    std::vector<fs::path> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(root() / kFolder))
        if (entry.path().extension() == ".slang") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}


/// Changes the working folder for its lifetime.
class WorkingDirectory {
public:
    explicit WorkingDirectory(const fs::path& path) : m_saved(fs::current_path()) { fs::current_path(path); }
    ~WorkingDirectory() { fs::current_path(m_saved); }

private:
    fs::path m_saved;
};

TEST(PreprocessorGolden, CorpusMatchesExpected) {
    std::vector<fs::path> files = corpus();
    ASSERT_FALSE(files.empty()) << "no .slang files in " << (root() / kFolder);
    WorkingDirectory cwd(root());
    for (const fs::path& file : files) {
        std::string relative = std::string(kFolder) + "/" + file.filename().string();
        SourceManager sources;
        DiagnosticSink sink;
        Result<FileId> id = sources.loadFile(relative);
        ASSERT_TRUE(id.ok()) << id.message();
        std::vector<Token> tokens = Preprocessor(sources, sink, PreprocessorOptions{}).preprocess(id.value());
        // Nothing is left for a parser: run through the whole compiler, a file reports only its own code.
        EXPECT_EQ(tokens.size(), 1u) << relative << " leaves tokens after preprocessing";
        std::string actual = formatDiagnostics(sources, sink);
        fs::path expected = file;
        expected.replace_extension(".expected");
        facet::test::expectGolden(expected, actual);
    }
}

TEST(PreprocessorGolden, EveryPreprocessorCodeHasAFileThatReportsIt) {
    std::vector<fs::path> files = corpus();
    for (DiagCode code : allDiagCodes()) {
        if (unsigned(code) < 110 || unsigned(code) > 199) continue;
        const std::string name = diagCodeName(code);
        auto file = std::find_if(files.begin(), files.end(), [&](const fs::path& f) {
            return f.filename().string().rfind(name + "-", 0) == 0;
        });
        if (file == files.end()) {
            ADD_FAILURE() << name << " (" << diagSummary(code) << ") has no file in " << kFolder;
            continue;
        }
        fs::path expected = *file;
        expected.replace_extension(".expected");
        EXPECT_NE(facet::test::readText(expected).find(" " + name + ": "), std::string::npos)
            << expected << " does not report " << name;
    }
}

}  // namespace
}  // namespace facet::compiler::testing
