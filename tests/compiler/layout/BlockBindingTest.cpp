// Binding layouts of single blocks: uniform data by path, slots in declaration order with their Vulkan bindings
// and GL indices, GL combined pairs, nested ConstantBuffer and ParameterBlock fields.
#include <algorithm>

#include "LayoutTestUtil.h"

namespace facet::compiler::testing {
namespace {

using layout::BlockBindingLayout;
using layout::CombinedPair;
using layout::GlBindingClass;
using layout::SlotKind;
using layout::TextureSamplerUse;

TEST(BlockBinding, UniformFieldsByPathThroughStructsAndArrays) {
    auto f = checkForLayout(R"(
struct PointLight { float3 position; float3 intensity; };
struct LightArray<L, let N : int> { int count; L lights[N]; };
struct LightEnv { float ambient; LightArray<PointLight, 4> head; };
struct Scene { float4x4 viewProj; LightEnv lights; float weights[2]; };
typealias B = ParameterBlock<Scene>;
)");
    BlockBindingLayout b = f.block("B");
    EXPECT_EQ(b.name, "Scene");
    auto at = [&](std::string_view path) {
        const layout::UniformField* field = b.findField(path);
        EXPECT_NE(field, nullptr) << path;
        return field ? field->offset : ~0u;
    };
    EXPECT_EQ(at("viewProj"), 0u);
    EXPECT_EQ(b.findField("viewProj")->matrixStride, 16u);
    EXPECT_EQ(at("lights"), 64u);
    EXPECT_EQ(at("lights.ambient"), 64u);
    EXPECT_EQ(at("lights.head"), 80u);
    EXPECT_EQ(at("lights.head.count"), 80u);
    EXPECT_EQ(at("lights.head.lights"), 96u);
    EXPECT_EQ(b.findField("lights.head.lights")->arrayStride, 32u);
    EXPECT_EQ(at("lights.head.lights[0].position"), 96u);
    EXPECT_EQ(at("lights.head.lights[3].position"), 96u + 3 * 32);
    EXPECT_EQ(at("lights.head.lights[3].intensity"), 96u + 3 * 32 + 16);
    EXPECT_EQ(at("weights"), 224u);
    EXPECT_EQ(at("weights[1]"), 240u);  // std140: stride 16 for a float array
    EXPECT_EQ(b.findField("weights[1]")->size, 4u);
    EXPECT_EQ(b.uniformSize, 256u);
    EXPECT_TRUE(b.slots.empty());
    EXPECT_EQ(b.glRangeSize(GlBindingClass::UniformBuffer), 1u);
}

const char* kBig = R"(
struct Params { float4 color; float scale; };
struct Particle { float3 pos; float life; };
struct Layer { Texture2D tex; float weight; SamplerState samp; };
struct Big {
    float4 tint;
    ConstantBuffer<Params> params;
    Texture2D maps[3];
    SamplerState linear;
    SamplerComparisonState shadow;
    Layer layers[4];
    StructuredBuffer<Particle> particles;
    RWStructuredBuffer<float4> outColors;
    ByteAddressBuffer raw;
    RWTexture2D<float4> image;
    TextureCube env;
    ConstantBuffer<Params> more;
};
typealias B = ParameterBlock<Big>;
typealias TBig = Big;
typealias TLayer = Layer;
)";

TEST(BlockBinding, SlotsInDeclarationOrderWithTheirBindings) {
    auto f = checkForLayout(kBig);
    BlockBindingLayout b = f.block("B");
    struct Expect {
        const char* name;
        SlotKind kind;
        uint32_t count, vk, gl;
    };
    const Expect expected[] = {
        {"params", SlotKind::UniformBuffer, 1, 1, 1},  // UBO 0 is the block's own data
        {"maps", SlotKind::SampledTexture, 3, 2, 0},
        {"linear", SlotKind::Sampler, 1, 3, 0},
        {"shadow", SlotKind::Sampler, 1, 4, 0},
        {"layers.tex", SlotKind::SampledTexture, 4, 5, 0},  // one slot for the texture of every layer
        {"layers.samp", SlotKind::Sampler, 4, 6, 0},
        {"particles", SlotKind::StorageBuffer, 1, 7, 0},
        {"outColors", SlotKind::StorageBuffer, 1, 8, 1},
        {"raw", SlotKind::StorageBuffer, 1, 9, 2},
        {"image", SlotKind::StorageImage, 1, 10, 0},
        {"env", SlotKind::SampledTexture, 1, 11, 0},
        {"more", SlotKind::UniformBuffer, 1, 12, 2},
    };
    ASSERT_EQ(b.slots.size(), std::size(expected));
    for (size_t i = 0; i < b.slots.size(); ++i) {
        SCOPED_TRACE(expected[i].name);
        EXPECT_EQ(b.slots[i].name, expected[i].name);
        EXPECT_EQ(b.slots[i].kind, expected[i].kind);
        EXPECT_EQ(b.slots[i].count, expected[i].count);
        EXPECT_EQ(b.slots[i].vkBinding, expected[i].vk);
        EXPECT_EQ(b.slots[i].glIndex, expected[i].gl);
    }
    EXPECT_EQ(b.uniformVkBinding, 0u);
    EXPECT_TRUE(b.findSlot("shadow")->comparison);
    EXPECT_FALSE(b.findSlot("linear")->comparison);
    EXPECT_FALSE(b.findSlot("particles")->writable);
    EXPECT_TRUE(b.findSlot("outColors")->writable);
    EXPECT_TRUE(b.findSlot("image")->writable);
    EXPECT_EQ(b.findSlot("image")->textureShape, layout::TextureShape::Texture2D);
    EXPECT_EQ(b.findSlot("env")->textureShape, layout::TextureShape::TextureCube);
    EXPECT_EQ(b.findSlot("maps")->textureShape, layout::TextureShape::Texture2D);
    // Element layouts: std430 for storage buffers, std140 for the nested constant buffer.
    const layout::TypeLayout& particle = b.findSlot("particles")->resource.element.at(0);
    EXPECT_EQ(offsetOf(particle, "life"), 12u);
    EXPECT_EQ(particle.size, 16u);
    const layout::TypeLayout& params = b.findSlot("params")->resource.element.at(0);
    EXPECT_EQ(offsetOf(params, "scale"), 16u);
    EXPECT_EQ(params.size, 32u);
    // Plain data: tint, then each layer's weight (the layers' resources take no bytes).
    EXPECT_EQ(b.findField("layers[2].weight")->offset, 16u + 2 * 16);
    EXPECT_EQ(b.uniformSize, 80u);
    EXPECT_EQ(b.glRangeSize(GlBindingClass::UniformBuffer), 3u);
    EXPECT_EQ(b.glRangeSize(GlBindingClass::StorageBuffer), 3u);
    EXPECT_EQ(b.glRangeSize(GlBindingClass::ImageUnit), 1u);
}

std::vector<TextureSamplerUse> bigUses(LayoutFixture& f) {
    const ast::Type* big = f.alias("TBig");
    const ast::Type* layer = f.alias("TLayer");
    return {
        {big, "maps", 0, "linear", 0}, {big, "maps", 0, "shadow", 0},  // one texture with two samplers: two units
        {big, "maps", 1, "linear", 0}, {big, "maps", 2, "", 0},        // fetched only: a unit without a sampler
        {layer, "tex", 0, "samp", 0},   // a use inside Layer: one pair per element of layers[4]
        {big, "maps", 1, "linear", 0},  // duplicates collapse
    };
}

TEST(BlockBinding, CombinedPairsOrderedByTextureSlot) {
    auto f = checkForLayout(kBig);
    BlockBindingLayout b = f.block("B", bigUses(f));
    const uint32_t maps = 1, linear = 2, shadow = 3, layersTex = 4, layersSamp = 5, env = 10;
    const uint32_t none = CombinedPair::kNoSampler;
    struct Expect {
        uint32_t tex, texElem, samp, sampElem;
    };
    const Expect expected[] = {
        {maps, 0, linear, 0},
        {maps, 0, shadow, 0},
        {maps, 1, linear, 0},
        {maps, 2, none, 0},
        {layersTex, 0, layersSamp, 0},
        {layersTex, 1, layersSamp, 1},
        {layersTex, 2, layersSamp, 2},
        {layersTex, 3, layersSamp, 3},
        {env, 0, none, 0},  // used by nothing: still reachable through a unit of its own
    };
    ASSERT_EQ(b.combinedPairs.size(), std::size(expected));
    for (uint32_t i = 0; i < b.combinedPairs.size(); ++i) {
        SCOPED_TRACE(i);
        const CombinedPair& p = b.combinedPairs[i];
        EXPECT_EQ(p.textureSlot, expected[i].tex);
        EXPECT_EQ(p.textureElement, expected[i].texElem);
        EXPECT_EQ(p.samplerSlot, expected[i].samp);
        EXPECT_EQ(p.samplerElement, expected[i].sampElem);
        EXPECT_EQ(p.glUnit, i);
    }
    EXPECT_EQ(b.glRangeSize(GlBindingClass::TextureUnit), 9u);
    // The units depend on the set of uses, not on the order they were found in.
    std::vector<TextureSamplerUse> reversed = bigUses(f);
    std::reverse(reversed.begin(), reversed.end());
    EXPECT_EQ(describe(f.block("B", reversed)), describe(b));
}

TEST(BlockBinding, UsesThatNameNoSuchSlotAreErrors) {
    auto f = checkForLayout(kBig);
    const ast::Type* big = f.alias("TBig");
    Result<BlockBindingLayout> r =
        layout::layoutParameterBlock(f.alias("B"), *f.builder, {{big, "nope", 0, "linear", 0}});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.message(), "block 'Big': a texture-sampler use names 'nope', which is no texture of the block");
    r = layout::layoutParameterBlock(f.alias("B"), *f.builder, {{big, "maps", 0, "env", 0}});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.message(), "block 'Big': a texture-sampler use names 'env', which is no sampler of the block");
    r = layout::layoutParameterBlock(f.alias("B"), *f.builder, {{big, "maps", 3, "linear", 0}});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.message(), "block 'Big': a texture-sampler use names element 3 of 'maps', which has 3");
}

TEST(BlockBinding, BlockWithoutPlainDataKeepsBindingZeroReserved) {
    auto f =
        checkForLayout("struct OnlyTex { Texture2D t; SamplerState s; };\ntypealias B = ParameterBlock<OnlyTex>;\n");
    BlockBindingLayout b = f.block("B");
    EXPECT_EQ(b.uniformSize, 0u);
    EXPECT_TRUE(b.uniformFields.empty());
    ASSERT_EQ(b.slots.size(), 2u);
    EXPECT_EQ(b.slots[0].vkBinding, 1u);
    EXPECT_EQ(b.slots[1].vkBinding, 2u);
    EXPECT_EQ(b.glRangeSize(GlBindingClass::UniformBuffer), 0u);
    ASSERT_EQ(b.combinedPairs.size(), 1u);  // t without a use: a unit of its own, no sampler
    EXPECT_EQ(b.combinedPairs[0].samplerSlot, CombinedPair::kNoSampler);
}

TEST(BlockBinding, NestedParameterBlockIsASubBlock) {
    auto f = checkForLayout(R"(
struct Material { float4 albedo; Texture2D tex; SamplerState s; };
struct Scene { float4 ambient; ParameterBlock<Material> material; Texture2D shadowMap; };
typealias B = ParameterBlock<Scene>;
typealias TMaterial = Material;
)");
    BlockBindingLayout b = f.block("B", {{f.alias("TMaterial"), "tex", 0, "s", 0}});
    EXPECT_EQ(b.uniformSize, 16u);
    ASSERT_EQ(b.slots.size(), 1u);  // the nested block takes no slot of the parent
    EXPECT_EQ(b.slots[0].name, "shadowMap");
    EXPECT_EQ(b.slots[0].vkBinding, 1u);
    ASSERT_EQ(b.combinedPairs.size(), 1u);
    ASSERT_EQ(b.children.size(), 1u);
    const BlockBindingLayout& m = b.children[0];
    EXPECT_EQ(m.name, "Material");
    EXPECT_EQ(m.pathInParent, "material");
    EXPECT_EQ(m.uniformSize, 16u);
    ASSERT_EQ(m.slots.size(), 2u);
    EXPECT_EQ(m.slots[0].vkBinding, 1u);
    EXPECT_EQ(m.slots[1].vkBinding, 2u);
    ASSERT_EQ(m.combinedPairs.size(), 1u);
    EXPECT_EQ(m.combinedPairs[0].samplerSlot, 1u);
    // A sub-block is laid out exactly as the same type on its own.
    auto alone = f.checked->checker->types().resource(ast::ResourceKind::ParameterBlock, f.alias("TMaterial"));
    Result<BlockBindingLayout> own =
        layout::layoutParameterBlock(alone, *f.builder, {{f.alias("TMaterial"), "tex", 0, "s", 0}});
    ASSERT_TRUE(own.ok()) << own.message();
    own->pathInParent = "material";
    EXPECT_EQ(describe(own.value()), describe(m));
}

TEST(BlockBinding, SpecializedGenericBlockBeforeAnyEntryPoint) {
    auto f = checkForLayout(R"(
interface IMaterial { float4 shade(float2 uv); };
struct TexturedLambertian : IMaterial {
    Texture2D albedoMap;
    SamplerState sampler;
    float4 shade(float2 uv) { return albedoMap.Sample(sampler, uv); }
};
[shader("fragment")]
float4 forwardPass<M : IMaterial>(uniform ParameterBlock<M> material, float2 uv : TEXCOORD) : SV_Target {
    return material.shade(uv);
}
typealias B = ParameterBlock<TexturedLambertian>;
typealias T = TexturedLambertian;
)");
    BlockBindingLayout b = f.block("B", {{f.alias("T"), "albedoMap", 0, "sampler", 0}});
    EXPECT_EQ(b.name, "TexturedLambertian");
    EXPECT_EQ(b.uniformSize, 0u);
    ASSERT_EQ(b.slots.size(), 2u);
    EXPECT_EQ(b.slots[0].name, "albedoMap");
    EXPECT_EQ(b.slots[0].vkBinding, 1u);
    EXPECT_EQ(b.slots[1].name, "sampler");
    EXPECT_EQ(b.slots[1].vkBinding, 2u);
    ASSERT_EQ(b.combinedPairs.size(), 1u);
    EXPECT_EQ(b.combinedPairs[0].samplerSlot, 1u);
    EXPECT_EQ(b.combinedPairs[0].glUnit, 0u);
}

}  // namespace
}  // namespace facet::compiler::testing
