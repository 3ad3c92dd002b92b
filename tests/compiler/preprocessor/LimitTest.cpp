// Limits: inputs that would recurse or grow without end finish quickly with their own diagnostic.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "PreprocessorTestUtil.h"

namespace facet::compiler::testing {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

TEST(PreprocessorLimits, SelfIncludeStopsAtTheDepthLimit) {
    TempDir dir;
    std::string self = dir.write("self.slang", "#include \"self.slang\"\nx\n");
    auto r = preprocessFile(self);
    // The main file and 64 nested includes each give one x.
    EXPECT_EQ(std::count_if(r->tokens.begin(), r->tokens.end(), [](const Token& t) { return t.text == "x"; }), 65);
    ASSERT_EQ(r->codes(), std::vector<DiagCode>{DiagCode::IncludeDepthLimit});
    EXPECT_EQ(r->message(0), "#include nested too deeply (limit 64) including 'self.slang'");
    PreprocessorOptions options;
    options.maxIncludeDepth = 3;
    auto small = preprocessFile(self, options);
    EXPECT_EQ(small->text(), "x x x x");
}

TEST(PreprocessorLimits, ExponentialIncludesStopAtTheCountLimit) {
    TempDir dir;
    // Each level includes itself twice: 2^64 files without a limit on how many are entered.
    std::string self = dir.write("twice.slang", "#include __FILE__\n#include __FILE__\nx\n");
    auto start = Clock::now();
    auto r = preprocessFile(self);
    EXPECT_LT(secondsSince(start), 20.0);
    // Each limit is reported once.
    EXPECT_EQ(r->codes(), (std::vector<DiagCode>{DiagCode::IncludeDepthLimit, DiagCode::IncludeCountLimit}));
    EXPECT_EQ(r->message(1), "more than 10000 #include directives entered a file; the rest are skipped");
    EXPECT_EQ(r->tokens.size(), 10001u + 1u);  // one x per file entered, and the end
}

TEST(PreprocessorLimits, ExponentialObjectLikeMacros) {
    std::string text = "#define A0 x\n";
    for (int i = 1; i <= 40; ++i)
        text += "#define A" + std::to_string(i) + " A" + std::to_string(i - 1) + " A" + std::to_string(i - 1) + "\n";
    text += "A40\n";
    PreprocessorOptions options;
    options.maxExpandedTokens = 100000;
    auto r = preprocessText(text, options);
    ASSERT_EQ(r->codes(), std::vector<DiagCode>{DiagCode::ExpandedTokenLimit});
    EXPECT_EQ(r->message(0), "macro expansion produced more than 100000 tokens in this translation unit; nothing more is expanded");
    EXPECT_LT(r->tokens.size(), 100000u + 100u);
    // With the default limits the one use stops at about a million tokens, quickly.
    auto start = Clock::now();
    auto d = preprocessText(text);
    EXPECT_LT(secondsSince(start), 20.0);
    ASSERT_EQ(d->codes(), std::vector<DiagCode>{DiagCode::ExpansionTooLarge});
    EXPECT_EQ(d->message(0), "the expansion of macro 'A40' produced more than 1048576 tokens; the rest of it is not expanded");
    EXPECT_EQ(d->where(d->diagnostics.diagnostics()[0].span.begin), "t.slang:42:1");
    EXPECT_LE(d->tokens.size(), size_t(PreprocessorOptions{}.maxTokensPerExpansion) + 100u);
}

TEST(PreprocessorLimits, EachTopLevelExpansionHasItsOwnBudget) {
    std::string text = "#define A0 x\n";
    for (int i = 1; i <= 12; ++i)
        text += "#define A" + std::to_string(i) + " A" + std::to_string(i - 1) + " A" + std::to_string(i - 1) + "\n";
    PreprocessorOptions options;
    options.maxTokensPerExpansion = 15000;  // one A11 charges about 3 * 4096 tokens, one A12 twice as many
    options.maxExpandedTokens = 1000000;
    auto one = preprocessText(text + "A11 A11 A11 A11 A11 A11\n", options);  // each use is within its budget
    EXPECT_EQ(one->messages(), "");
    EXPECT_EQ(one->tokens.size(), 6u * 2048u + 1u);
    auto big = preprocessText(text + "A11 A12 A11\n", options);
    ASSERT_EQ(big->codes(), std::vector<DiagCode>{DiagCode::ExpansionTooLarge});
    EXPECT_EQ(big->where(big->diagnostics.diagnostics()[0].span.begin), "t.slang:14:5");
    // The A11 after it expands again in full.
    EXPECT_EQ(std::count_if(big->tokens.end() - 2049, big->tokens.end() - 1, [](const Token& t) { return t.text == "x"; }),
              2048);
    // Many uses each within budget still meet the translation unit's budget.
    options.maxExpandedTokens = 30000;
    auto many = preprocessText(text + "A11 A11 A11 A11 A11 A11\n", options);
    EXPECT_EQ(many->codes(), std::vector<DiagCode>{DiagCode::ExpandedTokenLimit});
}

TEST(PreprocessorLimits, MacroHeavyCodeStaysWithinTheDefaultLimits) {
    const std::string macros = "#define SQR(x) ((x) * (x))\n#define LERP(a, b, t) ((a) + ((b) - (a)) * (t))\n"
                               "#define CAT(a, b) a ## b\n#define VEC(n) CAT(float, n)\n";
    const std::string line = "VEC(3) v = LERP(SQR(a.x), SQR(b.y), t) + VEC(4)(0);\n";
    std::string text = macros;
    for (int i = 0; i < 50000; ++i) text += line;
    auto r = preprocessText(text);
    EXPECT_EQ(r->messages(), "");
    auto once = preprocessText(macros + line);
    EXPECT_EQ(once->text(), "float3 v = ( ( ( ( a . x ) * ( a . x ) ) ) + ( ( ( ( b . y ) * ( b . y ) ) ) - "
                            "( ( ( a . x ) * ( a . x ) ) ) ) * ( t ) ) + float4 ( 0 ) ;");
    EXPECT_EQ(r->tokens.size(), 50000u * (once->tokens.size() - 1) + 1u);
}

TEST(PreprocessorLimits, ExponentialThroughArguments) {
    std::string text = "#define D(x) x x\n";
    std::string call = "1";
    for (int i = 0; i < 60; ++i) call = "D(" + call + ")";
    PreprocessorOptions options;
    options.maxExpandedTokens = 50000;
    auto r = preprocessText(text + call + "\n", options);
    EXPECT_EQ(r->codes(), std::vector<DiagCode>{DiagCode::ExpandedTokenLimit});
    EXPECT_LT(r->tokens.size(), 200000u);
}

TEST(PreprocessorLimits, NestedInvocationsStopAtTheDepthLimit) {
    std::string call = "1";
    for (int i = 0; i < 300; ++i) call = "F(" + call + ")";
    auto r = preprocessText("#define F(x) x\n" + call + "\n");
    ASSERT_EQ(r->codes(), std::vector<DiagCode>{DiagCode::MacroExpansionDepthLimit});
    EXPECT_EQ(r->message(0), "macro expansion nested too deeply (limit 200) at macro 'F'");
    std::string under = "1";
    for (int i = 0; i < 150; ++i) under = "F(" + under + ")";
    auto fine = preprocessText("#define F(x) x\n" + under + "\n");
    EXPECT_EQ(fine->text(), "1");
    EXPECT_EQ(fine->messages(), "");
}

TEST(PreprocessorLimits, LongMacroChainStopsAtTheDepthLimit) {
    std::string text;
    for (int i = 0; i < 500; ++i) text += "#define M" + std::to_string(i) + " M" + std::to_string(i + 1) + "\n";
    text += "M0\n";
    auto r = preprocessText(text);
    EXPECT_EQ(r->codes(), std::vector<DiagCode>{DiagCode::MacroExpansionDepthLimit});
    EXPECT_EQ(r->tokens.size(), 2u);  // the name where it stopped, and the end
}

TEST(PreprocessorLimits, DeepIfExpressions) {
    for (const char* open : {"(", "- ", "!", "1 ? "}) {
        std::string expression;
        for (int i = 0; i < 100000; ++i) expression += open;
        expression += "1";
        if (std::string(open) == "(") expression += std::string(100000, ')');
        if (std::string(open) == "1 ? ") {
            for (int i = 0; i < 100000; ++i) expression += " : 0";
        }
        auto r = preprocessText("#if " + expression + "\nyes\n#endif\n");
        ASSERT_EQ(r->codes(), std::vector<DiagCode>{DiagCode::IfExpressionDepthLimit}) << open;
        EXPECT_EQ(r->message(0), "#if expression nested too deeply (limit 256)");
        EXPECT_EQ(r->text(), "");
    }
}

TEST(PreprocessorLimits, IfExpressionDepthCountsEachNesting) {
    auto within = [](int depth, const char* open, const char* close) {
        std::string expression;
        for (int i = 0; i < depth; ++i) expression += open;
        expression += "1";
        for (int i = 0; i < depth; ++i) expression += close;
        return preprocessText("#if " + expression + "\nyes\n#endif\n")->text();
    };
    EXPECT_EQ(within(256, "(", ")"), "yes");
    EXPECT_EQ(within(257, "(", ")"), "");
    EXPECT_EQ(within(128, "!!", ""), "yes");  // 256 unary operators
    EXPECT_EQ(within(129, "!!", ""), "");
    EXPECT_EQ(within(256, "1 ? ", " : 0"), "yes");
    EXPECT_EQ(within(257, "1 ? ", " : 0"), "");
    PreprocessorOptions options;
    options.maxExpressionDepth = 2;
    EXPECT_EQ(preprocessText("#if ((1))\nyes\n#endif\n", options)->text(), "yes");
    EXPECT_EQ(preprocessText("#if (((1)))\nyes\n#endif\n", options)->codes(),
              std::vector<DiagCode>{DiagCode::IfExpressionDepthLimit});
}

TEST(PreprocessorLimits, ErrorFloodIsCapped) {
    std::string text;
    for (int i = 0; i < 5000; ++i) text += "#bogus\n";
    auto r = preprocessText(text);
    EXPECT_EQ(r->diagnostics.diagnostics().size(), DiagnosticSink::kMaxErrors + 1);
}

TEST(PreprocessorLimits, ThroughputOfPlainCode) {
    // About 50,000 lines of ordinary code with a few macros. Timing a debug or sanitizer build says little,
    // so the bound is loose: it catches quadratic behaviour, not a few percent.
    std::string text = "#define SCALE(x) ((x) * 2.0f)\n#define N 16\n";
    for (int i = 0; i < 50000; ++i)
        text += "float f" + std::to_string(i) + "(float3 v, int k) { return dot(v, v) + SCALE(k) + N; } // c\n";
    auto start = Clock::now();
    auto r = preprocessText(text);
    double seconds = secondsSince(start);
    EXPECT_EQ(r->messages(), "");
    double mbPerSecond = double(text.size()) / 1e6 / seconds;
    std::printf("[ info     ] preprocessed %.1f MB in %.3f s: %.1f MB/s\n", double(text.size()) / 1e6, seconds,
                mbPerSecond);
    EXPECT_GT(mbPerSecond, 1.0);
}

}  // namespace
}  // namespace facet::compiler::testing
