// Compute on every backend: storage buffers in and out plus a uniform block; a storage image written by a
// compute shader; and timestamps around GPU work.
#include <cstring>

#include "GpuTest.h"

namespace facet::test {
namespace {

using namespace rhi;

class Compute : public GpuTest {};

const char* kScaleShader = R"(#version 450
layout(local_size_x = 64) in;
layout(std140, BIND(0, 0, 0)) uniform Params { float scale; float offset; uint count; } params;
layout(std430, BIND(0, 1, 0)) readonly buffer Input { float inputs[]; };
layout(std430, BIND(0, 2, 1)) writeonly buffer Output { float outputs[]; };
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i < params.count) outputs[i] = inputs[i] * params.scale + params.offset;
}
)";

/// The scale kernel's pipeline and a committed block for it.
struct ScaleKernel {
    Ref<BlockLayout> layout;
    Ref<Pipeline> pipeline;

    static Result<ScaleKernel> create(Device& device) {
        ScaleKernel kernel;
        auto layout = device.createBlockLayout(
            BlockLayoutBuilder("Params", 16).storageBuffer("inputs", false).storageBuffer("outputs", true).build());
        if (!layout.ok()) return layout.error();
        kernel.layout = layout.value();
        auto program = makeProgram(device, {{ShaderStage::Compute, kScaleShader}}, {kernel.layout}, "scale");
        if (!program.ok()) return program.error();
        auto pipeline = device.createComputePipeline({program.value(), "scale"});
        if (!pipeline.ok()) return pipeline.error();
        kernel.pipeline = pipeline.value();
        return kernel;
    }

    Result<Ref<ParameterBlock>> block(Device& device, float scale, float offset, uint32_t count,
                                      const Ref<Buffer>& in, const Ref<Buffer>& out) const {
        auto block = device.createParameterBlock(layout);
        if (!block.ok()) return block;
        struct {
            float scale, offset;
            uint32_t count, pad;
        } params{scale, offset, count, 0};
        FACET_TRY(block.value()->setUniform(0, params));
        FACET_TRY(block.value()->setStorageBuffer("inputs", in));
        FACET_TRY(block.value()->setStorageBuffer("outputs", out));
        FACET_TRY(block.value()->commit());
        return block;
    }
};

TEST_P(Compute, StorageBuffersAndUniformBlock) {
    constexpr uint32_t kCount = 1000;
    auto kernel = ScaleKernel::create(device());
    FACET_ASSERT_OK(kernel);

    std::vector<float> inputs(kCount);
    for (uint32_t i = 0; i < kCount; ++i) inputs[i] = float(i);
    auto in = device().createBuffer({kCount * 4, BufferUsage::Storage, MemoryLocation::DeviceLocal, "in"}, inputs.data());
    auto out = device().createBuffer(
        {kCount * 4, BufferUsage::Storage | BufferUsage::CopySource, MemoryLocation::DeviceLocal, "out"});
    auto readback = device().createBuffer(
        {kCount * 4, BufferUsage::CopyDestination, MemoryLocation::HostReadback, "readback"});
    FACET_ASSERT_OK(in);
    FACET_ASSERT_OK(out);
    FACET_ASSERT_OK(readback);
    ASSERT_NE(readback.value()->mappedData(), nullptr);

    auto block = kernel.value().block(device(), 2.0f, 0.5f, kCount, in.value(), out.value());
    FACET_ASSERT_OK(block);

    auto encoder = device().createCommandEncoder();
    encoder->setPipeline(kernel.value().pipeline);
    encoder->setBlock(0, block.value());
    encoder->dispatch((kCount + 63) / 64);
    encoder->copyBuffer(out.value(), 0, readback.value(), 0, kCount * 4);
    auto list = encoder->finish();
    FACET_ASSERT_OK(list);
    FACET_ASSERT_OK(device().submit(list.value()));
    FACET_ASSERT_OK(device().waitIdle());

    const float* mapped = static_cast<const float*>(readback.value()->mappedData());
    auto direct = device().readBuffer(out.value(), 0, kCount * 4);
    FACET_ASSERT_OK(direct);
    for (uint32_t i = 0; i < kCount; ++i) {
        ASSERT_EQ(mapped[i], float(i) * 2.0f + 0.5f) << "element " << i;
        float viaRead;
        std::memcpy(&viaRead, direct.value().data() + i * 4, 4);
        ASSERT_EQ(viaRead, mapped[i]) << "element " << i;
    }

    // The committed block is reused unchanged by a second submission of the same list.
    std::memset(readback.value()->mappedData(), 0, kCount * 4);
    FACET_ASSERT_OK(device().submit(list.value()));
    FACET_ASSERT_OK(device().waitIdle());
    EXPECT_EQ(mapped[kCount - 1], float(kCount - 1) * 2.0f + 0.5f);

    // New uniform values, committed once, reach the recorded list on every backend.
    FACET_ASSERT_OK(block.value()->setUniform(0, 3.0f));
    FACET_ASSERT_OK(block.value()->commit());
    FACET_ASSERT_OK(device().submit(list.value()));
    FACET_ASSERT_OK(device().waitIdle());
    EXPECT_EQ(mapped[kCount - 1], float(kCount - 1) * 3.0f + 0.5f);

    // A replaced resource is refused, identically on every backend, until the list is recorded again.
    FACET_ASSERT_OK(block.value()->setStorageBuffer("inputs", out.value()));
    FACET_ASSERT_OK(block.value()->commit());
    auto refused = device().submit(list.value());
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.message().find("record the list again"), std::string::npos) << refused.message();
}

TEST_P(Compute, StorageImageWrite) {
    static const char* shader = R"(#version 450
layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba8, BIND(0, 1, 0)) writeonly uniform image2D target;
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    imageStore(target, p, vec4(float(p.x) / 15.0, float(p.y) / 15.0, 0.0, 1.0));
}
)";
    auto layout = device().createBlockLayout(BlockLayoutBuilder("Target").storageImage("target").build());
    FACET_ASSERT_OK(layout);
    auto program = makeProgram(device(), {{ShaderStage::Compute, shader}}, {layout.value()}, "image write");
    FACET_ASSERT_OK(program);
    auto pipeline = device().createComputePipeline({program.value(), "image write"});
    FACET_ASSERT_OK(pipeline);
    TextureDesc desc;
    desc.width = desc.height = 16;
    desc.usage = TextureUsage::Storage | TextureUsage::CopySource;
    desc.label = "storage image";
    auto image = device().createTexture(desc);
    FACET_ASSERT_OK(image);
    auto block = device().createParameterBlock(layout.value());
    FACET_ASSERT_OK(block);
    FACET_ASSERT_OK(block.value()->setStorageImage(0, image.value()));
    FACET_ASSERT_OK(block.value()->commit());
    auto encoder = device().createCommandEncoder();
    encoder->setPipeline(pipeline.value());
    encoder->setBlock(0, block.value());
    encoder->dispatch(2, 2);
    auto list = encoder->finish();
    FACET_ASSERT_OK(list);
    FACET_ASSERT_OK(device().submit(list.value()));
    auto texels = device().readTexture(image.value());
    FACET_ASSERT_OK(texels);
    for (uint32_t y = 0; y < 16; ++y)
        for (uint32_t x = 0; x < 16; ++x) {
            const uint8_t* p = &texels.value()[(y * 16 + x) * 4];
            ASSERT_EQ(p[0], uint8_t(x * 17)) << x << "," << y;
            ASSERT_EQ(p[1], uint8_t(y * 17)) << x << "," << y;
            ASSERT_EQ(p[3], 255);
        }
}

TEST_P(Compute, TimestampsAreMonotonic) {
    ASSERT_TRUE(device().info().limits.timestamps) << "timestamps are required on every backend";
    auto kernel = ScaleKernel::create(device());
    FACET_ASSERT_OK(kernel);
    constexpr uint32_t kCount = 1 << 16;
    auto in = device().createBuffer({kCount * 4, BufferUsage::Storage, MemoryLocation::DeviceLocal, "in"});
    auto out = device().createBuffer({kCount * 4, BufferUsage::Storage, MemoryLocation::DeviceLocal, "out"});
    FACET_ASSERT_OK(in);
    FACET_ASSERT_OK(out);
    auto block = kernel.value().block(device(), 1.0f, 1.0f, kCount, in.value(), out.value());
    FACET_ASSERT_OK(block);
    auto pool = device().createQueryPool(4);
    FACET_ASSERT_OK(pool);

    for (int round = 0; round < 2; ++round) {  // slots become writable again after each read
        auto encoder = device().createCommandEncoder();
        encoder->writeTimestamp(pool.value(), 0);
        encoder->setPipeline(kernel.value().pipeline);
        encoder->setBlock(0, block.value());
        encoder->dispatch(kCount / 64);
        encoder->writeTimestamp(pool.value(), 1);
        encoder->dispatch(kCount / 64);
        encoder->writeTimestamp(pool.value(), 2);
        auto list = encoder->finish();
        FACET_ASSERT_OK(list);
        FACET_ASSERT_OK(device().submit(list.value()));
        auto times = device().readTimestamps(pool.value(), 0, 3);
        FACET_ASSERT_OK(times);
        const std::vector<uint64_t>& t = times.value();
        EXPECT_GT(t[0], 0u);
        EXPECT_LE(t[0], t[1]);
        EXPECT_LE(t[1], t[2]);
        EXPECT_LT(t[2] - t[0], 60ull * 1000 * 1000 * 1000) << "more than a minute between timestamps";
    }
}

FACET_GPU_TEST_SUITE(Compute);

}  // namespace
}  // namespace facet::test
