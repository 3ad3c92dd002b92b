// Program layouts: the example of docs/parameter-blocks.md number by number, loose parameters as the implicit
// first block, entry-point blocks after the globals, nested sub-blocks last.
#include "LayoutTestUtil.h"

namespace facet::compiler::testing {
namespace {

using layout::GlBindingClass;
using layout::ProgramBindingLayout;
using layout::ProgramBlock;

Result<ProgramBindingLayout> programOf(LayoutFixture& f, const layout::TextureSamplerUses& uses,
                                       const std::vector<layout::ShaderParameter>& entry = {}) {
    return layout::layoutProgram(layout::globalParameters(*f.checked->module), entry, *f.builder, uses);
}

// The texture unit a slot's element (with a sampler slot or none) occupies in the whole program.
uint32_t programUnit(const ProgramBlock& b, const char* texture, const char* sampler) {
    uint32_t tex = 0, samp = layout::CombinedPair::kNoSampler;
    EXPECT_NE(b.layout.findSlot(texture, &tex), nullptr) << texture;
    if (sampler) {
        EXPECT_NE(b.layout.findSlot(sampler, &samp), nullptr) << sampler;
    }
    for (const layout::CombinedPair& p : b.layout.combinedPairs)
        if (p.textureSlot == tex && p.samplerSlot == samp) return b.glBaseOf(GlBindingClass::TextureUnit) + p.glUnit;
    ADD_FAILURE() << "no pair " << texture;
    return ~0u;
}

TEST(ProgramBinding, TheParameterBlocksDocExample) {
    auto f = checkForLayout(R"(
struct Frame { float4 scale; Texture2D t; SamplerState s; };
struct Material { float4 tint; Texture2D a; Texture2D b; SamplerState s; StructuredBuffer<float4> colors; };
ParameterBlock<Frame> frame;
ParameterBlock<Material> material;
typealias TFrame = Frame;
typealias TMaterial = Material;
)");
    const ast::Type* frameT = f.alias("TFrame");
    const ast::Type* materialT = f.alias("TMaterial");
    Result<ProgramBindingLayout> r =
        programOf(f, {{frameT, "t", 0, "s", 0}, {materialT, "a", 0, "s", 0}, {materialT, "b", 0, "s", 0}});
    ASSERT_TRUE(r.ok()) << r.message();
    ASSERT_EQ(r->blocks.size(), 2u);
    const ProgramBlock& frame = r->blocks[0];
    const ProgramBlock& material = r->blocks[1];
    EXPECT_EQ(frame.parameterName, "frame");
    EXPECT_EQ(material.parameterName, "material");

    // Frame uniform data: set 0, binding 0 | UBO 0.
    EXPECT_EQ(frame.vkSet, 0u);
    EXPECT_EQ(frame.layout.uniformVkBinding, 0u);
    EXPECT_EQ(frame.layout.uniformSize, 16u);
    EXPECT_EQ(frame.glBaseOf(GlBindingClass::UniformBuffer), 0u);
    // Frame (t, s): set 0, bindings 1, 2 | texture unit 0.
    EXPECT_EQ(frame.layout.findSlot("t")->vkBinding, 1u);
    EXPECT_EQ(frame.layout.findSlot("s")->vkBinding, 2u);
    EXPECT_EQ(programUnit(frame, "t", "s"), 0u);
    // Material uniform data: set 1, binding 0 | UBO 1.
    EXPECT_EQ(material.vkSet, 1u);
    EXPECT_EQ(material.layout.uniformVkBinding, 0u);
    EXPECT_EQ(material.glBaseOf(GlBindingClass::UniformBuffer), 1u);
    // Material a, b, s: set 1, bindings 1, 2, 3 | texture units 1 (a, s) and 2 (b, s).
    EXPECT_EQ(material.layout.findSlot("a")->vkBinding, 1u);
    EXPECT_EQ(material.layout.findSlot("b")->vkBinding, 2u);
    EXPECT_EQ(material.layout.findSlot("s")->vkBinding, 3u);
    EXPECT_EQ(programUnit(material, "a", "s"), 1u);
    EXPECT_EQ(programUnit(material, "b", "s"), 2u);
    EXPECT_EQ(material.layout.combinedPairs.size(), 2u);
    // Material colors: set 1, binding 4 | SSBO 0.
    EXPECT_EQ(material.layout.findSlot("colors")->vkBinding, 4u);
    EXPECT_EQ(material.glBaseOf(GlBindingClass::StorageBuffer) + material.layout.findSlot("colors")->glIndex, 0u);

    EXPECT_EQ(r->glTotal[size_t(GlBindingClass::UniformBuffer)], 2u);
    EXPECT_EQ(r->glTotal[size_t(GlBindingClass::TextureUnit)], 3u);
    EXPECT_EQ(r->glTotal[size_t(GlBindingClass::StorageBuffer)], 1u);
    EXPECT_EQ(r->glTotal[size_t(GlBindingClass::ImageUnit)], 0u);
}

const char* kProgram = R"(
interface IMaterial { float4 shade(float2 uv); };
struct TexturedLambertian : IMaterial {
    Texture2D albedoMap;
    SamplerState sampler;
    float4 shade(float2 uv) { return albedoMap.Sample(sampler, uv); }
};
struct Frame { float4 scale; Texture2D t; SamplerState s; };
uniform float4 gTint;
Texture2D gTex;
SamplerState gSamp;
cbuffer PerFrame { float4x4 viewProj; float time; };
static const float kPi = 3.14159;
float gScale;
ParameterBlock<Frame> frame;
StructuredBuffer<float4> gBuf;
[shader("fragment")]
float4 forwardPass<M : IMaterial>(uniform ParameterBlock<M> material, uniform float4 tint2, float2 uv : TEXCOORD) : SV_Target {
    return material.shade(uv) * gTint * tint2 * gScale + gTex.Sample(gSamp, uv);
}
typealias T = TexturedLambertian;
typealias PB = ParameterBlock<TexturedLambertian>;
)";

TEST(ProgramBinding, LooseParametersFormTheFirstBlock) {
    auto f = checkForLayout(kProgram);
    auto* entry = f.decl<ast::FuncDecl>("forwardPass");
    ASSERT_NE(entry, nullptr);
    ast::GenericArg m;
    m.type = f.alias("T");
    std::vector<layout::ShaderParameter> params =
        layout::entryPointParameters(*entry, *f.checked->checker, {m});
    ASSERT_EQ(params.size(), 2u);  // the varying uv is no parameter
    EXPECT_EQ(ast::typeName(params[0].type), "ParameterBlock<TexturedLambertian>");
    layout::TextureSamplerUses uses = {{nullptr, "gTex", 0, "gSamp", 0}, {f.alias("T"), "albedoMap", 0, "sampler", 0}};
    Result<ProgramBindingLayout> r = programOf(f, uses, params);
    ASSERT_TRUE(r.ok()) << r.message();
    ASSERT_EQ(r->blocks.size(), 3u);
    const ProgramBlock& loose = r->blocks[0];
    EXPECT_TRUE(loose.loose);
    EXPECT_EQ(loose.parameterName, "$Globals");
    EXPECT_EQ(loose.vkSet, 0u);
    // Plain data in declaration order, the entry point's loose uniform after the globals.
    EXPECT_EQ(loose.layout.findField("gTint")->offset, 0u);
    EXPECT_EQ(loose.layout.findField("gScale")->offset, 16u);
    EXPECT_EQ(loose.layout.findField("tint2")->offset, 32u);
    EXPECT_EQ(loose.layout.findField("kPi"), nullptr);  // a constant, not a parameter
    EXPECT_EQ(loose.layout.uniformSize, 48u);
    ASSERT_EQ(loose.layout.slots.size(), 4u);
    EXPECT_EQ(loose.layout.slots[0].name, "gTex");
    EXPECT_EQ(loose.layout.slots[1].name, "gSamp");
    EXPECT_EQ(loose.layout.slots[2].name, "PerFrame");
    EXPECT_EQ(loose.layout.slots[2].kind, layout::SlotKind::UniformBuffer);
    EXPECT_EQ(loose.layout.slots[2].vkBinding, 3u);
    EXPECT_EQ(loose.layout.slots[2].glIndex, 1u);
    EXPECT_EQ(offsetOf(loose.layout.slots[2].resource.element.at(0), "time"), 64u);
    EXPECT_EQ(loose.layout.slots[3].name, "gBuf");
    EXPECT_EQ(loose.layout.slots[3].vkBinding, 4u);
    EXPECT_EQ(programUnit(loose, "gTex", "gSamp"), 0u);

    const ProgramBlock& frame = r->blocks[1];
    EXPECT_EQ(frame.parameterName, "frame");
    EXPECT_EQ(frame.vkSet, 1u);
    EXPECT_EQ(frame.glBaseOf(GlBindingClass::UniformBuffer), 2u);  // after $Globals' data and PerFrame
    EXPECT_EQ(programUnit(frame, "t", nullptr), 1u);               // no use names t: a unit without sampler
    EXPECT_EQ(frame.glBaseOf(GlBindingClass::StorageBuffer), 1u);

    const ProgramBlock& material = r->blocks[2];
    EXPECT_EQ(material.parameterName, "material");
    EXPECT_EQ(material.vkSet, 2u);
    EXPECT_EQ(material.glBaseOf(GlBindingClass::UniformBuffer), 3u);
    EXPECT_EQ(material.layout.glRangeSize(GlBindingClass::UniformBuffer), 0u);  // no plain data
    EXPECT_EQ(programUnit(material, "albedoMap", "sampler"), 2u);
    // The entry point's block is laid out as its type alone is, known before the entry point was specialized.
    layout::BlockBindingLayout alone = f.block("PB", uses);
    EXPECT_EQ(describe(material.layout), describe(alone));
}

TEST(ProgramBinding, NestedSubBlocksComeAfterTheTopLevelBlocks) {
    auto f = checkForLayout(R"(
struct Material { float4 albedo; Texture2D tex; };
struct Scene { float4 ambient; ParameterBlock<Material> material; };
struct Other { float4 x; };
ParameterBlock<Scene> scene;
ParameterBlock<Other> other;
)");
    Result<ProgramBindingLayout> r = programOf(f, {});
    ASSERT_TRUE(r.ok()) << r.message();
    ASSERT_EQ(r->blocks.size(), 3u);
    EXPECT_EQ(r->blocks[0].parameterName, "scene");
    EXPECT_EQ(r->blocks[1].parameterName, "other");
    EXPECT_EQ(r->blocks[2].parameterName, "scene.material");
    EXPECT_EQ(r->blocks[2].parent, 0);
    EXPECT_EQ(r->blocks[2].vkSet, 2u);
    EXPECT_EQ(r->blocks[2].glBaseOf(GlBindingClass::UniformBuffer), 2u);
    EXPECT_EQ(r->blocks[2].glBaseOf(GlBindingClass::TextureUnit), 0u);
    EXPECT_EQ(r->findBlock("scene.material"), &r->blocks[2]);
}

TEST(ProgramBinding, ErrorsNameTheParameter) {
    auto f = checkForLayout(kProgram);
    auto* entry = f.decl<ast::FuncDecl>("forwardPass");
    // Not specialized: the entry point's block of M has no layout.
    std::vector<layout::ShaderParameter> params = layout::entryPointParameters(*entry, *f.checked->checker);
    Result<ProgramBindingLayout> r = programOf(f, {}, params);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.message(),
              "parameter 'material': ParameterBlock<M>: type 'M' is not concrete (a generic parameter): "
              "its layout is known once it is specialized");
}

TEST(ProgramBinding, EntryPointBlockOfAnAssociatedType) {
    auto f = checkForLayout(R"(
interface IBxDF { float3 eval(float3 wo); };
interface IMaterial { associatedtype Pattern : IBxDF; Pattern evalPattern(); };
struct Lambertian : IBxDF { float3 albedo; float3 eval(float3 wo) { return albedo; } };
struct TexturedLambertian : IMaterial {
    Texture2D albedoMap;
    typedef Lambertian Pattern;
    Lambertian evalPattern() { Lambertian l; l.albedo = float3(1, 1, 1); return l; }
};
[shader("fragment")]
float4 main<M : IMaterial>(uniform ParameterBlock<M> material, uniform ParameterBlock<M.Pattern> pattern) : SV_Target {
    return float4(pattern.eval(float3(0, 0, 1)), 1);
}
typealias T = TexturedLambertian;
)");
    ast::GenericArg m;
    m.type = f.alias("T");
    auto params = layout::entryPointParameters(*f.decl<ast::FuncDecl>("main"), *f.checked->checker, {m});
    ASSERT_EQ(params.size(), 2u);
    EXPECT_EQ(ast::typeName(params[1].type), "ParameterBlock<Lambertian>");
    Result<ProgramBindingLayout> r = programOf(f, {}, params);
    ASSERT_TRUE(r.ok()) << r.message();
    ASSERT_EQ(r->blocks.size(), 2u);
    EXPECT_EQ(r->blocks[1].layout.name, "Lambertian");
    EXPECT_EQ(r->blocks[1].layout.uniformSize, 16u);
    EXPECT_EQ(r->blocks[1].glBaseOf(GlBindingClass::UniformBuffer), 0u);  // the material block has no data
    EXPECT_EQ(r->blocks[1].glBaseOf(GlBindingClass::TextureUnit), 1u);    // after albedoMap's unit
}

}  // namespace
}  // namespace facet::compiler::testing
