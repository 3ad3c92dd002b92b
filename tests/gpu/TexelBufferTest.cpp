// Texel buffers on every backend (Buffer<T> / RWBuffer<T>: Vulkan uniform and storage texel buffers through
// buffer views, GL buffer textures on a texture unit and an image unit): a compute shader reads RGBA32Float
// texels and writes R32Uint ones, read back from the buffer; setTexelBuffer refuses what no backend can bind.
#include <cstring>

#include "GpuTest.h"

namespace facet::test {
namespace {

using namespace rhi;

class TexelBuffers : public GpuTest {};

const char* kTexelShader = R"(#version 450
layout(local_size_x = 16) in;
layout(std140, BIND(0, 0, 0)) uniform Params { uint bias; } params;
layout(BIND(0, 1, 0)) uniform samplerBuffer source;
layout(r32ui, BIND(0, 2, 0)) uniform uimageBuffer target;
void main() {
    int i = int(gl_GlobalInvocationID.x);
    vec4 v = texelFetch(source, i);
    uint before = imageLoad(target, i).x;
    imageStore(target, i, uvec4(uint(v.x * 2.0 + v.w) + before * 1000u + params.bias, 0u, 0u, 0u));
}
)";

TEST_P(TexelBuffers, ReadAndWriteThroughFormats) {
    constexpr uint32_t kCount = 16;
    auto layout = device().createBlockLayout(
        BlockLayoutBuilder("Texels", 16).texelBuffer("source").texelBuffer("target", true).build());
    FACET_ASSERT_OK(layout);
    auto program = makeProgram(device(), {{ShaderStage::Compute, kTexelShader}}, {layout.value()}, "texels");
    FACET_ASSERT_OK(program);
    auto pipeline = device().createComputePipeline({program.value(), "texels"});
    FACET_ASSERT_OK(pipeline);

    std::vector<float> source(kCount * 4);
    for (uint32_t i = 0; i < kCount; ++i) {
        source[i * 4 + 0] = float(i);
        source[i * 4 + 3] = 3.0f;
    }
    std::vector<uint32_t> target(kCount, 7u);
    auto in = device().createBuffer({source.size() * 4, BufferUsage::Storage, MemoryLocation::DeviceLocal, "source"},
                                    source.data());
    auto out = device().createBuffer(
        {target.size() * 4, BufferUsage::Storage | BufferUsage::CopySource, MemoryLocation::DeviceLocal, "target"},
        target.data());
    FACET_ASSERT_OK(in);
    FACET_ASSERT_OK(out);
    auto block = device().createParameterBlock(layout.value());
    FACET_ASSERT_OK(block);
    FACET_ASSERT_OK(block.value()->setUniform(0, kCount));
    FACET_ASSERT_OK(block.value()->setTexelBuffer(0, in.value(), Format::RGBA32Float));
    FACET_ASSERT_OK(block.value()->setTexelBuffer(1, out.value(), Format::R32Uint));
    FACET_ASSERT_OK(block.value()->commit());

    auto encoder = device().createCommandEncoder();
    encoder->setPipeline(pipeline.value());
    encoder->setBlock(0, block.value());
    encoder->dispatch(1);
    auto list = encoder->finish();
    FACET_ASSERT_OK(list);
    FACET_ASSERT_OK(device().submit(list.value()));
    FACET_ASSERT_OK(device().waitIdle());
    auto words = device().readBuffer(out.value(), 0, kCount * 4);
    FACET_ASSERT_OK(words);
    for (uint32_t i = 0; i < kCount; ++i) {
        uint32_t w;
        std::memcpy(&w, words.value().data() + i * 4, 4);
        EXPECT_EQ(w, i * 2 + 3 + 7000 + kCount) << "texel " << i;
    }

    // Rebinding the output as a range of its first half in another commit: a new view (Vulkan) or a new
    // buffer range (GL), read by a list recorded again.
    FACET_ASSERT_OK(block.value()->setTexelBuffer(1, out.value(), Format::R32Uint, 0, kCount * 2));
    FACET_ASSERT_OK(block.value()->commit());
    auto again = device().createCommandEncoder();
    again->setPipeline(pipeline.value());
    again->setBlock(0, block.value());
    again->dispatch(1);
    auto list2 = again->finish();
    FACET_ASSERT_OK(list2);
    FACET_ASSERT_OK(device().submit(list2.value()));
    FACET_ASSERT_OK(device().waitIdle());
    auto words2 = device().readBuffer(out.value(), 0, kCount * 4);
    FACET_ASSERT_OK(words2);
    uint32_t first, last;
    std::memcpy(&first, words2.value().data(), 4);
    std::memcpy(&last, words2.value().data() + (kCount - 1) * 4, 4);
    // Texel 0 was 7016 and is now 3 + 7016000 + 16; the last texel is outside the bound range (unchanged: an
    // out-of-range imageStore is dropped on every backend).
    EXPECT_EQ(first, 3u + (3u + 7000u + kCount) * 1000u + kCount);
    EXPECT_EQ(last, (kCount - 1) * 2 + 3 + 7000 + kCount);
}

TEST_P(TexelBuffers, SetTexelBufferRefusesWhatNoBackendBinds) {
    auto layout = device().createBlockLayout(
        BlockLayoutBuilder("Texels").texelBuffer("source").storageBuffer("plain").build());
    FACET_ASSERT_OK(layout);
    auto block = device().createParameterBlock(layout.value());
    FACET_ASSERT_OK(block);
    auto buffer = device().createBuffer({64, BufferUsage::Storage, MemoryLocation::DeviceLocal, "texels"});
    auto uniform = device().createBuffer({64, BufferUsage::Uniform, MemoryLocation::DeviceLocal, "uniform"});
    FACET_ASSERT_OK(buffer);
    FACET_ASSERT_OK(uniform);
    Status depth = block.value()->setTexelBuffer(0, buffer.value(), Format::Depth32Float);
    EXPECT_NE(depth.message().find("is not a texel buffer format"), std::string::npos) << depth.message();
    Status partial = block.value()->setTexelBuffer(0, buffer.value(), Format::RGBA32Float, 0, 40);
    EXPECT_NE(partial.message().find("not a whole number of RGBA32Float texels"), std::string::npos)
        << partial.message();
    Status plain = block.value()->setTexelBuffer(1, buffer.value(), Format::R32Uint);
    EXPECT_NE(plain.message().find("holds a storage buffer, not a uniform texel buffer"), std::string::npos)
        << plain.message();
    Status usage = block.value()->setTexelBuffer(0, uniform.value(), Format::R32Uint);
    EXPECT_NE(usage.message().find("was not created with Storage usage"), std::string::npos) << usage.message();
    Status unset = block.value()->commit();
    EXPECT_FALSE(unset.ok());
}

FACET_GPU_TEST_SUITE(TexelBuffers);

}  // namespace
}  // namespace facet::test
