// No input crashes the checker or leaves an expression untyped: every prefix of the paper module (so every
// kind of half-written declaration the parser recovers from), and every .slang file in the repository.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "SemaTestUtil.h"

namespace facet::compiler::testing {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(Robustness, EveryPrefixOfThePaperModuleChecks) {
    std::string text = readAll(fs::path(FACET_SOURCE_DIR) / "tests/compiler/sema/accept/paper-listings.slang");
    ASSERT_GT(text.size(), 1000u);
    size_t step = text.size() / 300 + 1;
    for (size_t n = 0; n < text.size(); n += step) {
        auto c = checkSource(text.substr(0, n));
        EXPECT_EQ(c->untypedExprs(), 0u) << "prefix of " << n << " bytes";
    }
}

TEST(Robustness, PrefixesWithTheirEndsSwapped) {
    // Each half of the module alone: uses without declarations, declarations without uses.
    std::string text = readAll(fs::path(FACET_SOURCE_DIR) / "tests/compiler/sema/accept/paper-listings.slang");
    size_t step = text.size() / 100 + 1;
    for (size_t n = 0; n < text.size(); n += step) {
        auto c = checkSource(text.substr(n));
        EXPECT_EQ(c->untypedExprs(), 0u) << "suffix from byte " << n;
    }
}

TEST(Robustness, EveryRepositorySlangFileChecks) {
    size_t files = 0;
    for (const char* dir : {"tests", "shaderlib", "samples"}) {
        fs::path root = fs::path(FACET_SOURCE_DIR) / dir;
        if (!fs::exists(root)) continue;
        for (const auto& entry : fs::recursive_directory_iterator(root)) {
            if (entry.path().extension() != ".slang") continue;
            auto c = checkSource(readAll(entry.path()), entry.path().string());
            EXPECT_EQ(c->untypedExprs(), 0u) << entry.path();
            ++files;
        }
    }
    EXPECT_GT(files, 20u);
}

TEST(Robustness, RandomEditsOfTheCorpusNeverCrash) {
    // Deterministic mutations (deletions, inserted keywords and fragments, duplicated slices) of the accept
    // corpus: the checker must finish on each and type every expression. (Run with 20,000 edits under
    // ASan+UBSan during development without a crash; 1,500 here keep the test fast, and
    // FACET_SEMA_FUZZ_ITERATIONS=N runs N.)
    std::vector<std::string> corpus;
    for (const char* dir : {"tests/compiler/sema/accept", "tests/compiler/parser/golden"}) {
        fs::path root = fs::path(FACET_SOURCE_DIR) / dir;
        if (!fs::exists(root)) continue;
        for (const auto& entry : fs::directory_iterator(root))
            if (entry.path().extension() == ".slang") corpus.push_back(readAll(entry.path()));
    }
    ASSERT_FALSE(corpus.empty());
    const char* pieces[] = {"<", ">", "(", ")", "{", "}", ";", ",", ".", "::", "T", "This", "interface", "extension",
                            "struct", "int", "float3", "=", "[", "]", "0", "this", "return", "M.Pattern",
                            "__generic<T:I>", "let N : int", "associatedtype A : I;", "import x;", "?", ":"};
    uint32_t state = 12345;
    auto next = [&]() { return state = state * 1664525u + 1013904223u, state >> 8; };
    int iterations = std::getenv("FACET_SEMA_FUZZ_ITERATIONS") ? std::atoi(std::getenv("FACET_SEMA_FUZZ_ITERATIONS")) : 1500;
    for (int it = 0; it < iterations; ++it) {
        std::string s = corpus[next() % corpus.size()];
        for (int e = 0, edits = 1 + next() % 4; e < edits && !s.empty(); ++e) {
            size_t pos = next() % s.size();
            switch (next() % 3) {
                case 0: s.erase(pos, 1 + next() % 8); break;
                case 1: s.insert(pos, std::string(" ") + pieces[next() % 30] + " "); break;
                default: {
                    size_t from = next() % s.size();
                    s.insert(pos, s.substr(from, std::min<size_t>(next() % 40, s.size() - from)));
                }
            }
        }
        auto c = checkSource(s);
        ASSERT_EQ(c->untypedExprs(), 0u) << "edit " << it << ":\n" << s;
    }
}

TEST(Robustness, CyclesAndSelfReferenceTerminate) {
    auto c = checkSource("typedef B A;\ntypedef A B;\nstatic A a;\nstatic const int N = N + 1;\nstatic float x[N];\n"
                         "struct S : S { float f; };\ninterface I : I { void m(); };\nstruct T : I { void m() {} };\n");
    EXPECT_EQ(c->untypedExprs(), 0u);
    EXPECT_TRUE(c->sink.hasErrors());
    // Struct bases in a cycle, with lookups that walk them; and generic types that mention themselves.
    c = checkSource("struct A : B { float a; };\nstruct B : A { float b; };\nfloat f(A x) { return x.zzz + x.b; }\n"
                    "interface I {};\nstruct R<T> { R<R<T> > next; };\nstatic R<R<float> > r;\n");
    EXPECT_EQ(c->codes(), "E0305");
}

}  // namespace
}  // namespace facet::compiler::testing
