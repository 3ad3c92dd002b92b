// Declarations: structs and their members, interfaces, extensions, enums, aliases, constant buffers, globals,
// functions and parameters, attributes, modifiers, semantics, modules and namespaces.
#include <gtest/gtest.h>

#include "ParserTestUtil.h"

namespace facet::compiler::test {
namespace {

using namespace ast;

TEST(DeclParser, StructWithFieldsMethodsStaticsConstructorsAndNestedTypes) {
    Parsed p(R"(
struct S : IFoo, IBar {
    float3 a, b[2];
    static int count;
    static const float kScale = 2.0;
    __init(float v) { a = v; }
    S(int v) { a = v; }
    float3 get() { return a; }
    static S make();
    struct Inner { int y; };
    typedef float3 Vec;
    typealias V2 = vector<float, 2>;
    enum E { A };
};
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* s = p.member<StructDecl>(0);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->name.text(), "S");
    ASSERT_EQ(s->bases.size(), 2u);
    EXPECT_EQ(sexpr(s->bases[1]), "IBar");
    std::vector<NodeKind> kinds;
    for (Decl* m : s->members) kinds.push_back(m->kind);
    EXPECT_EQ(kinds, (std::vector<NodeKind>{NodeKind::VarDecl, NodeKind::VarDecl, NodeKind::VarDecl, NodeKind::VarDecl,
                                            NodeKind::ConstructorDecl, NodeKind::ConstructorDecl, NodeKind::FuncDecl,
                                            NodeKind::FuncDecl, NodeKind::StructDecl, NodeKind::TypeAliasDecl,
                                            NodeKind::TypeAliasDecl, NodeKind::EnumDecl}));
    EXPECT_EQ(sexpr(s->members[1]->as<VarDecl>()->typeExpr), "(array float3 2)");
    EXPECT_TRUE(s->members[2]->modifiers.has(ModifierKind::Static));
    EXPECT_TRUE(s->members[3]->modifiers.has(ModifierKind::Const));
    EXPECT_EQ(s->members[4]->name.text(), "__init");
    EXPECT_EQ(s->members[5]->name.text(), "S");  // the C++-style constructor
    EXPECT_EQ(s->members[7]->as<FuncDecl>()->body, nullptr);
    EXPECT_TRUE(s->members[9]->as<TypeAliasDecl>()->typedefSyntax);
    EXPECT_FALSE(s->members[10]->as<TypeAliasDecl>()->typedefSyntax);
    for (Decl* m : s->members) EXPECT_EQ(m->parent, s);
    EXPECT_EQ(s->parent, p.module);
}

TEST(DeclParser, StructFormsClassForwardDeclarationBitFieldsAndMemberInitialisers) {
    Parsed p("class C { int x = 5; uint flags : 4; } struct F; struct G {}");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* c = p.member<StructDecl>(0);
    EXPECT_TRUE(c->isClass);
    EXPECT_EQ(sexpr(c->members[0]->as<VarDecl>()->init), "5");
    auto* bits = c->members[1]->as<VarDecl>();
    ASSERT_EQ(bits->semantics.size(), 1u);
    EXPECT_EQ(bits->semantics[0]->semanticKind, SemanticKind::BitField);
    EXPECT_EQ(sexpr(bits->semantics[0]->bitWidth), "4");
    EXPECT_FALSE(p.member<StructDecl>(1)->hasBody);
    EXPECT_TRUE(p.member<StructDecl>(2)->hasBody);
}

TEST(DeclParser, InterfacesWithRequirementsAssociatedTypesAndInheritance) {
    Parsed p(R"(
interface IA : IB, IC {
    associatedtype Pattern : IBxDF;
    associatedtype Iterator : IIterator & IComparable;
    float3 eval(float3 wo, float3 wi);
    static This create();
    static const int value;
    __init(int a);
    [mutating] void step();
}
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* i = p.member<InterfaceDecl>(0);
    ASSERT_NE(i, nullptr);
    EXPECT_EQ(i->bases.size(), 2u);
    auto* pattern = i->members[0]->as<AssociatedTypeDecl>();
    ASSERT_NE(pattern, nullptr);
    EXPECT_EQ(sexpr(pattern->bounds[0]), "IBxDF");
    EXPECT_EQ(i->members[1]->as<AssociatedTypeDecl>()->bounds.size(), 2u);
    EXPECT_EQ(i->members[2]->as<FuncDecl>()->body, nullptr);
    auto* create = i->members[3]->as<FuncDecl>();
    EXPECT_TRUE(create->modifiers.has(ModifierKind::Static));
    EXPECT_TRUE(create->returnType->is<ThisTypeExpr>());
    EXPECT_EQ(i->members[4]->as<VarDecl>()->init, nullptr);
    EXPECT_TRUE(i->members[5]->is<ConstructorDecl>());
    auto* step = i->members[6]->as<FuncDecl>();
    ASSERT_EQ(step->attributes.size(), 1u);
    EXPECT_EQ(step->attributes[0]->name.text(), "mutating");
}

TEST(DeclParser, ExtensionsOfTypesAndOfInterfaces) {
    Parsed p(R"(
extension Lambertian : IBxDF { float3 eval(float3 wo, float3 wi) { return albedo; } }
extension IBxDF : IAcceptQuadLight {}
extension MyType { int extra() { return 0; } }
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* e = p.member<ExtensionDecl>(0);
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(sexpr(e->targetType), "Lambertian");
    EXPECT_EQ(sexpr(e->bases[0]), "IBxDF");
    EXPECT_EQ(e->members.size(), 1u);
    auto* onInterface = p.member<ExtensionDecl>(1);
    EXPECT_EQ(sexpr(onInterface->targetType), "IBxDF");
    EXPECT_TRUE(onInterface->members.empty());
    EXPECT_TRUE(p.member<ExtensionDecl>(2)->bases.empty());
}

TEST(DeclParser, EnumsPlainAndScopedWithUnderlyingTypes) {
    Parsed p("enum E { A, B = 3, C, }; enum class F : uint { X = 1 << 2 } enum struct G { Y }");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* e = p.member<EnumDecl>(0);
    ASSERT_EQ(e->members.size(), 3u);
    EXPECT_EQ(e->members[1]->name.text(), "B");
    EXPECT_EQ(sexpr(e->members[1]->as<EnumCaseDecl>()->value), "3");
    EXPECT_EQ(e->members[2]->as<EnumCaseDecl>()->value, nullptr);
    EXPECT_FALSE(e->isClass);
    auto* f = p.member<EnumDecl>(1);
    EXPECT_TRUE(f->isClass);
    EXPECT_EQ(sexpr(f->bases[0]), "uint");
    EXPECT_EQ(sexpr(f->members[0]->as<EnumCaseDecl>()->value), "(<< 1 2)");
    EXPECT_TRUE(p.member<EnumDecl>(2)->isClass);
}

TEST(DeclParser, TypedefAndTypealias) {
    Parsed p(
        "typedef float4 Color; typedef int Arr[4]; typealias Vec3 = vector<float, 3>; typealias P<T> = Pair<T, T>;");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* color = p.member<TypeAliasDecl>(0);
    EXPECT_EQ(color->name.text(), "Color");
    EXPECT_EQ(sexpr(color->aliased), "float4");
    EXPECT_EQ(sexpr(p.member<TypeAliasDecl>(1)->aliased), "(array int 4)");
    EXPECT_EQ(sexpr(p.member<TypeAliasDecl>(2)->aliased), "(generic vector float 3)");
    auto* generic = p.member<TypeAliasDecl>(3);
    ASSERT_NE(generic->generics, nullptr);
    EXPECT_EQ(generic->generics->params.size(), 1u);
    EXPECT_EQ(sexpr(generic->aliased), "(generic Pair T T)");
}

TEST(DeclParser, ConstantBuffersRegistersAndPackOffsets) {
    Parsed p(R"(
cbuffer PerFrame : register(b0) { float4x4 viewProj : packoffset(c0); float time : packoffset(c4.y); };
tbuffer Lookup : register(t1, space2) { float4 table[16]; }
Texture2D<float4> tex : register(ps_5_0, t3, space1);
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* cb = p.member<CBufferDecl>(0);
    ASSERT_NE(cb, nullptr);
    EXPECT_FALSE(cb->isTBuffer);
    ASSERT_EQ(cb->semantics.size(), 1u);
    EXPECT_EQ(cb->semantics[0]->semanticKind, SemanticKind::Register);
    EXPECT_EQ(cb->semantics[0]->name.text(), "b0");
    auto* time = cb->members[1]->as<VarDecl>();
    EXPECT_EQ(time->semantics[0]->semanticKind, SemanticKind::PackOffset);
    EXPECT_EQ(time->semantics[0]->name.text(), "c4");
    EXPECT_EQ(time->semantics[0]->component.text(), "y");
    auto* tb = p.member<CBufferDecl>(1);
    EXPECT_TRUE(tb->isTBuffer);
    EXPECT_EQ(tb->semantics[0]->space.text(), "space2");
    auto* tex = p.member<VarDecl>(2);
    EXPECT_EQ(tex->semantics[0]->profile.text(), "ps_5_0");
    EXPECT_EQ(tex->semantics[0]->name.text(), "t3");
    EXPECT_EQ(tex->semantics[0]->space.text(), "space1");
}

TEST(DeclParser, GlobalsAndParameterBlocks) {
    Parsed p(R"(
static const float PI = 3.14159;
uniform float4 tint;
groupshared float cache[64];
ConstantBuffer<Params> cb;
ParameterBlock<Material<T>> gMaterial;
RWStructuredBuffer<uint> output : register(u0);
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* pi = p.member<VarDecl>(0);
    EXPECT_TRUE(pi->modifiers.has(ModifierKind::Static));
    EXPECT_TRUE(pi->modifiers.has(ModifierKind::Const));
    EXPECT_FALSE(pi->modifiers.has(ModifierKind::Uniform));
    ASSERT_EQ(pi->modifiers.written.size(), 2u);
    EXPECT_EQ(pi->modifiers.written[1].kind, ModifierKind::Const);
    EXPECT_TRUE(pi->modifiers.locationOf(ModifierKind::Const).valid());
    EXPECT_TRUE(p.member<VarDecl>(1)->modifiers.has(ModifierKind::Uniform));
    EXPECT_EQ(sexpr(p.member<VarDecl>(2)->typeExpr), "(array float 64)");
    EXPECT_EQ(sexpr(p.member<VarDecl>(3)->typeExpr), "(generic ConstantBuffer Params)");
    EXPECT_EQ(sexpr(p.member<VarDecl>(4)->typeExpr), "(generic ParameterBlock (generic Material T))");
    EXPECT_EQ(p.member<VarDecl>(5)->semantics[0]->name.text(), "u0");
}

TEST(DeclParser, EveryModifierIsRecognised) {
    std::string text;
    for (unsigned k = 0; k < unsigned(ModifierKind::Count); ++k)
        if (!isParameterOnlyModifier(ModifierKind(k))) text += std::string(modifierSpelling(ModifierKind(k))) + " ";
    Parsed p(text +
             "float x;\nvoid f(point float a, line float b, triangle float c, lineadj float d, "
             "triangleadj float e, vertices float g, indices float h, primitives float i, payload float j);");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* x = p.member<VarDecl>(0);
    ASSERT_NE(x, nullptr);
    for (unsigned k = 0; k < unsigned(ModifierKind::Count); ++k)
        EXPECT_EQ(x->modifiers.has(ModifierKind(k)), !isParameterOnlyModifier(ModifierKind(k))) << k;
    auto* f = p.member<FuncDecl>(1);
    ASSERT_EQ(f->params.size(), 9u);
    EXPECT_TRUE(f->params[0]->modifiers.has(ModifierKind::Point));
    EXPECT_TRUE(f->params[8]->modifiers.has(ModifierKind::Payload));
}

TEST(DeclParser, SoftModifierWordsStayUsableAsNames) {
    Parsed p("void f() { float sample = 1; sample = linear + point; int line; }");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    EXPECT_EQ(p.shape(),
              "FuncDecl f\n"
              "  result: NameExpr void\n"
              "  body: BlockStmt\n"
              "    DeclStmt\n"
              "      VarDecl sample\n"
              "        type: NameExpr float\n"
              "        init: IntLiteralExpr 1\n"
              "    ExprStmt\n"
              "      AssignExpr =\n"
              "        NameExpr sample\n"
              "        BinaryExpr +\n"
              "          NameExpr linear\n"
              "          NameExpr point\n"
              "    DeclStmt\n"
              "      VarDecl line\n"
              "        type: NameExpr int\n");
}

TEST(DeclParser, FunctionsParametersSemanticsAndDefaults) {
    Parsed p(R"(
float4 ps(float4 pos : SV_Position, in float2 uv : TEXCOORD0, out float depth : SV_Depth,
          inout uint state, const int mode = 2, float weights[4]) : SV_Target;
void g(void);
DisneyBRDF evalPattern(SurfaceGeometry) { return brdf; }
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* ps = p.member<FuncDecl>(0);
    ASSERT_NE(ps, nullptr);
    ASSERT_EQ(ps->params.size(), 6u);
    EXPECT_EQ(ps->params[0]->semantics[0]->name.text(), "SV_Position");
    EXPECT_TRUE(ps->params[1]->modifiers.has(ModifierKind::In));
    EXPECT_TRUE(ps->params[2]->modifiers.has(ModifierKind::Out));
    EXPECT_TRUE(ps->params[3]->modifiers.has(ModifierKind::InOut));
    EXPECT_TRUE(ps->params[4]->modifiers.has(ModifierKind::Const));
    EXPECT_EQ(sexpr(ps->params[4]->init), "2");
    EXPECT_EQ(sexpr(ps->params[5]->typeExpr), "(array float 4)");
    ASSERT_EQ(ps->semantics.size(), 1u);
    EXPECT_EQ(ps->semantics[0]->name.text(), "SV_Target");
    EXPECT_EQ(ps->body, nullptr);
    EXPECT_EQ(ps->params[0]->parent, ps);
    EXPECT_TRUE(p.member<FuncDecl>(1)->params.empty());
    auto* unnamed = p.member<FuncDecl>(2);
    ASSERT_EQ(unnamed->params.size(), 1u);
    EXPECT_TRUE(unnamed->params[0]->name.empty());
    EXPECT_NE(unnamed->body, nullptr);
}

TEST(DeclParser, AttributesOnDeclarations) {
    Parsed p(R"(
[shader("compute")]
[numthreads(8, 8, 1)]
void main(uint3 id : SV_DispatchThreadID) {}
[[vk::binding(0, 1)]] Texture2D t;
[vk::push_constant] ConstantBuffer<P> pc;
[ForceInline, noinline] void h() {}
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* main = p.member<FuncDecl>(0);
    ASSERT_EQ(main->attributes.size(), 2u);
    EXPECT_EQ(main->attributes[0]->name.text(), "shader");
    EXPECT_EQ(sexpr(main->attributes[0]->args[0]), "\"compute\"");
    EXPECT_EQ(main->attributes[1]->args.size(), 3u);
    auto* t = p.member<VarDecl>(1);
    EXPECT_EQ(t->attributes[0]->scope.text(), "vk");
    EXPECT_EQ(t->attributes[0]->name.text(), "binding");
    EXPECT_EQ(p.member<VarDecl>(2)->attributes[0]->scope.text(), "vk");
    EXPECT_EQ(p.member<FuncDecl>(3)->attributes.size(), 2u);
}

TEST(DeclParser, OperatorOverloads) {
    Parsed p("S operator+(S a, S b); bool operator<(S a, S b); int operator()(float v); int operator[](int i);");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    const char* names[] = {"+", "<", "()", "[]"};
    for (size_t i = 0; i < 4; ++i) {
        auto* f = p.member<FuncDecl>(i);
        ASSERT_NE(f, nullptr);
        EXPECT_TRUE(f->isOperator);
        EXPECT_EQ(f->name.text(), names[i]);
    }
}

TEST(DeclParser, PropertiesAndSubscripts) {
    Parsed p(R"(
struct S {
    property uint bits { get { return 1; } set(uint v) { } }
    property mode : int { get; [mutating] set; }
    __subscript(int i) -> float { get { return 0; } ref; }
}
interface I { __subscript(uint i) -> float; }
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    auto* s = p.member<StructDecl>(0);
    auto* bits = s->members[0]->as<PropertyDecl>();
    ASSERT_NE(bits, nullptr);
    EXPECT_EQ(sexpr(bits->typeExpr), "uint");
    ASSERT_EQ(bits->accessors.size(), 2u);
    EXPECT_EQ(bits->accessors[0]->accessorKind, AccessorKind::Get);
    EXPECT_NE(bits->accessors[0]->body, nullptr);
    EXPECT_EQ(bits->accessors[1]->accessorKind, AccessorKind::Set);
    EXPECT_EQ(bits->accessors[1]->params[0]->name.text(), "v");
    EXPECT_EQ(bits->accessors[1]->parent, bits);
    auto* mode = s->members[1]->as<PropertyDecl>();
    EXPECT_EQ(mode->name.text(), "mode");
    EXPECT_EQ(sexpr(mode->typeExpr), "int");
    EXPECT_EQ(mode->accessors[0]->body, nullptr);
    EXPECT_EQ(mode->accessors[1]->attributes[0]->name.text(), "mutating");
    auto* subscript = s->members[2]->as<SubscriptDecl>();
    ASSERT_NE(subscript, nullptr);
    EXPECT_EQ(subscript->params.size(), 1u);
    EXPECT_EQ(sexpr(subscript->returnType), "float");
    EXPECT_EQ(subscript->accessors[1]->accessorKind, AccessorKind::Ref);
    EXPECT_TRUE(p.member<InterfaceDecl>(1)->members[0]->as<SubscriptDecl>()->accessors.empty());
}

TEST(DeclParser, LetAndVar) {
    Parsed p("let a = 5; let b : int = 5; var c : float; var d = float3(0);");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    EXPECT_EQ(p.member<VarDecl>(0)->syntax, VarSyntax::Let);
    EXPECT_EQ(p.member<VarDecl>(0)->typeExpr, nullptr);
    EXPECT_EQ(sexpr(p.member<VarDecl>(1)->typeExpr), "int");
    EXPECT_EQ(p.member<VarDecl>(2)->syntax, VarSyntax::Var);
    EXPECT_EQ(p.member<VarDecl>(2)->init, nullptr);
    EXPECT_EQ(sexpr(p.member<VarDecl>(3)->init), "(call float3 0)");
}

TEST(DeclParser, ModulesImportsAndNamespaces) {
    Parsed p(R"(
module scene;
import lights;
import lights.point;
import "materials/lambert.slang";
__import legacy.thing;
__exported import shared;
implementing scene;
__include "scene-part.slang";
using ns.inner;
using namespace a::b;
namespace a.b { int f(); }
namespace c { namespace d { } }
)");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    EXPECT_EQ(p.member<ModuleNameDecl>(0)->path[0].text(), "scene");
    EXPECT_EQ(p.member<ImportDecl>(1)->path.size(), 1u);
    auto* dotted = p.member<ImportDecl>(2);
    ASSERT_EQ(dotted->path.size(), 2u);
    EXPECT_EQ(dotted->path[1].text(), "point");
    EXPECT_EQ(p.member<ImportDecl>(3)->fileName, "materials/lambert.slang");
    EXPECT_TRUE(p.member<ImportDecl>(4)->legacySyntax);
    EXPECT_TRUE(p.member<ImportDecl>(5)->modifiers.has(ModifierKind::Exported));
    EXPECT_NE(p.member<ImplementingDecl>(6), nullptr);
    EXPECT_EQ(p.member<IncludeDecl>(7)->fileName, "scene-part.slang");
    EXPECT_EQ(p.member<UsingDecl>(8)->path.size(), 2u);
    EXPECT_EQ(p.member<UsingDecl>(9)->path[1].text(), "b");
    auto* a = p.member<NamespaceDecl>(10);
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->name.text(), "a");
    auto* b = a->members[0]->as<NamespaceDecl>();
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->name.text(), "b");
    EXPECT_EQ(b->parent, a);
    EXPECT_EQ(b->members[0]->name.text(), "f");
    EXPECT_EQ(b->members[0]->parent, b);
}

TEST(DeclParser, ModuleIsAnOrdinaryNameOutsideAModuleDeclaration) {
    Parsed p("module m = 3; struct S { int module; };");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    EXPECT_EQ(sexpr(p.member<VarDecl>(0)->typeExpr), "module");
    EXPECT_EQ(p.member<StructDecl>(1)->members[0]->name.text(), "module");
}

TEST(DeclParser, NodesKnowTheirLineAndColumn) {
    Parsed p("\n\n   struct S {\n\tint x;\n};");
    auto* s = p.member<StructDecl>(0);
    EXPECT_EQ(s->line, 3u);
    EXPECT_EQ(s->column, 4u);
    EXPECT_EQ(s->members[0]->line, 4u);
    EXPECT_EQ(s->members[0]->column, 2u);
    EXPECT_EQ(s->name.loc, p.sources.locationOf(0, 12));
    EXPECT_EQ(s->checked, nullptr);
}

TEST(DeclParser, TokenVectorsWithoutEndOfFileOrWithInvalidTokensAreAccepted) {
    SourceManager sources;
    DiagnosticSink diagnostics;
    AstContext context;
    std::vector<Token> none;
    EXPECT_TRUE(Parser(none, sources, diagnostics, context).parseModule()->members.empty());
    FileId file = sources.addFile("t.slang", "int $ x;");
    std::vector<Token> tokens = Lexer(sources, file, diagnostics).lexAll();
    ASSERT_EQ(tokens[1].kind, TokenKind::Invalid);
    tokens.pop_back();  // no EndOfFile either
    ModuleDecl* module = Parser(tokens, sources, diagnostics, context).parseModule();
    ASSERT_EQ(module->members.size(), 1u);
    EXPECT_EQ(module->members[0]->name.text(), "x");
    ASSERT_EQ(diagnostics.diagnostics().size(), 1u);  // the lexer's, for '$'
    EXPECT_EQ(diagnostics.diagnostics()[0].code, DiagCode::InvalidCharacter);
}

TEST(DeclParser, EmptyInputIsAnEmptyModule) {
    Parsed p("");
    ASSERT_NE(p.module, nullptr);
    EXPECT_TRUE(p.module->members.empty());
    EXPECT_TRUE(p.diagnostics.diagnostics().empty());
    Parsed q(";;; // nothing\n");
    EXPECT_TRUE(q.module->members.empty());
    EXPECT_TRUE(q.diagnostics.diagnostics().empty());
}

}  // namespace
}  // namespace facet::compiler::test
