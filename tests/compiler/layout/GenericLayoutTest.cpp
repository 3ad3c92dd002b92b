// Layouts of specialized generic structs (fields substituted, associated types normalised through
// SemanticChecker::fieldsOf), errors for types that are not concrete, and layouts that do not change when asked
// again.
#include "LayoutTestUtil.h"

namespace facet::compiler::testing {
namespace {

using layout::LayoutRules;
using layout::TypeLayout;

const char* kLights = R"(
interface ILightEnv { float3 illuminate(float3 p); };
struct PointLight : ILightEnv {
    float3 position;
    float3 intensity;
    float3 illuminate(float3 p) { return intensity; }
};
struct LightArray<L : ILightEnv, let N : int> : ILightEnv {
    int count;
    L lights[N];
    float3 illuminate(float3 p) { float3 s = 0; for (int i = 0; i < count; i++) s += lights[i].illuminate(p); return s; }
};
typealias T0 = LightArray<PointLight, 4>;
typealias T1 = LightArray<PointLight, 1>;
)";

TEST(GenericLayout, LightArrayOfPointLights) {
    auto f = checkForLayout(kLights);
    for (const LayoutRules* rules : {&LayoutRules::std140(), &LayoutRules::std430()}) {
        SCOPED_TRACE(rules->name());
        TypeLayout l = f.layout("T0", *rules);
        const TypeLayout* lights = l.findField("lights");
        ASSERT_NE(lights, nullptr);
        EXPECT_EQ(lights->arrayCount, 4u);
        EXPECT_EQ(lights->arrayStride, 32u);  // PointLight: two float3, 16 bytes apart, rounded to 32
        EXPECT_EQ(lights->offset, 16u);       // an array of 16-aligned structs after an int
        const TypeLayout& light = lights->element.at(0);
        EXPECT_EQ(ast::typeName(light.type), "PointLight");
        EXPECT_EQ(offsetOf(light, "intensity"), 16u);
        EXPECT_EQ(l.size, 16u + 4 * 32);
    }
    EXPECT_EQ(f.layout("T1", LayoutRules::std140()).size, 48u);
}

const char* kMaterials = R"(
interface IBxDF { float3 eval(float3 wo); };
interface IMaterial { associatedtype Pattern : IBxDF; Pattern evalPattern(); };
struct Lambertian : IBxDF { float3 albedo; float3 eval(float3 wo) { return albedo; } };
struct Disney : IBxDF {
    float3 baseColor;
    float roughness;
    float metallic;
    float3 eval(float3 wo) { return baseColor * roughness; }
};
struct TexturedLambertian : IMaterial {
    Texture2D albedoMap;
    SamplerState sampler;
    typedef Lambertian Pattern;
    Lambertian evalPattern() { Lambertian l; l.albedo = float3(1, 1, 1); return l; }
};
struct DisneyMaterial : IMaterial {
    float4 tint;
    typedef Disney Pattern;
    Disney evalPattern() { Disney d; d.baseColor = tint.rgb; d.roughness = 0.5; d.metallic = 0; return d; }
};
struct Wrap<B> { float w; B inner; };
struct Stack<M : IMaterial> {
    float weight;
    M material;
    M.Pattern pattern;
    Wrap<M.Pattern> wrapped;
};
typealias S1 = Stack<TexturedLambertian>;
typealias S2 = Stack<DisneyMaterial>;
typealias WL = Wrap<Lambertian>;
typealias L = Lambertian;
)";

TEST(GenericLayout, FieldsOfAGenericStructAreSubstitutedAndNormalised) {
    auto f = checkForLayout(kMaterials);
    std::vector<FieldInfo> fields = f.checked->checker->fieldsOf(f.alias("S1"));
    ASSERT_EQ(fields.size(), 4u);
    EXPECT_EQ(fields[0].name, "weight");
    EXPECT_EQ(ast::typeName(fields[1].type), "TexturedLambertian");
    EXPECT_EQ(fields[2].type, f.alias("L"));   // M.Pattern with M = TexturedLambertian: its typedef
    EXPECT_EQ(fields[3].type, f.alias("WL"));  // inside generic arguments too
    EXPECT_EQ(fields[2].decl->name.text(), "pattern");
    // Not a struct: no fields.
    EXPECT_TRUE(f.checked->checker->fieldsOf(f.checked->checker->types().floatType()).empty());
}

TEST(GenericLayout, AStructWithAnAssociatedTypeField) {
    auto f = checkForLayout(kMaterials);
    TypeLayout s1 = f.layout("S1", LayoutRules::std140());
    EXPECT_EQ(offsetOf(s1, "pattern"), 16u);  // the material holds only resources: no bytes
    EXPECT_EQ(offsetOf(s1, "pattern.albedo"), 16u);
    EXPECT_EQ(offsetOf(s1, "wrapped"), 32u);
    EXPECT_EQ(offsetOf(s1, "wrapped.inner.albedo"), 48u);
    EXPECT_EQ(s1.size, 64u);
    EXPECT_TRUE(s1.hasResources);

    TypeLayout s2 = f.layout("S2", LayoutRules::std140());
    EXPECT_EQ(offsetOf(s2, "material.tint"), 16u);
    EXPECT_EQ(offsetOf(s2, "pattern"), 32u);
    EXPECT_EQ(offsetOf(s2, "pattern.metallic"), 48u);  // Disney: float3 + float fill 16 bytes, then a float
    EXPECT_EQ(s2.findField("pattern")->size, 32u);
    EXPECT_EQ(offsetOf(s2, "wrapped.inner.roughness"), 64u + 16 + 12);
    EXPECT_EQ(s2.size, 64u + 48);
    TypeLayout s2b = f.layout("S2", LayoutRules::std430());
    EXPECT_EQ(offsetOf(s2b, "wrapped.inner"), 64u + 16);  // std430: the struct's alignment is its float3's (16)
}

TEST(GenericLayout, TypesThatAreNotConcreteAreErrors) {
    auto f = checkForLayout(kMaterials + std::string(kLights));
    auto* stack = f.decl<ast::StructDecl>("Stack");
    ASSERT_NE(stack, nullptr);
    ast::Type* generic = stack->checked->type;  // Stack<M>, seen from inside
    Result<TypeLayout> r = f.builder->layoutOf(generic, LayoutRules::std140());
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.message(),
              "field 'material' of 'Stack<M>': type 'M' is not concrete (a generic parameter): its layout "
              "is known once it is specialized");
    auto* lights = f.decl<ast::StructDecl>("LightArray");
    r = f.builder->layoutOf(lights->checked->type, LayoutRules::std140());
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.message().find("field 'lights' of 'LightArray<L,N>': type '"), std::string::npos) << r.message();
    EXPECT_NE(r.message().find("is not concrete (its length is a generic parameter)"), std::string::npos)
        << r.message();
    // The generic parameter itself, an interface, and a block of a generic parameter.
    auto* param = stack->generics->params[0];
    ast::Type* m = param->checked->type;
    EXPECT_FALSE(f.builder->layoutOf(m, LayoutRules::std430()).ok());
    ast::TypeContext& types = f.checked->checker->types();
    Result<layout::BlockBindingLayout> block =
        layout::layoutParameterBlock(types.resource(ast::ResourceKind::ParameterBlock, m), *f.builder);
    ASSERT_FALSE(block.ok());
    EXPECT_EQ(block.message(),
              "ParameterBlock<M>: type 'M' is not concrete (a generic parameter): its layout is known "
              "once it is specialized");
    auto* iface = f.decl<ast::InterfaceDecl>("IMaterial");
    r = f.builder->layoutOf(iface->checked->type, LayoutRules::std140());
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(f.builder->layoutOf(nullptr, LayoutRules::std140()).ok());
    EXPECT_FALSE(f.builder->layoutOf(types.voidType(), LayoutRules::std140()).ok());
}

TEST(GenericLayout, AskingTwiceGivesTheSameLayout) {
    auto f = checkForLayout(kMaterials);
    for (const char* name : {"S1", "S2", "WL"}) {
        std::string first = describe(f.layout(name, LayoutRules::std140()));
        EXPECT_EQ(describe(f.layout(name, LayoutRules::std140())), first);
        EXPECT_EQ(describe(f.block(name)), describe(f.block(name)));
    }
    // A second builder over the same checker agrees as well (nothing is cached that could differ).
    layout::TypeLayoutBuilder other(*f.checked->checker);
    EXPECT_EQ(describe(other.layoutOf(f.alias("S2"), LayoutRules::std430()).value()),
              describe(f.layout("S2", LayoutRules::std430())));
}

}  // namespace
}  // namespace facet::compiler::testing
