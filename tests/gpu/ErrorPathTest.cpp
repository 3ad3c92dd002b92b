// Misuse on every backend gets an error with a message: bad shader code, wrong slots and resource kinds,
// out-of-range writes, a block whose layout is not the pipeline's, a missing block, commit during use.
#include "GpuTest.h"

namespace facet::test {
namespace {

using namespace rhi;

class ErrorPaths : public GpuTest {};

#define EXPECT_ERROR_CONTAINS(expr, text)                                                   \
    do {                                                                                  \
        auto&& r_ = (expr);                                                               \
        ASSERT_FALSE(r_.ok()) << "expected an error containing '" << (text) << "'";       \
        EXPECT_NE(r_.message().find(text), std::string::npos) << "message: " << r_.message(); \
    } while (0)

TEST_P(ErrorPaths, BadShaderCodeIsReported) {
    ProgramDesc desc;
    desc.label = "broken";
    ShaderStageDesc stage;
    stage.stage = ShaderStage::Fragment;
    if (GetParam() == Backend::Vulkan) {
        stage.spirv = {0x12345678u, 1, 2, 3, 4};  // not SPIR-V
    } else {
        stage.glsl = "#version 450 core\nvoid main() { this is not glsl; }\n";
    }
    ShaderStageDesc vertex = stage;
    vertex.stage = ShaderStage::Vertex;
    desc.stages = {vertex, stage};
    auto program = device().createProgram(desc);
    ASSERT_FALSE(program.ok());
    if (GetParam() == Backend::Vulkan) {
        EXPECT_NE(program.message().find("SPIR-V"), std::string::npos) << program.message();
    } else {
        EXPECT_NE(program.message().find("vertex"), std::string::npos) << program.message();
        EXPECT_NE(program.message().find("broken"), std::string::npos) << program.message();
    }
    // The backend reported the failure as a result; its debug channel may have seen the same compile error.
    m_device.messages->clear();
}

TEST_P(ErrorPaths, WrongSlotsKindsAndRangesAreRejected) {
    auto layout = device().createBlockLayout(
        BlockLayoutBuilder("Material", 32).texture("albedo").sampler("samp").storageBuffer("data").pair("albedo", "samp").build());
    FACET_ASSERT_OK(layout);
    auto block = device().createParameterBlock(layout.value());
    FACET_ASSERT_OK(block);
    ParameterBlock& b = *block.value();
    SamplerDesc samplerDesc;
    auto sampler = device().createSampler(samplerDesc);
    FACET_ASSERT_OK(sampler);
    TextureDesc textureDesc;
    textureDesc.label = "albedo texture";
    auto texture = device().createTexture(textureDesc);
    FACET_ASSERT_OK(texture);
    auto uniformOnly = device().createBuffer({64, BufferUsage::Uniform, MemoryLocation::DeviceLocal, "ubo"});
    FACET_ASSERT_OK(uniformOnly);

    EXPECT_ERROR_CONTAINS(b.setTexture(7, texture.value()), "has no slot 7");
    EXPECT_ERROR_CONTAINS(b.setTexture(1, texture.value()), "holds a sampler, not a texture");
    EXPECT_ERROR_CONTAINS(b.setSampler(0, sampler.value()), "slot 'albedo' holds a texture, not a sampler");
    EXPECT_ERROR_CONTAINS(b.setTexture(0, texture.value(), 1), "element 1 is out of range");
    EXPECT_ERROR_CONTAINS(b.setTexture("normalMap", texture.value()), "no slot named 'normalMap'");
    EXPECT_ERROR_CONTAINS(b.setStorageBuffer(2, uniformOnly.value()), "not created with Storage usage");
    EXPECT_ERROR_CONTAINS(b.setUniformBytes(28, "12345678", 8), "overruns the 32-byte uniform data");
    FACET_ASSERT_OK(b.setTexture(0, texture.value()));
    FACET_ASSERT_OK(b.setSampler(1, sampler.value()));
    EXPECT_ERROR_CONTAINS(b.commit(), "slot 'data' is not set");

    auto storage = device().createBuffer({64, BufferUsage::Storage, MemoryLocation::DeviceLocal, "ssbo"});
    FACET_ASSERT_OK(storage);
    EXPECT_ERROR_CONTAINS(b.setStorageBuffer(2, storage.value(), 0, 128), "outside buffer 'ssbo'");
    FACET_ASSERT_OK(b.setStorageBuffer(2, storage.value()));
    FACET_ASSERT_OK(b.commit());
}

TEST_P(ErrorPaths, BlockLayoutMismatchAndMissingBlockFailTheRecording) {
    static const char* compute = R"(#version 450
layout(local_size_x = 1) in;
layout(std430, BIND(0, 1, 0)) buffer Data { uint values[]; };
void main() { values[0] = 1u; }
)";
    auto expected = device().createBlockLayout(BlockLayoutBuilder("Expected").storageBuffer("values").build());
    auto other = device().createBlockLayout(BlockLayoutBuilder("Other").storageBuffer("stuff").build());
    FACET_ASSERT_OK(expected);
    FACET_ASSERT_OK(other);
    auto program = makeProgram(device(), {{ShaderStage::Compute, compute}}, {expected.value()}, "writer");
    FACET_ASSERT_OK(program);
    auto pipeline = device().createComputePipeline({program.value(), "writer"});
    FACET_ASSERT_OK(pipeline);
    auto buffer = device().createBuffer({16, BufferUsage::Storage, MemoryLocation::DeviceLocal, "values"});
    FACET_ASSERT_OK(buffer);
    auto wrong = device().createParameterBlock(other.value());
    FACET_ASSERT_OK(wrong);
    FACET_ASSERT_OK(wrong.value()->setStorageBuffer(0, buffer.value()));
    FACET_ASSERT_OK(wrong.value()->commit());

    {
        auto encoder = device().createCommandEncoder();
        encoder->setPipeline(pipeline.value());
        encoder->setBlock(0, wrong.value());
        encoder->dispatch(1);
        EXPECT_ERROR_CONTAINS(encoder->finish(), "has layout 'Other', but program 'writer' expects layout 'Expected'");
    }
    {
        auto encoder = device().createCommandEncoder();
        encoder->setPipeline(pipeline.value());
        encoder->dispatch(1);
        EXPECT_ERROR_CONTAINS(encoder->finish(), "needs a block at index 0");
    }
    {
        auto encoder = device().createCommandEncoder();
        encoder->draw(3);
        EXPECT_ERROR_CONTAINS(encoder->finish(), "draw: called outside a render pass");
    }
    {
        // Equal descriptions give the same deduplicated layout, so a block made from a second, equal
        // description is accepted.
        auto again = device().createBlockLayout(BlockLayoutBuilder("Expected").storageBuffer("values").build());
        FACET_ASSERT_OK(again);
        EXPECT_EQ(again.value(), expected.value());
        auto block = device().createParameterBlock(again.value());
        FACET_ASSERT_OK(block);
        FACET_ASSERT_OK(block.value()->setStorageBuffer(0, buffer.value()));
        EXPECT_ERROR_CONTAINS(
            [&] {
                auto encoder = device().createCommandEncoder();
                encoder->setPipeline(pipeline.value());
                encoder->setBlock(0, block.value());
                return encoder->finish();
            }(),
            "uncommitted changes");
        FACET_ASSERT_OK(block.value()->commit());
        auto encoder = device().createCommandEncoder();
        encoder->setPipeline(pipeline.value());
        encoder->setBlock(0, block.value());
        encoder->dispatch(1);
        auto list = encoder->finish();
        FACET_ASSERT_OK(list);
        FACET_ASSERT_OK(device().submit(list.value()));
        FACET_ASSERT_OK(device().waitIdle());
        auto values = device().readBuffer(buffer.value(), 0, 4);
        FACET_ASSERT_OK(values);
        EXPECT_EQ(values.value()[0], 1);
    }
}

TEST_P(ErrorPaths, WrongResourceUsageAndSizes) {
    EXPECT_ERROR_CONTAINS(device().createBuffer({0, BufferUsage::Vertex, MemoryLocation::DeviceLocal, "empty"}),
                          "size 0");
    TextureDesc huge;
    huge.width = huge.height = 1u << 20;
    huge.label = "huge";
    EXPECT_ERROR_CONTAINS(device().createTexture(huge), "exceeds the device limit");
    TextureDesc mips;
    mips.width = mips.height = 4;
    mips.mipLevels = 5;
    EXPECT_ERROR_CONTAINS(device().createTexture(mips), "at most 3 exist");
    auto sampledOnly = device().createTexture(TextureDesc{});
    FACET_ASSERT_OK(sampledOnly);
    auto encoder = device().createCommandEncoder();
    RenderPassDesc pass;
    pass.colors.push_back(ColorAttachment{sampledOnly.value()});
    encoder->beginRenderPass(pass);
    EXPECT_ERROR_CONTAINS(encoder->finish(), "is not a color render target");
}

FACET_GPU_TEST_SUITE(ErrorPaths);

// SPIR-V is the Vulkan backend's input only, so this runs on Vulkan alone (when it is requested).
TEST(VulkanSpirv, ModuleThatFailsValidationIsReported) {
    bool requested = false;
    for (Backend b : requestedBackends()) requested |= b == Backend::Vulkan;
    if (!requested) GTEST_SKIP() << "vulkan is not in FACET_BACKENDS";
    auto device = createTestDevice(Backend::Vulkan);
    FACET_ASSERT_OK(device);
    // A valid header followed by an OpCapability whose word count runs past the end of the module.
    ProgramDesc desc;
    desc.label = "truncated";
    ShaderStageDesc stage;
    stage.stage = ShaderStage::Compute;
    stage.spirv = {0x07230203u, 0x00010000u, 0, 8, 0, (5u << 16) | 17u, 1};
    desc.stages = {stage};
    EXPECT_ERROR_CONTAINS(device.value()->createProgram(desc), "SPIR-V");
}

}  // namespace
}  // namespace facet::test
