// Creating and destroying many objects leaks nothing Facet owns. Run under LeakSanitizer (this executable is
// always built with it; Mesa's own leaks are suppressed by tests/lsan.supp); the device's live-object count
// must return to where it started, and the Vulkan validation layer reports any API object left alive when the
// device is destroyed.
#include "GpuTest.h"

namespace facet::test {
namespace {

using namespace rhi;

class Lifetime : public GpuTest {};

TEST_P(Lifetime, TenThousandBuffersAndAThousandBlocks) {
    const int64_t baseline = device().liveObjectCount();
    const MemoryLocation locations[3] = {MemoryLocation::DeviceLocal, MemoryLocation::HostUpload,
                                         MemoryLocation::HostReadback};
    for (int batch = 0; batch < 10; ++batch) {
        std::vector<Ref<Buffer>> buffers;
        for (int i = 0; i < 1000; ++i) {
            BufferDesc desc{uint64_t(256 + 16 * (i % 64)), BufferUsage::Storage | BufferUsage::Vertex,
                            locations[i % 3], "lifetime"};
            auto buffer = device().createBuffer(desc);
            ASSERT_TRUE(buffer.ok()) << buffer.message();
            buffers.push_back(std::move(buffer.value()));
        }
        EXPECT_EQ(device().liveObjectCount(), baseline + 1000);
    }
    EXPECT_EQ(device().liveObjectCount(), baseline);

    {
        auto layout = device().createBlockLayout(BlockLayoutBuilder("Material", 64)
                                                     .texture("albedo")
                                                     .sampler("samp")
                                                     .storageBuffer("data", false)
                                                     .pair("albedo", "samp")
                                                     .build());
        FACET_ASSERT_OK(layout);
        auto texture = device().createTexture(TextureDesc{});
        auto sampler = device().createSampler(SamplerDesc{});
        auto storage = device().createBuffer({1024, BufferUsage::Storage, MemoryLocation::DeviceLocal, "data"});
        FACET_ASSERT_OK(texture);
        FACET_ASSERT_OK(sampler);
        FACET_ASSERT_OK(storage);
        const int64_t withResources = device().liveObjectCount();
        for (int round = 0; round < 2; ++round) {
            std::vector<Ref<ParameterBlock>> blocks;
            for (int i = 0; i < 500; ++i) {
                auto block = device().createParameterBlock(layout.value());
                FACET_ASSERT_OK(block);
                FACET_ASSERT_OK(block.value()->setUniform(0, float(i)));
                FACET_ASSERT_OK(block.value()->setTexture(0, texture.value()));
                FACET_ASSERT_OK(block.value()->setSampler(1, sampler.value()));
                FACET_ASSERT_OK(block.value()->setStorageBuffer(2, storage.value()));
                FACET_ASSERT_OK(block.value()->commit());
                blocks.push_back(std::move(block.value()));
            }
            EXPECT_EQ(device().liveObjectCount(), withResources + 500);
        }
        EXPECT_EQ(device().liveObjectCount(), withResources);
    }
    EXPECT_EQ(device().liveObjectCount(), baseline);
}

FACET_GPU_TEST_SUITE(Lifetime);

}  // namespace
}  // namespace facet::test
