// Error recovery: one diagnostic per error, resynchronisation so one run reports several, termination on any
// input, and the nesting limit on very deep input.
#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "ParserTestUtil.h"

namespace facet::compiler::test {
namespace {

using namespace ast;

TEST(Recovery, SeveralErrorsInOneRunEachReportedOnce) {
    Parsed p(R"(struct A { float x }
struct B { int a; int b; };
void f() {
    int x = 3 +;
    float y = 4
    return;
}
float g(int a, ) { return a; }
}
struct C { float3 ok; };
)");
    EXPECT_EQ(p.codes(),
              (std::vector<DiagCode>{DiagCode::ExpectedToken, DiagCode::ExpectedExpression, DiagCode::ExpectedToken,
                                     DiagCode::ExpectedType, DiagCode::UnmatchedClosingDelimiter}))
        << p.diags();
    // What could be parsed is there: all five declarations, the last one intact.
    ASSERT_EQ(p.module->members.size(), 5u) << p.ast();
    auto* c = p.member<StructDecl>(4);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->members[0]->name.text(), "ok");
    // The function after the broken statements keeps its later statements.
    auto* f = p.member<FuncDecl>(2);
    ASSERT_NE(f, nullptr);
    EXPECT_TRUE(f->body->stmts.back()->is<ReturnStmt>());
}

TEST(Recovery, ExpectedMessagesNameTheFoundToken) {
    Parsed p("struct S { float3 a\n float3 b; }\nint x = 1 2;\nvoid f() { return } int z = ;");
    EXPECT_EQ(p.diags(),
              "t.slang:2:2: error E0201: expected ';', found identifier 'float3'\n"
              "     float3 b; }\n"
              "     ^~~~~~\n"
              "t.slang:3:11: error E0201: expected ';', found integer literal 2\n"
              "    int x = 1 2;\n"
              "              ^\n"
              "t.slang:4:19: error E0202: expected an expression, found '}'\n"
              "    void f() { return } int z = ;\n"
              "                      ^\n"
              "t.slang:4:29: error E0202: expected an expression, found ';'\n"
              "    void f() { return } int z = ;\n"
              "                                ^\n");
    // The missing ';' did not cost the next field.
    EXPECT_EQ(p.member<StructDecl>(0)->members.size(), 2u);
}

TEST(Recovery, CascadesAfterOneErrorAreNotReported) {
    Parsed p("void f() { int x = (1 + ; int y = 2; }");
    EXPECT_EQ(p.codes(), std::vector<DiagCode>{DiagCode::ExpectedExpression}) << p.diags();
    // Resynchronised at the ';': the next declaration is parsed.
    auto* body = p.member<FuncDecl>(0)->body;
    ASSERT_EQ(body->stmts.size(), 2u);
    EXPECT_EQ(body->stmts[1]->as<DeclStmt>()->decls[0]->name.text(), "y");
}

TEST(Recovery, UnclosedBraceAtTheEndOfTheFileNotesTheOpener) {
    Parsed p("struct S {\n    int x;\n");
    ASSERT_EQ(p.codes(), std::vector<DiagCode>{DiagCode::UnclosedDelimiter}) << p.diags();
    const Diagnostic& d = p.diagnostics.diagnostics()[0];
    ASSERT_EQ(d.notes.size(), 1u);
    EXPECT_EQ(d.notes[0].message, "to match this '{'");
    EXPECT_EQ(p.member<StructDecl>(0)->members.size(), 1u);
}

TEST(Recovery, StrayClosingDelimitersAtModuleScope) {
    Parsed p("} ) ] struct S {};");
    EXPECT_EQ(p.codes(),
              (std::vector<DiagCode>{DiagCode::UnmatchedClosingDelimiter, DiagCode::UnmatchedClosingDelimiter,
                                     DiagCode::UnmatchedClosingDelimiter}));
    EXPECT_NE(p.member<StructDecl>(0), nullptr);
}

TEST(Recovery, GarbageAtModuleScopeResumesAtTheNextDeclaration) {
    Parsed p("return 1;\n42 + 3;\nif (x) {}\nstruct S { int a; };\n");
    EXPECT_EQ(p.codes(), (std::vector<DiagCode>{DiagCode::ExpectedDeclaration, DiagCode::ExpectedDeclaration,
                                                DiagCode::ExpectedDeclaration}))
        << p.diags();
    ASSERT_EQ(p.module->members.size(), 1u);
    EXPECT_EQ(p.module->members[0]->name.text(), "S");
}

TEST(Recovery, ErrorsInsideMembersDoNotLoseTheEnclosingBody) {
    Parsed p("struct S { int a; @@ int b; float3 (c; int d; }\nstruct T {}");
    // '@' is the lexer's (E0101); the parser never sees it.
    EXPECT_EQ(p.codes(),
              (std::vector<DiagCode>{DiagCode::InvalidCharacter, DiagCode::InvalidCharacter, DiagCode::ExpectedName}))
        << p.diags();
    auto* s = p.member<StructDecl>(0);
    ASSERT_NE(s, nullptr);
    ASSERT_EQ(s->members.size(), 3u) << p.ast();
    EXPECT_EQ(s->members[2]->name.text(), "d");
    EXPECT_NE(p.member<StructDecl>(1), nullptr);
}

TEST(Recovery, SpeculationLeavesNoDiagnostics) {
    Parsed p("void f() { a < b; c < d > e; x = f<T; y = g < h && i > j; if (k < l) {} }");
    EXPECT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
}

TEST(Recovery, MisuseDiagnosticsInsideAKeptSpeculationAreReported) {
    Parsed p("void f() { A<99999999999999999999> a; }");
    EXPECT_EQ(p.codes(), std::vector<DiagCode>{DiagCode::IntegerLiteralTooLarge}) << p.diags();
    EXPECT_TRUE(p.member<FuncDecl>(0)->body->stmts[0]->is<DeclStmt>());
}

TEST(Recovery, TheErrorLimitStopsReportingButParsingFinishes) {
    std::string text;
    for (int i = 0; i < 500; ++i) text += "int x" + std::to_string(i) + " = ;\n";
    text += "struct Last {};\n";
    Parsed p(text);
    EXPECT_EQ(p.diagnostics.errorCount(), DiagnosticSink::kMaxErrors);
    EXPECT_EQ(p.diagnostics.diagnostics().back().code, DiagCode::TooManyErrors);
    EXPECT_EQ(p.module->members.back()->name.text(), "Last");
}

// Every prefix of a valid module, cut anywhere (mid-token, mid-construct), parses to an end.
TEST(Recovery, EveryPrefixOfAModuleTerminates) {
    const std::string text = R"(module m;
import a.b;
[shader("compute")] [numthreads(8, 8, 1)]
void main<T : IFoo, let N : int>(uint3 id : SV_DispatchThreadID, ParameterBlock<M<T>> p) where T : IBar {
    float4 c[2] = {float4(1, 2, 3, 4), (float4)0};
    [unroll] for (int i = 0; i < N; ++i) { c[i % 2] += p.get<T>(i) * (a < b ? 1 : 2); }
    switch (id.x) { case 0: break; default: discard; }
    do { x >>= 1; } while (x > 0 && !done);
}
struct S : I { __init(int a) {} float3 f() { return This.g(); } }
extension S : J {} enum class E : uint { A = 1, B }
cbuffer C : register(b0) { float t : packoffset(c0.x); }
)";
    size_t totalErrors = 0;
    for (size_t cut = 0; cut <= text.size(); ++cut) {
        Parsed p(text.substr(0, cut));
        ASSERT_NE(p.module, nullptr);
        totalErrors += p.diagnostics.errorCount();
        EXPECT_LE(p.diagnostics.errorCount(), 8u) << "cut at " << cut << "\n" << p.diags();
    }
    EXPECT_GT(totalErrors, text.size() / 2);  // almost every cut is an error somewhere
    Parsed whole(text);
    EXPECT_TRUE(whole.diagnostics.diagnostics().empty()) << whole.diags();
}

// Random token soup, including every punctuator and keyword: the parser always finishes.
TEST(Recovery, RandomTokenSoupTerminates) {
    const char* words[] = {"struct", "interface", "extension", "enum",   "typedef", "typealias", "cbuffer", "if",
                           "else",   "for",       "while",     "do",     "switch",  "case",      "default", "return",
                           "break",  "import",    "__generic", "__init", "let",     "var",       "where",   "static",
                           "const",  "in",        "out",       "x",      "T",       "float3",    "1",       "2.0f",
                           "\"s\"",  "(",         ")",         "[",      "]",       "{",         "}",       "<",
                           ">",      ">>",        ">>=",       ";",      ",",       ":",         "::",      ".",
                           "=",      "+",         "-",         "*",      "?",       "!",         "~",       "++",
                           "&",      "|",         "#"};
    std::mt19937 random(1234);
    for (int round = 0; round < 300; ++round) {
        std::string text;
        int length = int(random() % 400);
        for (int i = 0; i < length; ++i) text += std::string(words[random() % std::size(words)]) + " ";
        Parsed p(text);
        ASSERT_NE(p.module, nullptr) << text;
    }
}

struct DeepCase {
    const char* name;
    std::string text;
    bool nested = true;  // false: long but flat, no limit to report
};

std::string repeat(const std::string& s, int n) {
    std::string out;
    out.reserve(s.size() * size_t(n));
    for (int i = 0; i < n; ++i) out += s;
    return out;
}

// 100,000 levels of every kind of nesting: one E0206 each, quickly, without overflowing the stack.
TEST(Recovery, NestingDeeperThanTheLimitIsDiagnosedAndFast) {
    const int n = 100000;
    const std::vector<DeepCase> cases = {
        {"parentheses", "int x = " + repeat("(", n) + "1" + repeat(")", n) + ";"},
        {"unary", "int x = " + repeat("-", n) + "1;"},
        {"not", "int x = " + repeat("!~", n) + "1;"},
        {"casts", "int x = " + repeat("(float)", n) + "1;"},
        {"call chains", "int x = " + repeat("(T)", n) + "1;", false},  // ((T)(T))(T)...: calls, not casts
        {"calls", "int x = " + repeat("f(", n) + "1" + repeat(")", n) + ";"},
        {"indexing", "int x = " + repeat("a[", n) + "1" + repeat("]", n) + ";"},
        {"assignments", "void f() { " + repeat("a = ", n) + "1; }"},
        {"conditionals", "int x = " + repeat("a ? b : ", n) + "c;"},
        {"initializer lists", "int x[1] = " + repeat("{", n) + "1" + repeat("}", n) + ";"},
        {"blocks", "void f() " + repeat("{", n) + repeat("}", n)},
        {"ifs", "void f() { " + repeat("if (x) ", n) + "x = 1; }"},
        {"loops", "void f() { " + repeat("while (x) for (;;) ", n / 2) + "x = 1; }"},
        {"structs", repeat("struct A { ", n) + repeat("} ", n)},
        {"namespaces", repeat("namespace a { ", n) + repeat("} ", n)},
        {"generic arguments", "A" + repeat("<A", n) + repeat(">", n) + " x;"},
        {"generic shifts", "A" + repeat("<A", n) + repeat(">>", n / 2) + " x;"},
        {"statement generics", "void f() { A" + repeat("<A", n) + repeat(">", n) + " x; }"},
        {"expression generics", "int x = f" + repeat("<f", n) + repeat(">", n) + "(1);"},
        {"comparisons", "int x = a" + repeat(" < a", n) + ";"},
        {"unclosed parentheses", "int x = " + repeat("(", n) + "1;"},
        {"unclosed blocks", "void f() " + repeat("{", n)},
        {"unclosed generics", "A" + repeat("<A", n) + " x;"},
    };
    for (const DeepCase& c : cases) {
        auto start = std::chrono::steady_clock::now();
        Parsed p(c.text);
        double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        ASSERT_NE(p.module, nullptr) << c.name;
        std::vector<DiagCode> codes = p.codes();
        EXPECT_EQ(std::count(codes.begin(), codes.end(), DiagCode::NestingTooDeep), c.nested ? 1 : 0) << c.name;
        EXPECT_LE(codes.size(), 3u) << c.name;
        // A hang guard, not a speed test (bench/ measures speed): the parse takes milliseconds, quadratic work
        // on this input would take minutes, and sanitizer builds or a loaded machine stay far below the bound.
        EXPECT_LT(seconds, 20.0) << c.name;
    }
}

TEST(Recovery, NestingUpToTheLimitIsFine) {
    Parsed within("int x = " + repeat("(", 200) + "1" + repeat(")", 200) + ";");
    EXPECT_TRUE(within.diagnostics.diagnostics().empty()) << within.diags().substr(0, 200);
    Parsed blocks("void f() " + repeat("{", 200) + repeat("}", 200));
    EXPECT_TRUE(blocks.diagnostics.diagnostics().empty());
    Parsed sums("int x = 1" + repeat(" + 1", 100000) + ";");  // long, but not nested
    EXPECT_TRUE(sums.diagnostics.diagnostics().empty());
}

TEST(Recovery, TheNestingLimitCanBeLowered) {
    Parsed under("int x = ((((1))));", "t.slang", 8);
    EXPECT_TRUE(under.diagnostics.diagnostics().empty()) << under.diags();
    Parsed over("int x = ((((((((((1))))))))));", "t.slang", 8);
    EXPECT_EQ(over.codes(), std::vector<DiagCode>{DiagCode::NestingTooDeep}) << over.diags();
    EXPECT_NE(over.diags().find("limit of 8 levels"), std::string::npos);
}

}  // namespace
}  // namespace facet::compiler::test
