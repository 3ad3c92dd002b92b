// Generics: both parameter syntaxes, type and value parameters, bounds, where clauses, generic extensions,
// aliases and constructors, `This`, and `>>` closing nested argument lists.
#include <gtest/gtest.h>

#include "ParserTestUtil.h"

namespace facet::compiler::test {
namespace {

using namespace ast;

TEST(GenericsParser, ParametersAfterTheNameOfAStructOrFunction) {
    Parsed p(R"(
struct LightArray<L : ILightEnv, let N : int> : ILightEnv { L lights[N]; }
float3 integrateSingleRay<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wi, float3 wo, float3 Li);
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* array = p.member<StructDecl>(0);
    ASSERT_NE(array->generics, nullptr);
    EXPECT_FALSE(array->generics->prefixSyntax);
    ASSERT_EQ(array->generics->params.size(), 2u);
    auto* l = array->generics->params[0]->as<GenericTypeParamDecl>();
    ASSERT_NE(l, nullptr);
    EXPECT_EQ(l->name.text(), "L");
    EXPECT_EQ(sexpr(l->bounds[0]), "ILightEnv");
    EXPECT_EQ(l->parent, array);
    auto* n = array->generics->params[1]->as<GenericValueParamDecl>();
    ASSERT_NE(n, nullptr);
    EXPECT_EQ(sexpr(n->typeExpr), "int");
    EXPECT_EQ(sexpr(array->bases[0]), "ILightEnv");
    EXPECT_EQ(sexpr(array->members[0]->as<VarDecl>()->typeExpr), "(array L N)");
    auto* f = p.member<FuncDecl>(1);
    ASSERT_NE(f->generics, nullptr);
    EXPECT_EQ(f->generics->params[0]->name.text(), "B");
    EXPECT_EQ(f->params.size(), 5u);
}

TEST(GenericsParser, PrefixSyntaxOnEveryGenericDeclaration) {
    Parsed p(R"(
__generic<T : IFoo, let N : int> struct A { T data[N]; }
__generic<T> T identity(T x) { return x; }
__generic<T : IFoo> extension T : IBar {}
__generic<T> typealias Same = T;
__generic<T> interface IBox { T get(); }
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    for (size_t i = 0; i < 5; ++i) {
        const Decl* d = p.module->members[uint32_t(i)];
        const GenericParamList* g = nullptr;
        if (auto* a = d->as<AggregateDecl>()) g = a->generics;
        if (auto* c = d->as<CallableDecl>()) g = c->generics;
        if (auto* t = d->as<TypeAliasDecl>()) g = t->generics;
        ASSERT_NE(g, nullptr) << i;
        EXPECT_TRUE(g->prefixSyntax) << i;
        EXPECT_EQ(g->params[0]->name.text(), "T") << i;
    }
    EXPECT_EQ(p.member<StructDecl>(0)->generics->params.size(), 2u);
}

TEST(GenericsParser, ValueParametersInBothSyntaxesWithDefaults) {
    Parsed p("struct V<bool hasNormal, int K = 4, let M : uint = 2, let Q, T = float> {}");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto params = p.member<StructDecl>(0)->generics->params;
    ASSERT_EQ(params.size(), 5u);
    auto* hasNormal = params[0]->as<GenericValueParamDecl>();
    ASSERT_NE(hasNormal, nullptr);
    EXPECT_EQ(sexpr(hasNormal->typeExpr), "bool");
    EXPECT_EQ(sexpr(params[1]->as<GenericValueParamDecl>()->defaultValue), "4");
    EXPECT_EQ(sexpr(params[2]->as<GenericValueParamDecl>()->defaultValue), "2");
    EXPECT_EQ(params[3]->as<GenericValueParamDecl>()->typeExpr, nullptr);
    EXPECT_EQ(sexpr(params[4]->as<GenericTypeParamDecl>()->defaultType), "float");
}

TEST(GenericsParser, MultipleBoundsAndWhereClauses) {
    Parsed p(R"(
void f<T : IFoo & IBar, U>(T t, U u) where U : IBaz, IQux where T.Assoc : IFoo {}
struct D<T> : IBase where T : IOpaque {}
struct E { void g() where T : IFoo; }
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* f = p.member<FuncDecl>(0);
    auto* t = f->generics->params[0]->as<GenericTypeParamDecl>();
    ASSERT_EQ(t->bounds.size(), 2u);
    EXPECT_EQ(sexpr(t->bounds[1]), "IBar");
    ASSERT_EQ(f->generics->constraints.size(), 3u);
    EXPECT_EQ(sexpr(f->generics->constraints[0]->subject), "U");
    EXPECT_EQ(sexpr(f->generics->constraints[0]->bound), "IBaz");
    EXPECT_EQ(sexpr(f->generics->constraints[1]->subject), "U");
    EXPECT_EQ(sexpr(f->generics->constraints[1]->bound), "IQux");
    EXPECT_EQ(sexpr(f->generics->constraints[2]->subject), "(. T Assoc)");
    EXPECT_EQ(f->generics->constraints[2]->parent, f);
    auto* d = p.member<StructDecl>(1);
    EXPECT_EQ(sexpr(d->bases[0]), "IBase");
    EXPECT_EQ(sexpr(d->generics->constraints[0]->bound), "IOpaque");
    // A where clause without parameters of its own constrains an enclosing generic's.
    auto* g = p.member<StructDecl>(2)->members[0]->as<FuncDecl>();
    ASSERT_NE(g->generics, nullptr);
    EXPECT_TRUE(g->generics->params.empty());
    EXPECT_EQ(g->generics->constraints.size(), 1u);
}

TEST(GenericsParser, GenericExtensionsConstructorsAndMethods) {
    Parsed p(R"(
extension<T : IFoo> Array<T, 4> : IBar {}
struct S { __init<T : IFoo>(T v) {} float3 illuminate<B : IBxDF>(B bxdf) { return 0; } }
interface I { int compute<T : IBar>(T val); }
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* e = p.member<ExtensionDecl>(0);
    ASSERT_NE(e->generics, nullptr);
    EXPECT_EQ(sexpr(e->targetType), "(generic Array T 4)");
    auto* s = p.member<StructDecl>(1);
    EXPECT_EQ(s->members[0]->as<ConstructorDecl>()->generics->params.size(), 1u);
    EXPECT_EQ(s->members[1]->as<FuncDecl>()->generics->params[0]->name.text(), "B");
    EXPECT_NE(p.member<InterfaceDecl>(2)->members[0]->as<FuncDecl>()->generics, nullptr);
}

TEST(GenericsParser, NestedArgumentListsCloseWithShiftTokens) {
    Parsed p(R"(
ParameterBlock<Material<T>> a;
LightPair<CascadedShadowMap<DirectionalLight>, LightArray<PointLight, 16>> b;
A<B<C<D>>> c;
struct S<T = A<int>> {}
void f() { A<B<C>> x; x = g<A<B>>(y); if (a >> b > c) {} }
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    EXPECT_EQ(sexpr(p.member<VarDecl>(0)->typeExpr), "(generic ParameterBlock (generic Material T))");
    EXPECT_EQ(sexpr(p.member<VarDecl>(1)->typeExpr),
              "(generic LightPair (generic CascadedShadowMap DirectionalLight) (generic LightArray PointLight 16))");
    EXPECT_EQ(sexpr(p.member<VarDecl>(2)->typeExpr), "(generic A (generic B (generic C D)))");
    auto* s = p.member<StructDecl>(3);
    EXPECT_EQ(sexpr(s->generics->params[0]->as<GenericTypeParamDecl>()->defaultType), "(generic A int)");
    auto* body = p.member<FuncDecl>(4)->body;
    auto* x = body->stmts[0]->as<DeclStmt>()->decls[0]->as<VarDecl>();
    EXPECT_EQ(sexpr(x->typeExpr), "(generic A (generic B C))");
    EXPECT_EQ(sexpr(body->stmts[1]->as<ExprStmt>()->expr), "(= x (call (generic g (generic A B)) y))");
    EXPECT_EQ(sexpr(body->stmts[2]->as<IfStmt>()->condition), "(> (>> a b) c)");
}

TEST(GenericsParser, ShiftAssignAfterNestedArgumentsIsAnExpression) {
    // `>>=` could close two lists, but what would follow (`=`) cannot follow a generic application, so this
    // is the C reading: `((f < A) < B) >>= y`.
    ParsedExpr p("x = f<A<B>>=y");
    EXPECT_EQ(p.s(), "(= x (>>= (< (< f A) B) y))") << p.diags();
    Parsed q("void f() { A<B<C>>= d; }");
    EXPECT_TRUE(q.diagnostics.diagnostics().empty()) << q.diags();
    auto* stmt = q.member<FuncDecl>(0)->body->stmts[0]->as<ExprStmt>();
    ASSERT_NE(stmt, nullptr);
    EXPECT_EQ(sexpr(stmt->expr), "(>>= (< (< A B) C) d)");
}

TEST(GenericsParser, ThisAsAType) {
    Parsed p("interface IComparable { int comparesTo(This other); This next(); }");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* cmp = p.member<InterfaceDecl>(0)->members[0]->as<FuncDecl>();
    EXPECT_TRUE(cmp->params[0]->typeExpr->is<ThisTypeExpr>());
    EXPECT_TRUE(p.member<InterfaceDecl>(0)->members[1]->as<FuncDecl>()->returnType->is<ThisTypeExpr>());
}

TEST(GenericsParser, GenericEntryPointWithParameterBlocks) {
    Parsed p(R"(
[shader("fragment")]
float3 forwardPass<M : IMaterial, L : ILightEnv>(ParameterBlock<Camera> camera, ParameterBlock<M> material,
                                                ParameterBlock<L> lights, SurfaceGeometry geometry) : SV_Target
{
    M.Pattern bxdf = material.evalPattern(geometry);
    return lights.illuminate(bxdf, geometry, viewDir);
}
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* f = p.member<FuncDecl>(0);
    EXPECT_EQ(f->generics->params.size(), 2u);
    EXPECT_EQ(sexpr(f->params[1]->typeExpr), "(generic ParameterBlock M)");
    auto* local = f->body->stmts[0]->as<DeclStmt>()->decls[0]->as<VarDecl>();
    EXPECT_EQ(sexpr(local->typeExpr), "(. M Pattern)");
    EXPECT_EQ(f->semantics[0]->name.text(), "SV_Target");
}

}  // namespace
}  // namespace facet::compiler::test
