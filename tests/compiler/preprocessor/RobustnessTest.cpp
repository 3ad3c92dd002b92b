// Random inputs built from preprocessor fragments: whatever the input, the run ends, the output ends with
// exactly one EndOfFile, every token's location is in a real file, and no private flag leaks out.
#include <cstdlib>
#include <random>

#include "PreprocessorTestUtil.h"

namespace facet::compiler::testing {
namespace {

TEST(PreprocessorRobustness, RandomFragmentsKeepTheInvariants) {
    const char* fragments[] = {
        "#define A B B\n", "#define B A\n", "#define F(x, ...) x ## __VA_ARGS__ #x F\n", "#define G(a) F(a, a) G\n",
        "#define H(x) H(x x)\n", "#define E\n", "#undef A\n", "#undef F\n", "#if A\n", "#ifdef F\n", "#ifndef B\n",
        "#elif F(1, 2)\n", "#else\n", "#endif\n", "#if defined(A) && (1 / 0 || 2 ? 3 : 4)\n", "#include \"t.slang\"\n",
        "#include <x>\n", "#pragma once\n", "#error e\n", "#line 3\n", "#\n", "#foo\n", "A ", "B ", "F(", "G(", "H(",
        ")", "(", ",", " 1 ", "x ", "##", "#", "\"s\" ", "'c' ", "__LINE__ ", "__FILE__ ", "__COUNTER__ ", "\n",
        "\\\n", "/*", "*/", "E ", "...", "__VA_ARGS__ ", "defined ", "1.5f ",
    };
    const int kRuns = std::getenv("FACET_PP_FUZZ_RUNS") ? std::atoi(std::getenv("FACET_PP_FUZZ_RUNS")) : 400;
    std::mt19937 random(12345);
    std::uniform_int_distribution<size_t> pick(0, std::size(fragments) - 1);
    PreprocessorOptions options;
    options.maxExpandedTokens = 20000;
    options.maxIncludeDepth = 4;
    options.maxIncludes = 50;
    size_t tokens = 0, diagnostics = 0;
    for (int run = 0; run < kRuns; ++run) {
        std::string text;
        int count = 1 + int(random() % 200);
        for (int i = 0; i < count; ++i) text += fragments[pick(random)];
        auto r = preprocessText(text, options);
        ASSERT_FALSE(r->tokens.empty()) << text;
        EXPECT_EQ(r->tokens.back().kind, TokenKind::EndOfFile) << text;
        for (size_t i = 0; i < r->tokens.size(); ++i) {
            const Token& t = r->tokens[i];
            EXPECT_NE(r->sources.fileOf(t.loc), nullptr) << "token '" << t.text << "' in:\n" << text;
            EXPECT_EQ(t.flags & ~(kAtStartOfLine | kPrecededBySpace | kFromMacroExpansion), 0) << text;
            if (i + 1 < r->tokens.size()) {
                EXPECT_NE(t.kind, TokenKind::EndOfFile) << text;
            }
        }
        for (const Diagnostic& d : r->diagnostics.diagnostics()) {
            EXPECT_NE(r->sources.fileOf(d.span.begin), nullptr) << d.message << " in:\n" << text;
        }
        tokens += r->tokens.size();
        diagnostics += r->diagnostics.diagnostics().size();
        if (::testing::Test::HasFailure()) break;
    }
    // The inputs do exercise something: many tokens come out, and many diagnostics.
    EXPECT_GT(tokens, 4000u);
    EXPECT_GT(diagnostics, 400u);
    std::printf("[ info     ] %zu tokens, %zu diagnostics\n", tokens, diagnostics);
}

}  // namespace
}  // namespace facet::compiler::testing
