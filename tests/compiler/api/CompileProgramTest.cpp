// Session::compileProgram: a compute kernel and the paper's forwardPass, for every target; SPIR-V validated;
// the binding layout shared by the stages; caching by request; argument errors.
#include <gtest/gtest.h>

#include "facet/compiler/Session.h"
#include "facet/glslang/GlslToSpirv.h"

namespace facet::compiler::testing {
namespace {

const std::string kPaper = std::string(FACET_SOURCE_DIR) + "/tests/compiler/sema/accept/paper";

constexpr const char* kCompute = R"(
struct Scale { float factor; };
ConstantBuffer<Scale> gScale;
RWStructuredBuffer<float> outputBuffer;

[numthreads(4, 2, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    outputBuffer[id.x] = float(id.x) * gScale.factor;
}
)";

const Target kTargets[] = {Target::Spirv, Target::GlslVulkan, Target::GlslOpenGL};

TEST(CompileProgram, ComputeKernelForEveryTarget) {
    Session session;
    auto module = session.loadModuleFromSource("compute.slang", kCompute);
    ASSERT_TRUE(module.ok()) << module.message();
    auto entry = session.findEntryPoint(*module.value(), "computeMain");
    ASSERT_TRUE(entry.ok()) << entry.message();
    EXPECT_EQ(entry.value().stage, Stage::Compute);
    for (Target target : kTargets) {
        ProgramRequest request;
        request.entryPoints = {entry.value()};
        request.target = target;
        auto program = session.compileProgram(request);
        ASSERT_TRUE(program.ok()) << targetName(target) << ": " << program.message();
        ASSERT_EQ(program.value()->kernels.size(), 1u);
        const Kernel& kernel = program.value()->kernels[0];
        EXPECT_EQ(kernel.numThreads[0], 4u);
        EXPECT_EQ(kernel.numThreads[1], 2u);
        EXPECT_NE(kernel.code.find("#version 450"), std::string::npos) << kernel.code;
        if (target == Target::Spirv) {
            ASSERT_FALSE(kernel.spirv.empty());
            Status valid = glsl::validateSpirv(kernel.spirv);
            EXPECT_TRUE(valid.ok()) << valid.message();
        } else {
            EXPECT_TRUE(kernel.spirv.empty());
        }
        // The loose parameters form the implicit block, with the buffer and the constant buffer as its slots.
        const layout::ProgramBlock* globals = program.value()->bindings.findBlock(layout::kLooseBlockName);
        ASSERT_NE(globals, nullptr);
        EXPECT_NE(globals->layout.findSlot("outputBuffer"), nullptr);
        EXPECT_NE(globals->layout.findSlot("gScale"), nullptr);
    }
}

TEST(CompileProgram, ThePapersForwardPassSpecializedForEveryTarget) {
    SessionDesc desc;
    desc.searchPaths = {kPaper};
    Session session(desc);
    auto module = session.loadModuleFromFile(kPaper + "/forward_pass.slang");
    ASSERT_TRUE(module.ok()) << module.message();
    auto entry = session.findEntryPoint(*module.value(), "forwardPass");
    ASSERT_TRUE(entry.ok()) << entry.message();
    auto material = session.findType(*module.value(), "TexturedLambertian");
    auto lights = session.findType(*module.value(), "LightPair<DirectionalLight, LightArray<PointLight, 4>>");
    ASSERT_TRUE(material.ok() && lights.ok()) << material.message() << lights.message();
    for (Target target : kTargets) {
        ProgramRequest request;
        request.entryPoints = {entry.value()};
        request.args = {SpecializationArg::ofType(material.value()), SpecializationArg::ofType(lights.value())};
        request.target = target;
        auto program = session.compileProgram(request);
        ASSERT_TRUE(program.ok()) << targetName(target) << ": " << program.message();
        const layout::ProgramBindingLayout& bindings = program.value()->bindings;
        const layout::ProgramBlock* camera = bindings.findBlock("gCamera");
        const layout::ProgramBlock* materialBlock = bindings.findBlock("material");
        const layout::ProgramBlock* lightBlock = bindings.findBlock("lights");
        ASSERT_TRUE(camera && materialBlock && lightBlock);
        // Declaration order: the global block, then the entry's parameters (no loose parameters here).
        EXPECT_LT(camera->vkSet, materialBlock->vkSet);
        EXPECT_LT(materialBlock->vkSet, lightBlock->vkSet);
        // The entry's block layout is the type's own, as parameterBlockLayout gives it before compiling.
        auto standalone = session.parameterBlockLayout(lights.value());
        ASSERT_TRUE(standalone.ok()) << standalone.message();
        EXPECT_EQ(standalone.value()->uniformSize, lightBlock->layout.uniformSize);
        if (target == Target::Spirv) {
            Status valid = glsl::validateSpirv(program.value()->kernels[0].spirv);
            EXPECT_TRUE(valid.ok()) << valid.message();
        }
    }
}

TEST(CompileProgram, TexturesOfAGenericStructPairOnOpenGl) {
    // Sampling inside a method of a generic struct records the use for its open self type
    // (Layered<kFeatures>); every instance's block must get the pairs, or GL code cannot be emitted.
    constexpr const char* kSource = R"(
interface IMaterial { float4 shade(float2 uv); };
struct Layered<let kFeatures : int> : IMaterial {
    Texture2D baseTexture;
    Texture2D detailTexture;
    SamplerState linearSampler;
    float4 shade(float2 uv) {
        return baseTexture.Sample(linearSampler, uv) * detailTexture.Sample(linearSampler, uv * float(kFeatures));
    }
};
[shader("fragment")]
float4 shadeMain<M : IMaterial>(uniform ParameterBlock<M> material, float2 uv : TEXCOORD) : SV_Target {
    return material.shade(uv);
}
)";
    Session session;
    auto module = session.loadModuleFromSource("layered.slang", kSource);
    ASSERT_TRUE(module.ok()) << module.message();
    auto entry = session.findEntryPoint(*module.value(), "shadeMain");
    ASSERT_TRUE(entry.ok()) << entry.message();
    for (int features : {1, 3}) {
        auto material = session.findType(*module.value(), "Layered<" + std::to_string(features) + ">");
        ASSERT_TRUE(material.ok()) << material.message();
        auto block = session.parameterBlockLayout(material.value());
        ASSERT_TRUE(block.ok()) << block.message();
        ASSERT_EQ(block.value()->combinedPairs.size(), 2u);
        for (const auto& pair : block.value()->combinedPairs) EXPECT_EQ(pair.samplerSlot, 2u);
        ProgramRequest request;
        request.entryPoints = {entry.value()};
        request.args = {SpecializationArg::ofType(material.value())};
        request.target = Target::GlslOpenGL;
        auto program = session.compileProgram(request);
        ASSERT_TRUE(program.ok()) << program.message();
        EXPECT_NE(program.value()->kernels[0].code.find("material_detailTexture_linearSampler"), std::string::npos)
            << program.value()->kernels[0].code;
    }
}

TEST(CompileProgram, RequestsAreCached) {
    Session session;
    auto module = session.loadModuleFromSource("compute.slang", kCompute);
    ASSERT_TRUE(module.ok()) << module.message();
    auto entry = session.findEntryPoint(*module.value(), "computeMain");
    ASSERT_TRUE(entry.ok());
    ProgramRequest request;
    request.entryPoints = {entry.value()};
    request.target = Target::GlslOpenGL;
    auto first = session.compileProgram(request);
    auto second = session.compileProgram(request);
    ASSERT_TRUE(first.ok() && second.ok()) << first.message();
    EXPECT_EQ(first.value(), second.value());
    request.target = Target::GlslVulkan;
    auto other = session.compileProgram(request);
    ASSERT_TRUE(other.ok());
    EXPECT_NE(first.value(), other.value());
}

TEST(CompileProgram, WrongArgumentsAreErrors) {
    SessionDesc desc;
    desc.searchPaths = {kPaper};
    Session session(desc);
    auto module = session.loadModuleFromFile(kPaper + "/forward_pass.slang");
    ASSERT_TRUE(module.ok()) << module.message();
    auto entry = session.findEntryPoint(*module.value(), "forwardPass");
    ASSERT_TRUE(entry.ok());
    ProgramRequest request;
    request.entryPoints = {entry.value()};
    auto noArgs = session.compileProgram(request);
    ASSERT_FALSE(noArgs.ok());
    EXPECT_NE(noArgs.message().find("error E0004: the program's entry points take 2 specialization argument(s)"),
              std::string::npos)
        << noArgs.message();
    // A light where a material belongs: the bound is checked, with a message naming it.
    auto point = session.findType(*module.value(), "PointLight");
    ASSERT_TRUE(point.ok());
    request.args = {SpecializationArg::ofType(point.value()), SpecializationArg::ofType(point.value())};
    auto unmet = session.compileProgram(request);
    ASSERT_FALSE(unmet.ok());
    EXPECT_NE(unmet.message().find("IMaterial"), std::string::npos) << unmet.message();
    ProgramRequest empty;
    EXPECT_FALSE(session.compileProgram(empty).ok());
}

}  // namespace
}  // namespace facet::compiler::testing
