// Macros: definitions, invocations, # and ##, argument pre-expansion, rescanning and recursion, builtins,
// locations of expanded tokens, and the diagnostics of #define and of invocations.
#include "PreprocessorTestUtil.h"

namespace facet::compiler::testing {
namespace {

TEST(PreprocessorMacros, ObjectLike) {
    auto r = preprocessText("#define A 1 + 2\nx A y\n");
    EXPECT_EQ(r->text(), "x 1 + 2 y");
    EXPECT_EQ(r->messages(), "");
    ASSERT_EQ(r->tokens.back().kind, TokenKind::EndOfFile);
    EXPECT_EQ(r->tokens.size(), 6u);
}

TEST(PreprocessorMacros, EmptyBody) {
    auto r = preprocessText("#define E\na E b E\n");
    EXPECT_EQ(r->text(), "a b");
}

TEST(PreprocessorMacros, FunctionLike) {
    auto r = preprocessText("#define ADD(a, b) ((a) + (b))\nADD(1, 2 * 3)\n");
    EXPECT_EQ(r->text(), "( ( 1 ) + ( 2 * 3 ) )");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorMacros, FunctionLikeNameWithoutParenthesisIsAName) {
    auto r = preprocessText("#define F(x) <x>\nF + F(1) F\n(2)\n");
    EXPECT_EQ(r->text(), "F + < 1 > < 2 >");
}

TEST(PreprocessorMacros, SpaceBeforeParenthesisMakesAnObjectLikeMacro) {
    auto r = preprocessText("#define F (x) x\nF(1)\n");
    EXPECT_EQ(r->text(), "( x ) x ( 1 )");
}

TEST(PreprocessorMacros, ZeroParameters) {
    auto r = preprocessText("#define Z() 7\nZ() Z ( ) Z\n");
    EXPECT_EQ(r->text(), "7 7 Z");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorMacros, EmptyArguments) {
    auto r = preprocessText("#define P(a, b) [a|b]\n#define ONE(a) {a}\nP(,) P(1,) P(,2) ONE() ONE( )\n");
    EXPECT_EQ(r->text(), "[ | ] [ 1 | ] [ | 2 ] { } { }");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorMacros, ParenthesesProtectCommas) {
    auto r = preprocessText("#define F(a) <a>\nF((1, 2)) F(f(x, (y, z)))\n");
    EXPECT_EQ(r->text(), "< ( 1 , 2 ) > < f ( x , ( y , z ) ) >");
}

TEST(PreprocessorMacros, InvocationSpansLines) {
    auto r = preprocessText("#define F(a, b) a b\nF(1,\n  2)\nafter\n");
    EXPECT_EQ(r->text(), "1 2 after");
}

TEST(PreprocessorMacros, Variadic) {
    auto r = preprocessText(
        "#define V(fmt, ...) f(fmt, __VA_ARGS__)\n"
        "#define ALL(...) [__VA_ARGS__]\n"
        "V(a, b, c) V(a) ALL() ALL(1, (2, 3), 4)\n");
    EXPECT_EQ(r->text(), "f ( a , b , c ) f ( a , ) [ ] [ 1 , ( 2 , 3 ) , 4 ]");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorMacros, GnuCommaElision) {
    auto r = preprocessText("#define E(fmt, ...) f(fmt , ## __VA_ARGS__)\nE(a) E(a, b, c)\n");
    EXPECT_EQ(r->text(), "f ( a ) f ( a , b , c )");
}

TEST(PreprocessorMacros, Stringize) {
    auto r = preprocessText("#define S(x) #x\nS(a + b) S(  a   b  ) S() S(\"q\\n\" '\\'') S(a\n  b)\n");
    EXPECT_EQ(r->text(), R"("a + b" "a b" "" "\"q\\n\" '\\''" "a b")");
    for (size_t i = 0; i + 1 < r->tokens.size(); ++i) EXPECT_EQ(r->tokens[i].kind, TokenKind::StringLiteral) << i;
}

TEST(PreprocessorMacros, Paste) {
    auto r = preprocessText(
        "#define CAT(a, b) a ## b\n"
        "CAT(foo, bar) CAT(1, 2) CAT(x, ) CAT(, y) CAT(,) CAT(+, =) CAT(<<, =) CAT(1., 5f) CAT(1, u) CAT(a b, c d)\n");
    EXPECT_EQ(r->text(), "foobar 12 x y += <<= 1.5f 1u a bc d");
    EXPECT_EQ(r->messages(), "");
    EXPECT_EQ(r->tokens[0].kind, TokenKind::Identifier);
    EXPECT_EQ(r->tokens[1].kind, TokenKind::IntegerLiteral);
    EXPECT_EQ(r->tokens[4].kind, TokenKind::PlusEqual);
    EXPECT_EQ(r->tokens[5].kind, TokenKind::LessLessEqual);
    EXPECT_EQ(r->tokens[6].kind, TokenKind::FloatLiteral);
    EXPECT_EQ(r->tokens[7].kind, TokenKind::IntegerLiteral);
}

TEST(PreprocessorMacros, PasteChainsAndObjectLikePaste) {
    auto r = preprocessText("#define T(a, b, c) a ## b ## c\n#define O x ## y\nT(1, 2, 3) T(, , z) T(p, , q) O\n");
    EXPECT_EQ(r->text(), "123 z pq xy");
}

TEST(PreprocessorMacros, PastedNameIsRescanned) {
    auto r = preprocessText("#define CAT(a, b) a##b\n#define foobar 42\nCAT(foo, bar)\n");
    EXPECT_EQ(r->text(), "42");
}

TEST(PreprocessorMacros, ArgumentsNextToPasteOrStringizeAreNotPreExpanded) {
    auto r = preprocessText(
        "#define CAT(a, b) a ## b\n#define XCAT(a, b) CAT(a, b)\n"
        "#define S(x) #x\n#define XS(x) S(x)\n"
        "#define X 1\n#define V 42\n"
        "CAT(X, Y) XCAT(Y, X) S(V) XS(V)\n");
    EXPECT_EQ(r->text(), "XY Y1 \"V\" \"42\"");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorMacros, ArgumentsArePreExpandedAlone) {
    auto r = preprocessText(
        "#define F(x) x\n#define G F(1)\n#define ID(x) x\n#define H ID\n"
        "F(G) F(H)(2) ID(ID)(3)\n");
    // F(H) gives ID, which then takes (2) from the rest of the line. ID(ID) expands its argument alone, where
    // ID has no '(' after it, so it stays ID; rescanned inside ID's own expansion, it is not expanded again.
    EXPECT_EQ(r->text(), "1 2 ID ( 3 )");
}

TEST(PreprocessorMacros, SelfReferenceIsNotExpandedAgain) {
    auto r = preprocessText("#define foo foo + 1\n#define a b\n#define b a\n#define f(x) g(x)\n#define g(x) f(x)\n"
                            "foo | a b | f(1)\n");
    EXPECT_EQ(r->text(), "foo + 1 | a b | f ( 1 )");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorMacros, PaintedNameStaysUnexpanded) {
    // g's own name, read inside g's expansion as f's argument, is never expanded (even when f rescans it
    // after g's context has ended).
    auto r = preprocessText("#define f(x) x\n#define g f(g)\ng\n");
    EXPECT_EQ(r->text(), "g");
    // Here g's context ends while f's arguments are read (the ')' comes from the file), before the argument
    // is expanded: the name read inside g's expansion must still not expand.
    auto open = preprocessText("#define f(x) x\n#define g f(g\ng)\n");
    EXPECT_EQ(open->text(), "g");
    EXPECT_EQ(open->messages(), "");
}

TEST(PreprocessorMacros, StandardExampleThree) {
    // C11 6.10.3.5 EXAMPLE 3.
    auto r = preprocessText(
        "#define x 3\n#define f(a) f(x * (a))\n#undef x\n#define x 2\n#define g f\n#define z z[0]\n"
        "#define h g(~\n#define m(a) a(w)\n#define w 0,1\n#define t(a) a\n#define p() int\n#define q(x) x\n"
        "#define r(x,y) x ## y\n#define str(x) # x\n"
        "f(y+1) + f(f(z)) % t(t(g)(0) + t)(1);\n"
        "g(x+(3,4)-w) | h 5) & m\n(f)^m(m);\n"
        "p() i[q()] = { q(1), r(2,3), r(4,), r(,5), r(,) };\n"
        "char c[2][6] = { str(hello), str() };\n");
    EXPECT_EQ(compact(r->text()),
              compact("f(2 * (y+1)) + f(2 * (f(2 * (z[0])))) % f(2 * (0)) + t(1);"
                      "f(2 * (2+(3,4)-0,1)) | f(2 * (~ 5)) & f(2 * (0,1))^m(0,1);"
                      "int i[] = { 1, 23, 4, 5, };"
                      "char c[2][6] = { \"hello\", \"\" };"));
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorMacros, StandardExamplesFourAndSeven) {
    // C11 6.10.3.5 EXAMPLE 4 (without the line with '@', which is no token here) and EXAMPLE 7.
    auto r = preprocessText(
        "#define str(s) # s\n#define xstr(s) str(s)\n"
        "#define debug(s, t) printf(\"x\" # s \"= %d, x\" # t \"= %s\", \\\n x ## s, x ## t)\n"
        "#define INCFILE(n) vers ## n\n#define glue(a, b) a ## b\n#define xglue(a, b) glue(a, b)\n"
        "#define HIGHLOW \"hello\"\n#define LOW LOW \", world\"\n"
        "debug(1, 2);\n"
        "fputs(str(strncmp(\"abc\\0d\", \"abc\", '\\4') // this goes away\n == 0), s);\n"
        "xstr(INCFILE(2).h)\nglue(HIGH, LOW);\nxglue(HIGH, LOW)\n");
    EXPECT_EQ(r->text(),
              "printf ( \"x\" \"1\" \"= %d, x\" \"2\" \"= %s\" , x1 , x2 ) ; "
              "fputs ( \"strncmp(\\\"abc\\\\0d\\\", \\\"abc\\\", '\\\\4') == 0\" , s ) ; "
              "\"vers2.h\" \"hello\" ; \"hello\" \", world\"");
    auto v = preprocessText(
        "#define debug(...) fprintf(stderr, __VA_ARGS__)\n#define showlist(...) puts(#__VA_ARGS__)\n"
        "#define report(test, ...) ((test)?puts(#test):\\\n printf(__VA_ARGS__))\n"
        "debug(\"Flag\");\ndebug(\"X = %d\\n\", x);\nshowlist(The first, second, and third items.);\n"
        "report(x>y, \"x is %d but y is %d\", x, y);\n");
    EXPECT_EQ(compact(v->text()), compact("fprintf(stderr, \"Flag\" ); fprintf(stderr, \"X = %d\\n\", x );"
                                          "puts( \"The first, second, and third items.\" );"
                                          "((x>y)?puts(\"x>y\"): printf(\"x is %d but y is %d\", x, y));"));
    EXPECT_EQ(r->messages() + v->messages(), "");
}

TEST(PreprocessorMacros, RedefinitionIdenticalIsSilentDifferentWarns) {
    auto r = preprocessText("#define A 1 + 2\n#define A 1 + 2\n#define A 1  +  2\nA\n#define A 3\nA\n");
    EXPECT_EQ(r->text(), "1 + 2 3");
    EXPECT_EQ(r->messages(),
              "t.slang:5:9: warning E0114: macro 'A' redefined with a different body\n"
              "    #define A 3\n"
              "            ^\n"
              "t.slang:3:9: note: the previous definition is here\n"
              "    #define A 1  +  2\n"
              "            ^\n");
    EXPECT_FALSE(r->diagnostics.hasErrors());
    auto spacing = preprocessText("#define B a+b\n#define B a + b\n#define F(x) x\n#define F(y) y\n");
    EXPECT_EQ(spacing->codes(), (std::vector<DiagCode>{DiagCode::MacroRedefined, DiagCode::MacroRedefined}));
}

TEST(PreprocessorMacros, Undef) {
    auto r = preprocessText("#define A 1\nA\n#undef A\nA\n#undef NEVER_DEFINED\n");
    EXPECT_EQ(r->text(), "1 A");
    EXPECT_EQ(r->messages(), "");
}

TEST(PreprocessorMacros, UndefDuringInvocationIsSafe) {
    auto r = preprocessText("#define F(x) [x]\nF(1\n#undef F\n) F(2)\n");
    EXPECT_EQ(r->text(), "[ 1 ] F ( 2 )");
}

TEST(PreprocessorMacros, ExpandedTokensTakeTheExpansionSite) {
    auto r = preprocessText("#define M a b\n#define N M c\nx\n  N\n#define F(p) [p]\nF(\n   y)\n");
    const Token& x = r->token("x");
    EXPECT_EQ(x.flags & kFromMacroExpansion, 0);
    for (std::string_view name : {"a", "b", "c"}) {
        const Token& t = r->token(name);
        EXPECT_EQ(r->where(t.loc), "t.slang:4:3") << name;
        EXPECT_NE(t.flags & kFromMacroExpansion, 0) << name;
    }
    EXPECT_EQ(r->where(r->token("[").loc), "t.slang:6:1");
    const Token& y = r->token("y");
    EXPECT_EQ(r->where(y.loc), "t.slang:7:4");  // an argument keeps where it was written
    EXPECT_NE(y.flags & kFromMacroExpansion, 0);
    EXPECT_TRUE(r->token("a").precededBySpace());
    EXPECT_TRUE(r->token("a").atStartOfLine());
}

TEST(PreprocessorMacros, BuiltinLineFileCounter) {
    auto r = preprocessText("__LINE__\n__LINE__ __FILE__\n#define L __LINE__\n\nL __COUNTER__ __COUNTER__\n", {},
                            "dir/a \"b\".slang");
    EXPECT_EQ(r->text(), R"(1 2 "dir/a \"b\".slang" 5 0 1)");
    EXPECT_EQ(r->tokens[0].kind, TokenKind::IntegerLiteral);
    EXPECT_EQ(r->tokens[2].kind, TokenKind::StringLiteral);
    EXPECT_EQ(r->where(r->tokens[3].loc), "dir/a \"b\".slang:5:1");
}

TEST(PreprocessorMacros, SlangPredefinedMacros) {
    auto r = preprocessText("__SLANG__ __SLANG_COMPILER__ __HLSL_VERSION __HLSL__\n#ifdef __SLANG__\nyes\n#endif\n");
    EXPECT_EQ(r->text(), "1 1 2018 0 yes");
    PreprocessorOptions options;
    options.defines = {{"__SLANG__", "7"}};
    auto overridden = preprocessText("__SLANG__\n", options);
    EXPECT_EQ(overridden->text(), "7");
    EXPECT_EQ(overridden->messages(), "");
}

TEST(PreprocessorMacros, CommandLineDefines) {
    PreprocessorOptions options;
    options.defines = {{"A", "1"}, {"F(x)", "x+1"}, {"E", ""}, {"MULTI", "a\nb"}, {"BACK", "c\\"}, {"Z", "z"}};
    auto r = preprocessText("A F(2) E . MULTI Z\n", options);
    EXPECT_EQ(r->text(), "1 2 + 1 . a b z");  // BACK's backslash did not continue its line into Z's
    EXPECT_EQ(r->codes(), std::vector<DiagCode>{DiagCode::InvalidCharacter});  // a stray '\' in a value
    EXPECT_EQ(r->where(r->token("+").loc), "t.slang:1:3");  // the use, not the command line
    PreprocessorOptions bad;
    bad.defines = {{"+X", "2"}};
    auto b = preprocessText("x\n", bad);
    EXPECT_EQ(b->codes(), (std::vector<DiagCode>{DiagCode::InvalidMacroName}));
    EXPECT_EQ(b->where(b->diagnostics.diagnostics()[0].span.begin), "<command line>:1:9");
}

TEST(PreprocessorMacros, DefinitionErrors) {
    struct Case {
        const char* source;
        DiagCode code;
        const char* message;
        const char* where;
    };
    const Case cases[] = {
        {"#define\n", DiagCode::InvalidMacroName, "macro name missing after #define", "t.slang:1:2"},
        {"#define 1 2\n", DiagCode::InvalidMacroName, "macro name must be an identifier, found '1'", "t.slang:1:9"},
        {"#define defined 1\n", DiagCode::InvalidMacroName, "'defined' cannot be used as a macro name", "t.slang:1:9"},
        {"#undef\n", DiagCode::InvalidMacroName, "macro name missing after #undef", "t.slang:1:2"},
        {"#undef +\n", DiagCode::InvalidMacroName, "macro name must be an identifier, found '+'", "t.slang:1:8"},
        {"#define F(a, a) a\n", DiagCode::MalformedMacroParameters, "duplicate macro parameter 'a'", "t.slang:1:14"},
        {"#define F(a\n", DiagCode::MalformedMacroParameters, "expected ',' or ')' in macro parameters, found end of line",
         "t.slang:1:11"},
        {"#define F(a,\n", DiagCode::MalformedMacroParameters, "missing ')' in the parameter list of macro 'F'",
         "t.slang:1:12"},
        {"#define F(1) x\n", DiagCode::MalformedMacroParameters, "expected a parameter name, found '1'", "t.slang:1:11"},
        {"#define F(..., a) x\n", DiagCode::MalformedMacroParameters, "expected ')' after '...' in macro parameters",
         "t.slang:1:14"},
        {"#define F(__VA_ARGS__) x\n", DiagCode::MalformedMacroParameters,
         "'__VA_ARGS__' cannot be a parameter name; write '...'", "t.slang:1:11"},
        {"#define S(x) # y\n", DiagCode::StringizeNotParameter, "'#' is not followed by a parameter of macro 'S'",
         "t.slang:1:14"},
        {"#define S(x) x #\n", DiagCode::StringizeNotParameter, "'#' is not followed by a parameter of macro 'S'",
         "t.slang:1:16"},
        {"#define P ## x\n", DiagCode::PasteAtMacroEdge, "'##' cannot appear at the start of a macro body", "t.slang:1:11"},
        {"#define P(x) x ##\n", DiagCode::PasteAtMacroEdge, "'##' cannot appear at the end of a macro body",
         "t.slang:1:16"},
        {"#define V(x) __VA_ARGS__\n", DiagCode::VaArgsOutsideVariadic,
         "'__VA_ARGS__' can only appear in the body of a variadic macro", "t.slang:1:14"},
        {"#define __LINE__ 3\n", DiagCode::BuiltinMacroRedefined, "redefining the builtin macro '__LINE__'",
         "t.slang:1:9"},
        {"#undef __FILE__\n", DiagCode::BuiltinMacroRedefined, "undefining the builtin macro '__FILE__'", "t.slang:1:8"},
    };
    for (const Case& c : cases) {
        auto r = preprocessText(c.source);
        ASSERT_EQ(r->codes(), std::vector<DiagCode>{c.code}) << c.source << r->messages();
        EXPECT_EQ(r->message(0), c.message) << c.source;
        EXPECT_EQ(r->where(r->diagnostics.diagnostics()[0].span.begin), c.where) << c.source;
    }
}

TEST(PreprocessorMacros, MalformedDefinitionDefinesNothing) {
    auto r = preprocessText("#define P ## x\n#define S(a) #b\nP S(1)\n");
    EXPECT_EQ(r->text(), "P S ( 1 )");
}

TEST(PreprocessorMacros, BuiltinRedefinitionTakesEffect) {
    auto r = preprocessText("#define __LINE__ 42\n__LINE__\n#undef __FILE__\n__FILE__\n");
    EXPECT_EQ(r->text(), "42 __FILE__");
}

TEST(PreprocessorMacros, InvalidPasteHasANoteAtTheDefinition) {
    auto r = preprocessText("#define CAT(a, b) a ## b\nx CAT(+, -) y\n");
    EXPECT_EQ(r->text(), "x + - y");  // both operands stay
    EXPECT_EQ(r->messages(),
              "t.slang:2:3: error E0118: pasting '+' and '-' does not give a valid token\n"
              "    x CAT(+, -) y\n"
              "      ^~~\n"
              "t.slang:1:9: note: in the expansion of macro 'CAT', defined here\n"
              "    #define CAT(a, b) a ## b\n"
              "            ^~~\n");
    auto more = preprocessText("#define CAT(a, b) a ## b\nCAT(/, /) CAT(1, x.y) CAT(\"a\", \"b\") CAT(., .)\n");
    EXPECT_EQ(more->codes(), (std::vector<DiagCode>(4, DiagCode::InvalidPaste)));
}

TEST(PreprocessorMacros, ArgumentCount) {
    auto r = preprocessText(
        "#define F(a, b) a b\n#define G(a) a\n#define V(a, ...) a\n#define Z() z\n"
        "F(1) F(1, 2, 3) G(1, 2) V() Z(1) after\n");
    EXPECT_EQ(r->text(), "after");  // the faulty invocations are dropped
    ASSERT_EQ(r->codes(), std::vector<DiagCode>(4, DiagCode::MacroArgumentCount)) << r->messages();
    EXPECT_EQ(r->message(0), "macro 'F' takes 2 arguments, but 1 was given");
    EXPECT_EQ(r->message(1), "macro 'F' takes 2 arguments, but 3 were given");
    EXPECT_EQ(r->message(2), "macro 'G' takes 1 argument, but 2 were given");
    EXPECT_EQ(r->message(3), "macro 'Z' takes 0 arguments, but 1 was given");
    EXPECT_EQ(r->where(r->diagnostics.diagnostics()[1].span.begin), "t.slang:5:6");
    ASSERT_EQ(r->diagnostics.diagnostics()[0].notes.size(), 1u);
    EXPECT_EQ(r->where(r->diagnostics.diagnostics()[0].notes[0].span.begin), "t.slang:1:9");
    auto v = preprocessText("#define V(a, b, ...) a\nV(1)\n");
    EXPECT_EQ(v->message(0), "macro 'V' takes at least 2 arguments, but 1 was given");
}

TEST(PreprocessorMacros, UnterminatedInvocation) {
    auto r = preprocessText("#define F(a) a\nx F(1, (2)\n");
    EXPECT_EQ(r->text(), "x");
    ASSERT_EQ(r->codes(), std::vector<DiagCode>{DiagCode::UnterminatedMacroCall});
    EXPECT_EQ(r->message(0), "unterminated argument list invoking macro 'F'");
    EXPECT_EQ(r->where(r->diagnostics.diagnostics()[0].span.begin), "t.slang:2:3");
    // Inside an argument, an invocation cannot take tokens from after the argument.
    auto inner = preprocessText("#define F(a) a\n#define G(a) [a]\nG(F(1) F) G(F) (2)\n");
    EXPECT_EQ(inner->text(), "[ 1 F ] [ F ] ( 2 )");
    auto cut = preprocessText("#define F(a) a\n#define G(a) a)\nG(F(1)\n");
    EXPECT_EQ(cut->codes(), std::vector<DiagCode>{DiagCode::UnterminatedMacroCall});
}

TEST(PreprocessorMacros, TokenTextsOutliveThePreprocessor) {
    auto r = preprocessText("#define CAT(a, b) a ## b\n#define S(x) #x\nCAT(long_, name) S(x y) __LINE__\n");
    // preprocessText destroyed its Preprocessor: these texts must be in the SourceManager.
    EXPECT_EQ(r->text(), "long_name \"x y\" 3");
}

TEST(PreprocessorMacros, HashOutsideDirectivesIsAToken) {
    auto r = preprocessText("#define H # define X 1\nH\nX a # b\n");
    EXPECT_EQ(r->text(), "# define X 1 X a # b");
    EXPECT_EQ(r->messages(), "");
}

}  // namespace
}  // namespace facet::compiler::testing
