// The other directives (#error, #warning, #line, #pragma, unknown and null directives), what counts as a
// directive, and recovery: one run reports every error and keeps the tokens around them.
#include "PreprocessorTestUtil.h"

namespace facet::compiler::testing {
namespace {

TEST(PreprocessorDirectives, ErrorAndWarning) {
    auto r = preprocessText("a\n  #error this isn't  good\nb\n#warning careful: \"x\"\n#error\nc\n");
    EXPECT_EQ(r->text(), "a b c");
    EXPECT_EQ(r->messages(),
              "t.slang:2:3: error E0127: #error this isn't  good\n"  // "'t  good" is one token
              "      #error this isn't  good\n"
              "      ^~~~~~\n"
              "t.slang:4:1: warning E0128: #warning careful: \"x\"\n"
              "    #warning careful: \"x\"\n"
              "    ^~~~~~~~\n"
              "t.slang:5:1: error E0127: #error\n"
              "    #error\n"
              "    ^~~~~~\n");
    EXPECT_EQ(r->diagnostics.errorCount(), 2u);
}

TEST(PreprocessorDirectives, UnknownDirective) {
    auto r = preprocessText("#foo bar\n# 12 \"x\"\n#if 0\n#foo\n#endif\nx\n");
    EXPECT_EQ(r->text(), "x");
    ASSERT_EQ(r->codes(), std::vector<DiagCode>(2, DiagCode::UnknownDirective));
    EXPECT_EQ(r->message(0), "unknown preprocessor directive '#foo'");
    EXPECT_EQ(r->message(1), "expected a directive name after '#', found '12'");
    EXPECT_EQ(r->where(r->diagnostics.diagnostics()[1].span.begin), "t.slang:2:3");
}

TEST(PreprocessorDirectives, NullDirective) {
    auto r = preprocessText("#\n  #  \n# // comment\nx\n#\n");
    EXPECT_EQ(r->text(), "x");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorDirectives, OnlyAHashAtTheStartOfALineStartsADirective) {
    auto r = preprocessText("a # define X 1\nX\n#define E\nE # undef X\n");
    EXPECT_EQ(r->text(), "a # define X 1 X # undef X");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorDirectives, DirectiveContinuedOverLines) {
    auto r = preprocessText("#define LONG a \\\n  b \\\n  c\nLONG\n# \\\n define D d\nD\n");
    EXPECT_EQ(r->text(), "a b c d");
}

TEST(PreprocessorDirectives, LineIsCheckedAndIgnored) {
    auto r = preprocessText("#line 10 \"foo.slang\"\n__LINE__ __FILE__\n#define N 20\n#line N\n");
    EXPECT_EQ(r->text(), "2 \"t.slang\"");  // ignored: locations stay those of the real file
    EXPECT_EQ(r->messages(), "");
    struct Case {
        const char* source;
        const char* message;
        const char* where;
    };
    const Case cases[] = {
        {"#line\n", "#line expects a line number", "t.slang:1:2"},
        {"#line x\n", "#line expects a decimal line number, found 'x'", "t.slang:1:7"},
        {"#line 0x10\n", "#line expects a decimal line number, found '0x10'", "t.slang:1:7"},
        {"#line 0\n", "line number 0 is out of range (1 to 2147483647)", "t.slang:1:7"},
        {"#line 2147483648\n", "line number 2147483648 is out of range (1 to 2147483647)", "t.slang:1:7"},
        {"#line 5 6\n", "#line expects a file name string after the line number, found '6'", "t.slang:1:9"},
        {"#line 5 \"f\" 7\n", "unexpected '7' at the end of #line", "t.slang:1:13"},
    };
    for (const Case& c : cases) {
        auto bad = preprocessText(c.source);
        ASSERT_EQ(bad->codes(), std::vector<DiagCode>{DiagCode::MalformedLineDirective}) << c.source;
        EXPECT_EQ(bad->message(0), c.message) << c.source;
        EXPECT_EQ(bad->where(bad->diagnostics.diagnostics()[0].span.begin), c.where) << c.source;
    }
}

TEST(PreprocessorDirectives, PragmasAreIgnored) {
    auto r = preprocessText(
        "#pragma warning(disable: 3206)\n#pragma pack_matrix(row_major)\n#pragma\n#pragma message(\"it's\")\nx\n");
    EXPECT_EQ(r->text(), "x");
    EXPECT_EQ(r->messages(), "");
    auto bad = preprocessText("#pragma 1\n#pragma once junk\n");
    ASSERT_EQ(bad->codes(), (std::vector<DiagCode>{DiagCode::MalformedPragma, DiagCode::ExtraDirectiveTokens}));
    EXPECT_EQ(bad->message(0), "expected a pragma name after #pragma, found '1'");
    EXPECT_EQ(bad->message(1), "extra tokens at the end of #pragma once are ignored");
    EXPECT_EQ(bad->where(bad->diagnostics.diagnostics()[1].span.begin), "t.slang:2:14");
    EXPECT_FALSE(bad->diagnostics.hasErrors());
}

TEST(PreprocessorDirectives, ManyErrorsInOneRun) {
    auto r = preprocessText(
        "one\n#bogus\ntwo\n#error stop\nthree\n#endif\nfour\n#define F(a, a)\nfive\n#if 1 +\n#endif\nsix\n"
        "#define G(x) x\nG(1, 2) seven\n");
    EXPECT_EQ(r->text(), "one two three four five six seven");
    EXPECT_EQ(r->codes(), (std::vector<DiagCode>{DiagCode::UnknownDirective, DiagCode::ErrorDirective,
                                                 DiagCode::UnmatchedConditional, DiagCode::MalformedMacroParameters,
                                                 DiagCode::InvalidIfExpression, DiagCode::MacroArgumentCount}));
}

TEST(PreprocessorDirectives, ErrorInsideMacroArgumentsLine) {
    // A directive between a macro's name and its arguments is still a directive.
    auto r = preprocessText("#define F(x) [x]\nF\n#define Y 2\n(Y)\n");
    EXPECT_EQ(r->text(), "[ 2 ]");
}

TEST(PreprocessorDirectives, EmptyFile) {
    auto r = preprocessText("");
    ASSERT_EQ(r->tokens.size(), 1u);
    EXPECT_EQ(r->tokens[0].kind, TokenKind::EndOfFile);
    EXPECT_EQ(r->where(r->tokens[0].loc), "t.slang:1:1");
    ASSERT_EQ(r->filesRead.size(), 1u);
    EXPECT_EQ(r->sources.file(r->filesRead[0]).path, "t.slang");
}

TEST(PreprocessorDirectives, NoPrivateFlagsOnOutput) {
    auto r = preprocessText("#define f(x) x\n#define g f(g)\n#define CAT(a, b) a ## b\ng CAT(x, y) g\n");
    for (const Token& t : r->tokens)
        EXPECT_EQ(t.flags & ~(kAtStartOfLine | kPrecededBySpace | kFromMacroExpansion), 0) << t.text;
}

}  // namespace
}  // namespace facet::compiler::testing
