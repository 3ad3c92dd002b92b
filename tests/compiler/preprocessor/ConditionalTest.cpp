// Conditionals: #if chains, #ifdef/#ifndef/defined, expression evaluation, skipped groups, and the
// diagnostics of unbalanced conditionals and bad expressions.
#include "PreprocessorTestUtil.h"

namespace facet::compiler::testing {
namespace {

/// Whether `#if expression` takes its group (with `prelude` lines before it).
std::string evaluate(const std::string& expression, const std::string& prelude = "") {
    auto r = preprocessText(prelude + "#if " + expression + "\nyes\n#else\nno\n#endif\n");
    std::string result = r->text();
    if (!r->diagnostics.diagnostics().empty()) result += " | " + r->messages();
    return result;
}

TEST(PreprocessorConditionals, IfElifElseChains) {
    auto r = preprocessText(
        "#if 0\na\n#elif 1\nb\n#elif 1\nc\n#else\nd\n#endif\n"
        "#if 1\ne\n#else\nf\n#endif\n"
        "#if 0\ng\n#elif 0\nh\n#else\ni\n#endif\n"
        "#if 1\n#if 0\nj\n#else\nk\n#endif\n#endif\n");
    EXPECT_EQ(r->text(), "b e i k");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorConditionals, IfdefIfndefDefined) {
    auto r = preprocessText(
        "#define A\n#define F(x) x\n"
        "#ifdef A\na\n#endif\n#ifndef A\nnot_a\n#endif\n#ifdef B\nb\n#endif\n#ifndef B\nnot_b\n#endif\n"
        "#if defined A && defined(A) && defined ( F ) && !defined B && !defined(B)\nall\n#endif\n");
    EXPECT_EQ(r->text(), "a not_b all");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorConditionals, DefinedOperandIsNotExpanded) {
    auto r = preprocessText("#define A B\n#if defined(A) && !defined(B)\nok\n#endif\n");
    EXPECT_EQ(r->text(), "ok");
}

TEST(PreprocessorConditionals, MacrosInExpressions) {
    EXPECT_EQ(evaluate("F(N) == 8 && N", "#define N 4\n#define F(x) (x * 2)\n"), "yes");
    EXPECT_EQ(evaluate("EMPTY 1", "#define EMPTY\n"), "yes");
    EXPECT_EQ(evaluate("D", "#define D defined(D)\n"), "yes");  // `defined` from an expansion still works
}

TEST(PreprocessorConditionals, Arithmetic) {
    const char* trueExpressions[] = {
        "1 + 2 * 3 == 7", "(1 + 2) * 3 == 9", "10 / 3 == 3", "-7 / 2 == -3", "-7 % 2 == -1", "1 << 4 == 16",
        "-16 >> 2 == -4", "~0 == -1", "!0", "0 || 2", "!(1 && 0)", "1 ? 2 : 0", "!(0 ? 1 : 0)", "(0, 1)",
        "0x10 == 16", "0XfF == 255", "010 == 8", "0 == 0u", "'a' == 97", "'\\n' == 10", "'\\x41' == 65",
        "'\\101' == 65", "'\\\\' == 92", "'ab' == 24930", "-1 < 0", "!(-1 < 0u)", "0xFFFFFFFFFFFFFFFF == -1",
        "18446744073709551615u > 0", "1u - 2 > 0", "9223372036854775808 > 0", "UNDEFINED == 0", "true",
        "!false", "!(3 > 2 > 1)", "(5 & 3) == 1", "5 ^ 1 == 4", "(6 | 1) == 7", "1 ? 2 : 1 / 0",
        "!(0 && 1 / 0)", "1 || 1 / 0", "0 ? 1 / 0 : 1", "1 <= 1 && 1 >= 1 && 2 > 1 && 1 != 2", "10L == 10",
        "3ull * 2 == 6", "+3 == 3", "-(-3) == 3", "1 << 64 == 0", "-1 >> 70 == -1", "8 >> -1 == 16",
        "(1 ? -1 : 0u) > 0", "0x7FFFFFFFFFFFFFFF + 0 > 0",
    };
    for (const char* e : trueExpressions) EXPECT_EQ(evaluate(e), "yes") << e;
    const char* falseExpressions[] = {"0", "1 - 1", "UNDEFINED", "false", "0 && 1", "0u", "'\\0'"};
    for (const char* e : falseExpressions) EXPECT_EQ(evaluate(e), "no") << e;
}

TEST(PreprocessorConditionals, SkippedGroupsAreOnlyScannedForConditionals) {
    auto r = preprocessText(
        "#if 0\n"
        "#if garbage (((\n#error not reported\n#elif\n#else\n#foo\n#endif\n"
        "it's prose, with an unterminated quote\n"
        "#define SKIPPED 1\n#include \"nowhere.slang\"\n#line x\n"
        "#endif\n"
        "SKIPPED after\n");
    EXPECT_EQ(r->text(), "SKIPPED after");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorConditionals, LaterElifIsNotEvaluatedAfterATakenGroup) {
    auto r = preprocessText("#if 1\na\n#elif 1 / 0\nb\n#elif (\nc\n#endif\n#if 0\n#elif 1\nd\n#elif 1/0\n#endif\n");
    EXPECT_EQ(r->text(), "a d");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorConditionals, UnterminatedIsReportedAtItsIf) {
    auto r = preprocessText("#if 1\nx\n  #  ifdef Y\n");
    EXPECT_EQ(r->text(), "x");
    EXPECT_EQ(r->messages(),
              "t.slang:1:1: error E0123: #if without #endif\n"
              "    #if 1\n"
              "    ^~~\n"
              "t.slang:3:3: error E0123: #ifdef without #endif\n"
              "      #  ifdef Y\n"
              "      ^~~~~~~~\n");
}

TEST(PreprocessorConditionals, UnmatchedElseElifEndif) {
    auto r = preprocessText("a\n#endif\n#else\nb\n#elif 1\nc\n");
    EXPECT_EQ(r->text(), "a b c");
    ASSERT_EQ(r->codes(), std::vector<DiagCode>(3, DiagCode::UnmatchedConditional)) << r->messages();
    EXPECT_EQ(r->message(0), "#endif without #if");
    EXPECT_EQ(r->message(1), "#else without #if");
    EXPECT_EQ(r->message(2), "#elif without #if");
    EXPECT_EQ(r->where(r->diagnostics.diagnostics()[1].span.begin), "t.slang:3:1");
}

TEST(PreprocessorConditionals, ElseAfterElse) {
    auto r = preprocessText("#if 1\na\n#else\nb\n#else\nc\n#endif\n#if 0\n#else\nd\n#elif 1\ne\n#endif\n");
    EXPECT_EQ(r->text(), "a d");
    ASSERT_EQ(r->codes(), std::vector<DiagCode>(2, DiagCode::ConditionalAfterElse)) << r->messages();
    EXPECT_EQ(r->message(0), "#else after #else");
    EXPECT_EQ(r->message(1), "#elif after #else");
    const Diagnostic& d = r->diagnostics.diagnostics()[0];
    EXPECT_EQ(r->where(d.span.begin), "t.slang:5:1");
    ASSERT_EQ(d.notes.size(), 1u);
    EXPECT_EQ(r->where(d.notes[0].span.begin), "t.slang:3:1");
}

TEST(PreprocessorConditionals, ExpressionErrors) {
    struct Case {
        const char* expression;
        const char* message;
        const char* where;
    };
    const Case cases[] = {
        {"", "#if has no expression", "t.slang:1:2"},
        {"1 +", "expected an expression at the end of #if", "t.slang:1:8"},
        {"(1", "expected ')' in #if, found end of line", "t.slang:1:7"},
        {"1 2", "expected an operator before '2' in #if", "t.slang:1:7"},
        {"1.0", "floating-point literal '1.0' in #if; only integers are allowed", "t.slang:1:5"},
        {"\"s\"", "string literal in #if", "t.slang:1:5"},
        {"defined", "expected a macro name after 'defined', found end of line", "t.slang:1:12"},
        {"defined(X", "expected ')' after 'defined(X' in #if, found end of line", "t.slang:1:14"},
        {"defined 1", "expected a macro name after 'defined', found '1'", "t.slang:1:13"},
        {"09", "invalid digit '9' in octal literal '09'", "t.slang:1:5"},
        {"99999999999999999999", "integer literal '99999999999999999999' is too large for 64 bits", "t.slang:1:5"},
        {"1uu", "invalid integer literal '1uu' in #if", "t.slang:1:5"},
        {"1 ? 2", "expected ':' in #if, found end of line", "t.slang:1:10"},
        {"= 1", "expected an expression in #if, found '='", "t.slang:1:5"},
        {"1 = 1", "expected an operator before '=' in #if", "t.slang:1:7"},
        {"''", "empty character literal in #if", "t.slang:1:5"},
    };
    for (const Case& c : cases) {
        auto r = preprocessText(std::string("#if ") + c.expression + "\nyes\n#else\nno\n#endif\n");
        EXPECT_EQ(r->text(), "no") << c.expression;  // an expression with an error is false
        ASSERT_EQ(r->codes(), std::vector<DiagCode>{DiagCode::InvalidIfExpression}) << c.expression << r->messages();
        EXPECT_EQ(r->message(0), c.message) << c.expression;
        EXPECT_EQ(r->where(r->diagnostics.diagnostics()[0].span.begin), c.where) << c.expression;
    }
    auto elif = preprocessText("#if 0\n#elif\n#endif\n");
    EXPECT_EQ(elif->message(0), "#elif has no expression");
}

TEST(PreprocessorConditionals, DivisionByZero) {
    auto r = preprocessText("#if 1 / 0\na\n#elif 2 % (1 - 1)\nb\n#else\nc\n#endif\n");
    EXPECT_EQ(r->text(), "c");
    ASSERT_EQ(r->codes(), std::vector<DiagCode>(2, DiagCode::IfDivisionByZero)) << r->messages();
    EXPECT_EQ(r->message(0), "division by zero in #if");
    EXPECT_EQ(r->message(1), "remainder by zero in #elif");
    EXPECT_EQ(r->where(r->diagnostics.diagnostics()[0].span.begin), "t.slang:1:7");
}

TEST(PreprocessorConditionals, SignedOverflowWarnsAndWraps) {
    auto r = preprocessText("#if 9223372036854775807 + 1 < 0\nwraps\n#endif\n");
    EXPECT_EQ(r->text(), "wraps");
    ASSERT_EQ(r->codes(), std::vector<DiagCode>{DiagCode::IfIntegerOverflow});
    EXPECT_EQ(r->message(0), "integer overflow in #if expression");
    EXPECT_EQ(r->where(r->diagnostics.diagnostics()[0].span.begin), "t.slang:1:25");
    EXPECT_FALSE(r->diagnostics.hasErrors());
    for (const char* e : {"-9223372036854775807 - 2", "4611686018427387904 * 2", "-(-9223372036854775807 - 1)",
                          "(-9223372036854775807 - 1) / -1"}) {
        auto o = preprocessText(std::string("#if ") + e + "\n#endif\n");
        EXPECT_EQ(o->codes(), std::vector<DiagCode>{DiagCode::IfIntegerOverflow}) << e;
    }
    auto unevaluated = preprocessText("#if 0 && 9223372036854775807 + 1\n#endif\n#if 18446744073709551615u + 1\n#endif\n");
    EXPECT_EQ(unevaluated->messages(), "");
}

TEST(PreprocessorConditionals, IfdefDiagnostics) {
    auto r = preprocessText("#ifdef\n#endif\n#ifndef 1\n#endif\n#ifdef A B\n#endif\n#if 1\n#endif junk\n");
    ASSERT_EQ(r->codes(), (std::vector<DiagCode>{DiagCode::InvalidMacroName, DiagCode::InvalidMacroName,
                                                 DiagCode::ExtraDirectiveTokens, DiagCode::ExtraDirectiveTokens}))
        << r->messages();
    EXPECT_EQ(r->message(0), "macro name missing after #ifdef");
    EXPECT_EQ(r->message(1), "macro name must be an identifier, found '1'");
    EXPECT_EQ(r->message(2), "extra tokens at the end of #ifdef are ignored");
    EXPECT_EQ(r->where(r->diagnostics.diagnostics()[2].span.begin), "t.slang:5:10");
    EXPECT_EQ(r->message(3), "extra tokens at the end of #endif are ignored");
}

TEST(PreprocessorConditionals, LexerErrorsOnlyOutsideSkippedGroups) {
    auto skipped = preprocessText("#if 0\nit's 1x\n#endif\n");
    EXPECT_EQ(skipped->messages(), "");
    auto active = preprocessText("#if 1\nit's\n#endif\n");
    EXPECT_EQ(active->codes(), std::vector<DiagCode>{DiagCode::UnterminatedString});
    // The first line of a skipped group is read while the #if line ends: its errors are dropped too.
    auto first = preprocessText("#if 0\n'\n#else\n'\n#endif\n");
    EXPECT_EQ(first->codes(), std::vector<DiagCode>{DiagCode::UnterminatedString});
    EXPECT_EQ(first->where(first->diagnostics.diagnostics()[0].span.begin), "t.slang:4:1");
    // An unterminated comment ends the file even in a skipped group.
    auto comment = preprocessText("#if 0\n/* open\n#endif\n");
    EXPECT_EQ(comment->codes(), (std::vector<DiagCode>{DiagCode::UnterminatedComment, DiagCode::UnterminatedConditional}));
}

}  // namespace
}  // namespace facet::compiler::testing
