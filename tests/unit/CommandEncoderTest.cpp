// The neutral command encoder and submission bookkeeping, on the null device: misuse messages, redundant-bind
// filtering, object lifetime through command lists, and commit refusing to race in-flight work.
#include <gtest/gtest.h>

#include "NullDevice.h"

namespace facet::test {
namespace {

using namespace rhi;

struct Fixture {
    NullDevice device;
    Ref<BlockLayout> layout;
    Ref<Pipeline> pipeline;
    Ref<Texture> target;

    Fixture() {
        layout = device.createBlockLayout(BlockLayoutBuilder("Material", 16).build()).value();
        pipeline = pipelineFor(layout);
        TextureDesc t;
        t.usage = TextureUsage::RenderTarget;
        t.width = t.height = 8;
        t.label = "target";
        target = device.createTexture(t).value();
    }

    /// A graphics pipeline whose program takes one block of `blockLayout` (the null device ignores the code).
    Ref<Pipeline> pipelineFor(const Ref<BlockLayout>& blockLayout) {
        ProgramDesc program;
        program.label = "prog";
        ShaderStageDesc vs;
        vs.spirv = {0x07230203u};
        program.stages = {vs};
        program.blocks = {blockLayout};
        GraphicsPipelineDesc desc;
        desc.label = "pipe";
        desc.program = device.createProgram(program).value();
        return device.createGraphicsPipeline(desc).value();
    }

    Ref<ParameterBlock> committedBlock() {
        Ref<ParameterBlock> block = device.createParameterBlock(layout).value();
        EXPECT_TRUE(block->commit().ok());
        return block;
    }

    RenderPassDesc pass() const {
        RenderPassDesc p;
        p.colors.push_back(ColorAttachment{target});
        return p;
    }
};

TEST(CommandEncoder, RedundantBlockBindsAreFiltered) {
    Fixture f;
    Ref<ParameterBlock> a = f.committedBlock(), b = f.committedBlock();
    auto encoder = f.device.createCommandEncoder();
    encoder->beginRenderPass(f.pass());
    encoder->setPipeline(f.pipeline);
    for (int i = 0; i < 10; ++i) {
        encoder->setBlock(0, a);
        encoder->draw(3);
    }
    encoder->setBlock(0, b);
    encoder->draw(3);
    encoder->endRenderPass();
    auto list = encoder->finish();
    ASSERT_TRUE(list.ok()) << list.message();
    EXPECT_EQ(f.device.bindCount, 2u);
    EXPECT_EQ(list.value()->blocks().size(), 2u);  // each block kept alive once
}

TEST(CommandEncoder, CommandListKeepsBlocksAlive) {
    Fixture f;
    Ref<ParameterBlock> block = f.committedBlock();
    std::weak_ptr<ParameterBlock> weak = block;
    auto encoder = f.device.createCommandEncoder();
    encoder->beginRenderPass(f.pass());
    encoder->setPipeline(f.pipeline);
    encoder->setBlock(0, block);
    encoder->draw(3);
    encoder->endRenderPass();
    auto list = encoder->finish();
    ASSERT_TRUE(list.ok());
    block.reset();
    EXPECT_FALSE(weak.expired());
    auto serial = f.device.submit(list.value());
    ASSERT_TRUE(serial.ok());
    list = makeError("dropped by the application");
    EXPECT_FALSE(weak.expired()) << "the device must keep submitted work alive until it completes";
    f.device.completeUpTo(serial.value());
    EXPECT_EQ(f.device.completedSerial(), serial.value());
    EXPECT_TRUE(weak.expired());
}

TEST(CommandEncoder, CommitRefusesToRaceTheGpu) {
    Fixture f;
    Ref<ParameterBlock> block = f.committedBlock();
    auto encoder = f.device.createCommandEncoder();
    encoder->beginRenderPass(f.pass());
    encoder->setPipeline(f.pipeline);
    encoder->setBlock(0, block);
    encoder->draw(3);
    encoder->endRenderPass();
    auto list = encoder->finish();
    ASSERT_TRUE(list.ok());
    auto serial = f.device.submit(list.value());
    ASSERT_TRUE(serial.ok());
    ASSERT_TRUE(block->setUniform(0, 1.0f).ok());
    Status early = block->commit();
    ASSERT_FALSE(early.ok());
    EXPECT_NE(early.message().find("used by submission 1, which has not finished"), std::string::npos)
        << early.message();
    // Resubmitting the list while its block has uncommitted changes is refused too.
    auto again = f.device.submit(list.value());
    ASSERT_FALSE(again.ok());
    EXPECT_NE(again.message().find("changed after recording"), std::string::npos);
    ASSERT_TRUE(f.device.wait(serial.value()).ok());
    EXPECT_TRUE(block->commit().ok());
}

TEST(CommandEncoder, ResubmittingAfterAResourceChangeIsRefused) {
    Fixture f;
    auto layout = f.device.createBlockLayout(BlockLayoutBuilder("Material", 16).storageBuffer("data").build()).value();
    auto pipeline = f.pipelineFor(layout);
    auto bufferA = f.device.createBuffer({64, BufferUsage::Storage, MemoryLocation::DeviceLocal, "a"}).value();
    auto bufferB = f.device.createBuffer({64, BufferUsage::Storage, MemoryLocation::DeviceLocal, "b"}).value();
    auto block = f.device.createParameterBlock(layout).value();
    ASSERT_TRUE(block->setStorageBuffer(0, bufferA).ok());
    ASSERT_TRUE(block->commit().ok());
    EXPECT_EQ(block->resourceGeneration(), 1u);

    auto encoder = f.device.createCommandEncoder();
    encoder->beginRenderPass(f.pass());
    encoder->setPipeline(pipeline);
    encoder->setBlock(0, block);
    encoder->draw(3);
    encoder->endRenderPass();
    auto list = encoder->finish().value();
    ASSERT_TRUE(f.device.submit(list).ok());
    ASSERT_TRUE(f.device.waitIdle().ok());

    // New uniform values, same resources: the recorded list stays valid.
    ASSERT_TRUE(block->setUniform(0, 2.0f).ok());
    ASSERT_TRUE(block->setStorageBuffer(0, bufferA).ok());  // the same buffer again is no change
    ASSERT_TRUE(block->commit().ok());
    EXPECT_EQ(block->resourceGeneration(), 1u);
    ASSERT_TRUE(f.device.submit(list).ok());
    ASSERT_TRUE(f.device.waitIdle().ok());

    // Another buffer: the list refers to the old descriptors and must be recorded again.
    ASSERT_TRUE(block->setStorageBuffer(0, bufferB).ok());
    ASSERT_TRUE(block->commit().ok());
    EXPECT_EQ(block->resourceGeneration(), 2u);
    auto refused = f.device.submit(list);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.message().find("had a resource replaced after this command list recorded it"),
              std::string::npos)
        << refused.message();
}

TEST(CommandEncoder, MisuseIsReportedWithTheCall) {
    Fixture f;
    auto expectFailure = [](CommandEncoder& e, const std::string& text) {
        auto list = e.finish();
        ASSERT_FALSE(list.ok());
        EXPECT_NE(list.message().find(text), std::string::npos) << list.message();
    };
    {
        auto e = f.device.createCommandEncoder();
        e->beginRenderPass(f.pass());
        e->draw(3);
        expectFailure(*e, "draw: no pipeline is set");
    }
    {
        auto e = f.device.createCommandEncoder();
        e->beginRenderPass(f.pass());
        e->setPipeline(f.pipeline);
        e->draw(3);
        expectFailure(*e, "needs a block at index 0 (layout 'Material')");
    }
    {
        auto e = f.device.createCommandEncoder();
        e->beginRenderPass(f.pass());
        e->beginRenderPass(f.pass());
        expectFailure(*e, "a render pass is already open");
    }
    {
        auto e = f.device.createCommandEncoder();
        e->beginRenderPass(f.pass());
        expectFailure(*e, "a render pass is still open");
    }
    {
        auto e = f.device.createCommandEncoder();
        Ref<ParameterBlock> block = f.device.createParameterBlock(f.layout).value();
        e->setBlock(0, block);
        expectFailure(*e, "has uncommitted changes");
    }
    {
        auto e = f.device.createCommandEncoder();
        e->setBlock(9, f.committedBlock());
        expectFailure(*e, "block index 9 is beyond the maximum 7");
    }
    {
        TextureDesc t;
        t.usage = TextureUsage::RenderTarget;
        t.width = 4;
        t.height = 4;
        t.label = "small";
        auto small = f.device.createTexture(t).value();
        auto e = f.device.createCommandEncoder();
        RenderPassDesc p = f.pass();
        p.colors.push_back(ColorAttachment{small});
        e->beginRenderPass(p);
        expectFailure(*e, "'small' is 4x4, other attachments are 8x8");
    }
    {
        auto e = f.device.createCommandEncoder();
        ASSERT_TRUE(e->finish().ok());
        auto second = e->finish();
        ASSERT_FALSE(second.ok());
        EXPECT_NE(second.message().find("already finished"), std::string::npos);
    }
}

TEST(CommandEncoder, PipelineFormatsMustMatchThePass) {
    Fixture f;
    TextureDesc t;
    t.format = Format::RGBA16Float;
    t.usage = TextureUsage::RenderTarget;
    t.width = t.height = 8;
    auto hdr = f.device.createTexture(t).value();
    auto e = f.device.createCommandEncoder();
    RenderPassDesc p;
    p.colors.push_back(ColorAttachment{hdr});
    e->beginRenderPass(p);
    e->setPipeline(f.pipeline);
    e->setBlock(0, f.committedBlock());
    e->draw(3);
    auto list = e->finish();
    ASSERT_FALSE(list.ok());
    EXPECT_NE(list.message().find("attachment formats do not match"), std::string::npos) << list.message();
}

TEST(Device, LiveObjectsAreCounted) {
    NullDevice device;
    int64_t base = device.liveObjectCount();
    {
        auto buffer = device.createBuffer({64, BufferUsage::Vertex, MemoryLocation::HostUpload, "b"});
        ASSERT_TRUE(buffer.ok());
        EXPECT_NE(buffer.value()->mappedData(), nullptr);
        EXPECT_EQ(device.liveObjectCount(), base + 1);
    }
    EXPECT_EQ(device.liveObjectCount(), base);
}

TEST(Device, BackendNamesRoundTrip) {
    for (Backend b : {Backend::Vulkan, Backend::GlEgl, Backend::GlOsmesa}) {
        Backend parsed;
        ASSERT_TRUE(parseBackend(backendName(b), parsed));
        EXPECT_EQ(parsed, b);
    }
    Backend unused;
    EXPECT_FALSE(parseBackend("d3d12", unused));
}

}  // namespace
}  // namespace facet::test
