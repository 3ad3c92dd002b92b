// Slang's convenience syntax (user guide chapter 3): declaration blocks that declare nothing of their own,
// the explicit `f.operator()(x)` call, and pointer syntax reported where it is written.
#include <gtest/gtest.h>

#include "ParserTestUtil.h"

namespace facet::compiler::test {
namespace {

using namespace ast;

TEST(ConvenienceParser, IgnoredBlockIsSkippedWithNestedBraces) {
    Parsed p("__ignored_block { not { a { declaration } } at all ( } int kept;");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    ASSERT_EQ(p.module->members.size(), 1u);
    EXPECT_EQ(p.module->members[0]->name.text(), "kept");
}

TEST(ConvenienceParser, TransparentBlockAndFileDeclMembersJoinTheEnclosingScope) {
    Parsed p(R"(
__transparent_block { int a; struct S { int x; __transparent_block { int y; } }; }
__file_decl { int b() { return 1; } }
int c;
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    ASSERT_EQ(p.module->members.size(), 4u);
    EXPECT_EQ(p.module->members[0]->name.text(), "a");
    auto* s = p.member<StructDecl>(1);
    ASSERT_NE(s, nullptr);
    ASSERT_EQ(s->members.size(), 2u);
    EXPECT_EQ(s->members[1]->name.text(), "y");
    EXPECT_EQ(s->members[1]->parent, s);
    EXPECT_EQ(p.module->members[2]->name.text(), "b");
    EXPECT_EQ(p.module->members[3]->name.text(), "c");
    for (Decl* m : p.module->members) EXPECT_EQ(m->parent, p.module);
}

TEST(ConvenienceParser, BlockWordsStayOrdinaryNamesWithoutABrace) {
    Parsed p("int __file_decl; int f() { return __file_decl; }");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    EXPECT_EQ(p.module->members[0]->name.text(), "__file_decl");
}

TEST(ConvenienceParser, ExplicitOperatorCallIsAMemberNamedByTheOperator) {
    Parsed p("int g(F f) { return f.operator()(1, 2); }");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* g = p.member<FuncDecl>(0);
    ASSERT_NE(g, nullptr);
    auto* ret = g->body->stmts[0]->as<ReturnStmt>();
    ASSERT_NE(ret, nullptr);
    auto* call = ret->value->as<CallExpr>();
    ASSERT_NE(call, nullptr);
    EXPECT_EQ(call->args.size(), 2u);
    auto* member = call->callee->as<MemberExpr>();
    ASSERT_NE(member, nullptr);
    EXPECT_EQ(member->member.text(), "()");
}

TEST(ConvenienceParser, PointerDeclaratorsAndArrowAreLocatedErrorsButProductsAreNot) {
    Parsed ok("int f(int a, int b) { int c = a * b; c = a * b; return a * b; }");
    EXPECT_TRUE(ok.diagnostics.diagnostics().empty()) << ok.diags();
    Parsed p("struct T { int a; }; int f(T* p) { return p->a; }");
    std::string d = p.diags();
    EXPECT_NE(d.find("E0002"), std::string::npos) << d;
    EXPECT_NE(d.find("pointer types"), std::string::npos) << d;
    EXPECT_NE(d.find("'->'"), std::string::npos) << d;
}

}  // namespace
}  // namespace facet::compiler::test
