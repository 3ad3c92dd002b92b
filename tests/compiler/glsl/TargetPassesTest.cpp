// The GLSL target passes on IR text, before and after (Tint style): each test specializes a small kernel,
// runs the pass, prints the IR and validates it.
#include <gtest/gtest.h>

#include "SemaTestUtil.h"
#include "facet/compiler/ir/IrPrinter.h"
#include "facet/compiler/ir/IrValidator.h"
#include "facet/compiler/lower/LowerToIr.h"
#include "facet/compiler/passes/LegalizeEntryPoint.h"
#include "facet/compiler/passes/LegalizeResources.h"
#include "facet/compiler/passes/RemoveDeadCode.h"
#include "facet/compiler/passes/Specialize.h"
#include "facet/compiler/targets/TextureSamplerUses.h"

namespace facet::compiler::testing {
namespace {

/// A checked source, its lowered module and the specialized kernel of one entry point.
struct Kernel {
    std::unique_ptr<Checked> checked;
    std::unique_ptr<ir::Module> generic;
    std::unique_ptr<ir::Module> module;
    ir::Function* entry = nullptr;
    std::unique_ptr<passes::TypeSource> types;

    std::string validate() const {
        ir::ValidateOptions options;
        options.requireSpecialized = true;
        std::string out;
        for (const std::string& p : ir::validateModule(*module, options)) out += p + "\n";
        return out;
    }
    std::string function(std::string_view name) const {
        for (const ir::Function* f : module->functions)
            if (f->name == name || f->qualifiedName == name) return ir::printFunction(*f);
        return "<no function " + std::string(name) + ">";
    }
};

Kernel specialize(const std::string& source, const std::string& entryName) {
    Kernel k;
    k.checked = checkSource(source);
    EXPECT_EQ(k.checked->diagnostics(), "");
    k.generic = lowerToIr({k.checked->module}, *k.checked->checker, k.checked->sink);
    ir::Function* generic = k.generic->findFunction(entryName);
    EXPECT_NE(generic, nullptr);
    auto specialized = specializeEntryPoint(*k.generic, *generic, {}, *k.checked->checker, k.checked->sink);
    EXPECT_TRUE(specialized.ok()) << k.checked->diagnostics();
    k.module = std::move(specialized.value());
    k.entry = k.module->findFunction(entryName);
    k.types = std::make_unique<passes::TypeSource>(*k.module, k.checked->checker->types());
    return k;
}

const char* kMaterial = R"(
struct Material {
    float4 tint; Texture2D albedo; SamplerState linear;
    float4 shade(float2 uv) { return albedo.Sample(linear, uv) * tint; }
};
struct Layer { Texture2D tex; float weight; };
struct Stack {
    Layer layers[3]; SamplerState s;
    float4 layered(int i, float2 uv) { return layers[i].tex.Sample(s, uv) * layers[i].weight; }
};
ParameterBlock<Stack> gStack;
[shader("fragment")]
float4 fs(uniform ParameterBlock<Material> material, float2 uv : TEXCOORD0, int i : INDEX) : SV_Target {
    return material.shade(uv) + gStack.layered(i, uv);
}
)";

TEST(LegalizeResources, SpecializesFunctionsPerResourcePath) {
    Kernel k = specialize(kMaterial, "fs");
    EXPECT_EQ(k.function("Material.shade"),
              "func @Material.shade(%this : Material, %uv : float2) -> float4\n"
              "{\n"
              "  return (* (.Sample (field albedo %this) (field linear %this) %uv) (field tint %this))\n"
              "}\n");
    passes::ResourceLegalization out;
    ASSERT_TRUE(passes::legalizeResources(*k.module, *k.entry, *k.types, out, k.checked->sink))
        << k.checked->diagnostics();
    passes::removeDeadCode(*k.module, *k.entry);
    EXPECT_EQ(k.validate(), "");
    // `this` keeps Material's data (tint); the texture and sampler are globals named by their paths.
    EXPECT_EQ(k.function("Material.shade"),
              "func @Material.shade(%this : Material, %uv : float2) -> float4\n"
              "{\n"
              "  return (* (.Sample @material_albedo @material_linear %uv) (field tint %this))\n"
              "}\n");
    // The array of structs holding textures is a texture array indexed by the same index.
    EXPECT_EQ(k.function("Stack.layered"),
              "func @Stack.layered(%this : Stack, %i : int, %uv : float2) -> float4\n"
              "{\n"
              "  return (* (.Sample (index @gStack_layers_tex %i) @gStack_s %uv) (splat float4 (field weight (index "
              "(field layers %this) %i))))\n"
              "}\n");
    // The entry point's uniform parameter is a global; the blocks' data are uniform-block globals.
    EXPECT_EQ(k.function("fs"),
              "[fragment]\n"
              "func @fs(%uv : float2 : TEXCOORD0, %i : int : INDEX) -> float4 : SV_Target\n"
              "{\n"
              "  return (+ (call @Material.shade @material %uv) (call @Stack.layered @gStack %i %uv))\n"
              "}\n");
    ASSERT_EQ(out.resources.size(), 4u);
    EXPECT_EQ(out.resources[2].block, "gStack");
    EXPECT_EQ(out.resources[2].slot, "layers.tex");
    EXPECT_EQ(out.resources[2].global->type->count.value, 3);
    ASSERT_EQ(out.uniformBlocks.size(), 2u);
    EXPECT_EQ(out.uniformBlocks[0].block, "material");
}

TEST(LegalizeResources, ResourceParametersBecomeSpecializations) {
    Kernel k = specialize(R"(
float4 fetch(Texture2D t, SamplerState s, float2 uv) { return t.Sample(s, uv); }
struct Lights {
    Texture2D shadows[4]; SamplerState s;
    float4 pick(int k, float2 uv) { return fetch(shadows[k], s, uv); }
};
ParameterBlock<Lights> lights;
[shader("fragment")] float4 fs(float2 uv : TEXCOORD0) : SV_Target { return lights.pick(2, uv); }
)",
                          "fs");
    passes::ResourceLegalization out;
    ASSERT_TRUE(passes::legalizeResources(*k.module, *k.entry, *k.types, out, k.checked->sink))
        << k.checked->diagnostics();
    passes::removeDeadCode(*k.module, *k.entry);
    EXPECT_EQ(k.validate(), "");
    // Lights holds no data: its parameter is gone; the texture's index travels as an int parameter.
    EXPECT_EQ(k.function("Lights.pick"),
              "func @Lights.pick(%k : int, %uv : float2) -> float4\n"
              "{\n"
              "  return (call @fetch %uv %k)\n"
              "}\n");
    EXPECT_EQ(k.function("fetch"),
              "func @fetch(%uv : float2, %t_index : int) -> float4\n"
              "{\n"
              "  return (.Sample (index @lights_shadows %t_index) @lights_s %uv)\n"
              "}\n");
}

TEST(LegalizeEntryPoint, VaryingsBecomeLocatedGlobalsAndBuiltins) {
    Kernel k = specialize(R"(
struct VsOut { float4 position : SV_Position; float3 normal : NORMAL; float2 uv : TEXCOORD0; };
[shader("vertex")] VsOut vs(float3 position : POSITION, float3 normal : NORMAL, uint id : SV_VertexID) {
    VsOut o; o.position = float4(position, float(id)); o.normal = normal; o.uv = position.xy; return o;
}
)",
                          "vs");
    passes::EntryInterface out;
    passes::EntryPointOptions options;
    ASSERT_TRUE(passes::legalizeEntryPoint(*k.module, *k.entry, *k.types, options, out, k.checked->sink))
        << k.checked->diagnostics();
    passes::removeDeadCode(*k.module, *out.main);
    EXPECT_EQ(k.validate(), "");
    std::string vars;
    for (const passes::InterfaceVariable& v : out.variables)
        vars += (v.isInput ? "in " : "out ") + v.global->name + (v.isBuiltin ? "" : "@" + std::to_string(v.location)) +
                "; ";
    EXPECT_EQ(vars,
              "in in_position@0; in in_normal@1; in gl_VertexIndex; in gl_BaseVertexARB; out gl_Position; "
              "out out_normal@0; out out_uv@1; ");
    EXPECT_EQ(k.function("main"),
              "[vertex]\n"
              "func @main() -> void\n"
              "{\n"
              "  var $position.0 : float3 = @in_position\n"
              "  var $normal.1 : float3 = @in_normal\n"
              "  var $id.2 : uint = (convert uint (- @gl_VertexIndex @gl_BaseVertexARB))\n"
              "  var $result.3 : VsOut = (call @vs $position.0 $normal.1 $id.2)\n"
              "  (= @gl_Position (field position $result.3))\n"
              "  (= @out_normal (field normal $result.3))\n"
              "  (= @out_uv (field uv $result.3))\n"
              "}\n");
}

TEST(TextureSamplerUses, ComeFromEveryFunctionOfTheGenericModule) {
    Kernel k = specialize(kMaterial, "fs");
    std::string uses;
    for (const layout::TextureSamplerUse& u : targets::collectTextureSamplerUses(*k.generic))
        uses += (u.owner ? ast::typeName(u.owner) : std::string("-")) + ":" + u.texture + "[" +
                std::to_string(u.textureElement) + "]+" + u.sampler + "[" + std::to_string(u.samplerElement) + "] ";
    // The texture indexed at run time pairs each element with the one sampler.
    EXPECT_EQ(
        uses,
        "Material:albedo[0]+linear[0] Stack:layers.tex[0]+s[0] Stack:layers.tex[1]+s[0] Stack:layers.tex[2]+s[0] ");
}

TEST(RemoveDeadCode, KeepsWhatTheEntryReaches) {
    Kernel k = specialize(R"(
RWStructuredBuffer<float> output;
float unused(float x) { return x; }
float used(float x) { return x * 2; }
static const float kUnused = 1;
[numthreads(1, 1, 1)] void cs() { output[0] = used(3); }
)",
                          "cs");
    passes::removeDeadCode(*k.module, *k.entry);
    EXPECT_EQ(k.validate(), "");
    std::string names;
    for (const ir::Function* f : k.module->functions) names += f->name + " ";
    for (const ir::Global* g : k.module->globals) names += "@" + g->name + " ";
    EXPECT_EQ(names, "used cs @output ");
}

}  // namespace
}  // namespace facet::compiler::testing
