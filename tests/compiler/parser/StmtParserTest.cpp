// Statements: every kind, attributes before statements, and the declaration-or-expression decision.
#include <gtest/gtest.h>

#include "ParserTestUtil.h"

namespace facet::compiler::test {
namespace {

using namespace ast;

/// The statements of `void f() { body }`.
struct Body {
    Parsed parsed;
    ArenaSpan<Stmt*> stmts;
    explicit Body(const std::string& body) : parsed("void f() {\n" + body + "\n}") {
        if (auto* f = parsed.member<FuncDecl>(0); f && f->body) stmts = f->body->stmts;
    }
    bool clean() const { return parsed.diagnostics.diagnostics().empty(); }
    /// The statement kinds, one word each.
    std::string kinds() const {
        std::string out;
        for (const Stmt* s : stmts) out += std::string(nodeKindName(s->kind)) + " ";
        return out;
    }
};

TEST(StmtParser, EveryStatementKind) {
    Body b(R"(
{ }
x = 1;
int y = 2;
if (x) y = 3; else y = 4;
for (int i = 0; i < 4; i++) {}
while (x) break;
do { continue; } while (x);
switch (x) { default: break; }
return;
discard;
;
)");
    ASSERT_TRUE(b.clean()) << b.parsed.diags();
    EXPECT_EQ(b.kinds(),
              "BlockStmt ExprStmt DeclStmt IfStmt ForStmt WhileStmt DoWhileStmt SwitchStmt ReturnStmt DiscardStmt "
              "EmptyStmt ");
}

TEST(StmtParser, LocalDeclarationsWithSeveralDeclaratorsArraysAndInitialisers) {
    Body b("float a = 1, b[2] = {1, 2}, c;\nconst uint n = 4;\nstatic float3 grid[2][3];\nstruct L { int m; };");
    ASSERT_TRUE(b.clean()) << b.parsed.diags();
    auto* first = b.stmts[0]->as<DeclStmt>();
    ASSERT_EQ(first->decls.size(), 3u);
    EXPECT_EQ(sexpr(first->decls[1]->as<VarDecl>()->typeExpr), "(array float 2)");
    EXPECT_EQ(sexpr(first->decls[1]->as<VarDecl>()->init), "{init 1 2}");
    EXPECT_EQ(first->decls[2]->as<VarDecl>()->init, nullptr);
    EXPECT_TRUE(b.stmts[1]->as<DeclStmt>()->decls[0]->modifiers.has(ModifierKind::Const));
    // C order: grid is an array of 2 arrays of 3.
    EXPECT_EQ(sexpr(b.stmts[2]->as<DeclStmt>()->decls[0]->as<VarDecl>()->typeExpr), "(array (array float3 3) 2)");
    EXPECT_TRUE(b.stmts[3]->as<DeclStmt>()->decls[0]->is<StructDecl>());
}

TEST(StmtParser, TypeFollowedByANameIsADeclarationOtherwiseAnExpression) {
    Body b(R"(
T x;
A<B> c;
a < b;
M.Pattern p = m.evalPattern(g);
a.b = c;
ns::T q;
ns::f(1);
float3 v[2];
v[1] = 0;
float3(1, 2, 3);
This t;
f(x);
x++;
T[4] arr;
a < b > c;
)");
    ASSERT_TRUE(b.clean()) << b.parsed.diags();
    EXPECT_EQ(b.kinds(),
              "DeclStmt DeclStmt ExprStmt DeclStmt ExprStmt DeclStmt ExprStmt DeclStmt ExprStmt ExprStmt DeclStmt "
              "ExprStmt ExprStmt DeclStmt DeclStmt ");
    EXPECT_EQ(sexpr(b.stmts[1]->as<DeclStmt>()->decls[0]->as<VarDecl>()->typeExpr), "(generic A B)");
    EXPECT_EQ(sexpr(b.stmts[2]->as<ExprStmt>()->expr), "(< a b)");
    EXPECT_EQ(sexpr(b.stmts[3]->as<DeclStmt>()->decls[0]->as<VarDecl>()->typeExpr), "(. M Pattern)");
    EXPECT_EQ(sexpr(b.stmts[13]->as<DeclStmt>()->decls[0]->as<VarDecl>()->typeExpr), "(array T 4)");
    // `a < b > c;` reads as a declaration of c, as in Slang and C#.
    EXPECT_EQ(sexpr(b.stmts[14]->as<DeclStmt>()->decls[0]->as<VarDecl>()->typeExpr), "(generic a b)");
}

TEST(StmtParser, AttributesBeforeStatements) {
    Body b("[unroll] for (;;) {}\n[loop] while (x) {}\n[branch] if (x) {}\n[unroll(4)] [fastopt] do {} while (x);");
    ASSERT_TRUE(b.clean()) << b.parsed.diags();
    ASSERT_EQ(b.stmts.size(), 4u);
    EXPECT_EQ(b.stmts[0]->attributes[0]->name.text(), "unroll");
    EXPECT_EQ(b.stmts[1]->attributes[0]->name.text(), "loop");
    EXPECT_EQ(b.stmts[2]->attributes[0]->name.text(), "branch");
    ASSERT_EQ(b.stmts[3]->attributes.size(), 2u);
    EXPECT_EQ(sexpr(b.stmts[3]->attributes[0]->args[0]), "4");
}

TEST(StmtParser, ForWithEmptyPartsAndExpressionInit) {
    Body b("for (;;) {}\nfor (i = 0, j = 1; ; ++i) x;\nfor (uint k = 0u; k < n;) {}");
    ASSERT_TRUE(b.clean()) << b.parsed.diags();
    auto* empty = b.stmts[0]->as<ForStmt>();
    EXPECT_EQ(empty->init, nullptr);
    EXPECT_EQ(empty->condition, nullptr);
    EXPECT_EQ(empty->step, nullptr);
    auto* expr = b.stmts[1]->as<ForStmt>();
    EXPECT_EQ(sexpr(expr->init->as<ExprStmt>()->expr), "(, (= i 0) (= j 1))");
    EXPECT_EQ(expr->condition, nullptr);
    EXPECT_EQ(sexpr(expr->step), "(++ i)");
    auto* decl = b.stmts[2]->as<ForStmt>();
    EXPECT_TRUE(decl->init->is<DeclStmt>());
    EXPECT_EQ(decl->step, nullptr);
}

TEST(StmtParser, IfElseChainsAndDanglingElse) {
    Body b("if (a) if (b) x; else y;\nif (a) {} else if (b) {} else if (c) {} else {}");
    ASSERT_TRUE(b.clean()) << b.parsed.diags();
    auto* outer = b.stmts[0]->as<IfStmt>();
    EXPECT_EQ(outer->elseStmt, nullptr);  // the else binds to the nearest if
    EXPECT_NE(outer->thenStmt->as<IfStmt>()->elseStmt, nullptr);
    auto* chain = b.stmts[1]->as<IfStmt>();
    int links = 0;
    const Stmt* s = chain;
    while (auto* i = s->as<IfStmt>()) {
        ++links;
        s = i->elseStmt;
    }
    EXPECT_EQ(links, 3);
    EXPECT_TRUE(s->is<BlockStmt>());
}

TEST(StmtParser, LongElseIfChainsDoNotCountAsNesting) {
    std::string text = "if (x == 0) {}";
    for (int i = 1; i < 2000; ++i) text += " else if (x == " + std::to_string(i) + ") {}";
    Body b(text);
    EXPECT_TRUE(b.clean()) << b.parsed.diags().substr(0, 300);
}

TEST(StmtParser, SwitchCasesHoldTheirStatements) {
    Body b("switch (x) { case 0: case 1: a = 1; break; case A::B: { b(); } default: c(); }");
    ASSERT_TRUE(b.clean()) << b.parsed.diags();
    auto* sw = b.stmts[0]->as<SwitchStmt>();
    ASSERT_NE(sw, nullptr);
    ASSERT_EQ(sw->cases.size(), 4u);
    EXPECT_TRUE(sw->cases[0]->body.empty());  // falls through to case 1
    EXPECT_EQ(sexpr(sw->cases[1]->value), "1");
    EXPECT_EQ(sw->cases[1]->body.size(), 2u);
    EXPECT_EQ(sexpr(sw->cases[2]->value), "(:: A B)");
    EXPECT_TRUE(sw->cases[3]->isDefault());
    EXPECT_EQ(sw->cases[3]->body.size(), 1u);
}

TEST(StmtParser, ReturnWithAndWithoutValue) {
    Body b("return;\nreturn a + b;");
    ASSERT_TRUE(b.clean());
    EXPECT_EQ(b.stmts[0]->as<ReturnStmt>()->value, nullptr);
    EXPECT_EQ(sexpr(b.stmts[1]->as<ReturnStmt>()->value), "(+ a b)");
}

TEST(StmtParser, LetVarAndLocalTypedefs) {
    Body b("let a = 1;\nvar c : int = 2;\ntypedef float3 V;\ntypealias W = V;");
    ASSERT_TRUE(b.clean()) << b.parsed.diags();
    EXPECT_EQ(b.kinds(), "DeclStmt DeclStmt DeclStmt DeclStmt ");
    EXPECT_EQ(b.stmts[0]->as<DeclStmt>()->decls[0]->as<VarDecl>()->syntax, VarSyntax::Let);
}

TEST(StmtParser, StatementSpansAndLocations) {
    Body b("    x = 1;");
    auto* s = b.stmts[0];
    EXPECT_EQ(s->line, 2u);
    EXPECT_EQ(s->column, 5u);
    EXPECT_EQ(s->span.length, 6u);  // `x = 1;`
}

}  // namespace
}  // namespace facet::compiler::test
