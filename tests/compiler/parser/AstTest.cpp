// The AST library: the arena, node casts and families, traversal, and the printer (types, checked forms,
// locations, very deep trees).
#include <gtest/gtest.h>

#include "ParserTestUtil.h"

namespace facet::compiler::ast {
namespace {

/// Stand-ins for the checker's classes (which the AST only points to): enough to fill the slots.
struct FakeType {
    std::string name;
};
struct FakeDeclInfo {
    int id = 0;
};

TEST(Arena, AlignsAndServesLargeRequests) {
    Arena arena(64);
    auto* a = static_cast<char*>(arena.allocate(3, 1));
    auto* b = static_cast<double*>(arena.allocate(sizeof(double), alignof(double)));
    EXPECT_EQ(reinterpret_cast<uintptr_t>(b) % alignof(double), 0u);
    EXPECT_NE(static_cast<void*>(a), static_cast<void*>(b));
    auto* big = static_cast<char*>(arena.allocate(1 << 20, 16));  // larger than any block
    big[0] = 1;
    big[(1 << 20) - 1] = 2;
    auto* after = static_cast<int*>(arena.allocate(sizeof(int), alignof(int)));
    *after = 7;
    EXPECT_EQ(big[(1 << 20) - 1], 2);
    EXPECT_EQ(arena.bytesUsed(), 3u + sizeof(double) + (1u << 20) + sizeof(int));
    for (int i = 0; i < 100000; ++i) *static_cast<int*>(arena.allocate(sizeof(int), alignof(int))) = i;
}

TEST(AstContext, MakesNodesWithTheirKindAndCopiesLists) {
    AstContext context;
    NameExpr* name = context.make<NameExpr>();
    EXPECT_EQ(name->kind, NodeKind::NameExpr);
    EXPECT_EQ(name->type, nullptr);
    EXPECT_TRUE(name->name.empty());
    StructDecl* s = context.make<StructDecl>();
    EXPECT_TRUE(s->hasBody);
    std::vector<Expr*> items{name, name};
    ArenaSpan<Expr*> list = context.copy(items);
    ASSERT_EQ(list.size(), 2u);
    EXPECT_EQ(list[1], name);
    EXPECT_EQ(context.nodeCount(), 2u);
}

TEST(Node, CastsFollowTheFamilies) {
    AstContext context;
    Node* s = context.make<StructDecl>();
    EXPECT_TRUE(s->is<StructDecl>());
    EXPECT_TRUE(s->is<AggregateDecl>());
    EXPECT_TRUE(s->is<ContainerDecl>());
    EXPECT_TRUE(s->is<Decl>());
    EXPECT_FALSE(s->is<Expr>());
    EXPECT_FALSE(s->is<InterfaceDecl>());
    EXPECT_EQ(s->as<Stmt>(), nullptr);
    Node* p = context.make<ParamDecl>();
    EXPECT_TRUE(p->is<VarDeclBase>());
    EXPECT_FALSE(p->is<CallableDecl>());
    EXPECT_TRUE(context.make<ConstructorDecl>()->is<CallableDecl>());
    EXPECT_TRUE(context.make<NamespaceDecl>()->is<ContainerDecl>());
    EXPECT_FALSE(context.make<NamespaceDecl>()->is<AggregateDecl>());
    EXPECT_TRUE(context.make<UsingDecl>()->is<ModuleReferenceDecl>());
    EXPECT_TRUE(context.make<EmptyStmt>()->is<Stmt>());
    EXPECT_TRUE(context.make<ErrorExpr>()->is<Expr>());
    EXPECT_FALSE(context.make<Attribute>()->is<Expr>());
    EXPECT_EQ(nodeKindName(NodeKind::GenericAppExpr), "GenericAppExpr");
}

TEST(Modifiers, SpellingsRoundTrip) {
    for (unsigned k = 0; k < unsigned(ModifierKind::Count); ++k) {
        ModifierKind back;
        ASSERT_TRUE(modifierFromSpelling(modifierSpelling(ModifierKind(k)), back));
        EXPECT_EQ(unsigned(back), k);
    }
    ModifierKind unused;
    EXPECT_FALSE(modifierFromSpelling("float", unused));
    EXPECT_FALSE(modifierFromSpelling("", unused));
}

TEST(AstWalk, ChildrenInSourceOrderWithRoles) {
    compiler::test::Parsed p("float3 f<T : I>(T a = 1) : SV_Target { return a; }");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    std::string roles;
    forEachChildWithRole(*p.module->members[0], [&](std::string_view role, const Node& child) {
        roles += std::string(role.empty() ? "-" : role) + ":" + std::string(nodeKindName(child.kind)) + " ";
    });
    EXPECT_EQ(roles, "result:NameExpr -:GenericParamList -:ParamDecl -:Semantic body:BlockStmt ");
    size_t count = 0;
    walkPreorder(*p.module, [&](const Node&) { ++count; });
    // module, func, result, generics, T, bound, param, param type, default, semantic, block, return, a
    EXPECT_EQ(count, 13u);
}

TEST(AstPrinter, PrintsTypesAndCheckedFormsWhenSet) {
    compiler::test::Parsed p("int x = y;");
    auto* x = p.member<VarDecl>(0);
    FakeType intType{"int"};
    FakeDeclInfo info{42};
    x->init->type = reinterpret_cast<Type*>(&intType);
    x->checked = reinterpret_cast<DeclInfo*>(&info);
    AstPrintOptions options;
    options.showLocations = false;
    EXPECT_EQ(printAst(*x, options), "VarDecl x\n  type: NameExpr int\n  init: NameExpr y : <type>\n");
    options.typePrinter = [](const Type& t) { return reinterpret_cast<const FakeType&>(t).name; };
    options.declInfoPrinter = [](const DeclInfo& d) {
        return "#" + std::to_string(reinterpret_cast<const FakeDeclInfo&>(d).id);
    };
    EXPECT_EQ(printAst(*x, options), "VarDecl x => #42\n  type: NameExpr int\n  init: NameExpr y : int\n");
    EXPECT_EQ(printAst(*x), "VarDecl x <1:1>\n  type: NameExpr int <1:1>\n  init: NameExpr y <1:9> : <type>\n");
}

TEST(AstPrinter, PrintsVeryDeepTreesWithoutRecursion) {
    const size_t n = 100000;
    std::string text = "int x = 1";
    for (size_t i = 0; i < n; ++i) text += "+1";
    compiler::test::Parsed p(text + ";");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty());
    std::string out = printAst(*p.module);
    EXPECT_LT(out.size(), 2 * n * 250);  // linear: deep lines carry their depth as a number
    EXPECT_NE(out.find("\n" + std::string(200, ' ') + "[101] BinaryExpr +"), std::string::npos) << out.substr(0, 9000);
    size_t nodes = 0;
    walkPreorder(*p.module, [&](const Node&) { ++nodes; });
    EXPECT_EQ(nodes, 3 + 2 * n + 1);  // module, var, type, the sums with their right operands, the first 1
}

TEST(AstPrinter, IsDeterministic) {
    const char* text = "struct S<T> : I { static const int n = 1; float3 f(in float a) { return a.xxx; } }";
    compiler::test::Parsed a(text), b(text);
    EXPECT_EQ(a.ast(), b.ast());
    EXPECT_NE(a.ast().find("StructDecl S <1:1>"), std::string::npos);
    EXPECT_NE(a.ast().find("VarDecl n [static const] <1:19>"), std::string::npos);
}

}  // namespace
}  // namespace facet::compiler::ast
