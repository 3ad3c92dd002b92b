#include "NullDevice.h"

namespace facet::test {

using namespace rhi;

namespace {

struct NullBuffer : Buffer {
    NullBuffer(Device& d, const BufferDesc& desc) : Buffer(d, desc) {
        if (desc.memory != MemoryLocation::DeviceLocal) {
            m_storage.resize(desc.size);
            m_mapped = m_storage.data();
        }
    }
    std::vector<uint8_t> m_storage;
};
struct NullTexture : Texture {
    NullTexture(Device& d, const TextureDesc& desc) : Texture(d, desc) {}
};
struct NullSampler : Sampler {
    NullSampler(Device& d, const SamplerDesc& desc) : Sampler(d, desc) {}
};
struct NullQueryPool : QueryPool {
    NullQueryPool(Device& d, uint32_t count) : QueryPool(d, count) {}
};
struct NullLayout : BlockLayout {
    NullLayout(Device& d, const BlockLayoutDesc& desc) : BlockLayout(d, desc) {}
};
struct NullProgram : ShaderProgram {
    NullProgram(Device& d, const ProgramDesc& desc) : ShaderProgram(d, desc) {}
};
struct NullPipeline : Pipeline {
    NullPipeline(Device& d, const GraphicsPipelineDesc& desc) : Pipeline(d, desc) {}
    NullPipeline(Device& d, const ComputePipelineDesc& desc) : Pipeline(d, desc) {}
};
struct NullBlock : ParameterBlock {
    NullBlock(NullDevice& d, Ref<BlockLayout> layout) : ParameterBlock(d, std::move(layout)), m_null(d) {}
    Status commitImpl() override {
        ++m_null.commitCount;
        return {};
    }
    NullDevice& m_null;
};
struct NullList : CommandList {
    explicit NullList(Device& d) : CommandList(d) {}
};

struct NullEncoder : CommandEncoder {
    NullEncoder(NullDevice& d) : CommandEncoder(d), m_null(d) {}
    void beginRenderPassImpl(const RenderPassDesc&, uint32_t, uint32_t) override {}
    void endRenderPassImpl() override {}
    void setViewportImpl(const Viewport&) override {}
    void setScissorImpl(int32_t, int32_t, uint32_t, uint32_t) override {}
    void setPipelineImpl(Pipeline&) override {}
    void setBlockImpl(uint32_t, ParameterBlock&) override { ++m_null.bindCount; }
    void setVertexBufferImpl(uint32_t, Buffer&, uint64_t) override {}
    void setIndexBufferImpl(Buffer&, IndexFormat, uint64_t) override {}
    void drawImpl(uint32_t, uint32_t, uint32_t, uint32_t) override {}
    void drawIndexedImpl(uint32_t, uint32_t, uint32_t, int32_t, uint32_t) override {}
    void dispatchImpl(uint32_t, uint32_t, uint32_t) override {}
    void copyBufferImpl(Buffer&, uint64_t, Buffer&, uint64_t, uint64_t) override {}
    void copyTextureToBufferImpl(Texture&, uint32_t, uint32_t, Buffer&, uint64_t) override {}
    void writeTimestampImpl(QueryPool&, uint32_t) override {}
    Result<Ref<CommandList>> finishImpl() override { return Ref<CommandList>(std::make_shared<NullList>(m_device)); }
    NullDevice& m_null;
};

DeviceDesc nullDesc() {
    DeviceDesc desc;
    desc.backend = Backend::Vulkan;  // the neutral layer only looks at the backend for SPIR-V vs GLSL checks
    return desc;
}

}  // namespace

NullDevice::NullDevice() : Device(nullDesc()) {
    m_info.deviceName = "null";
    m_info.apiVersion = "none";
    DeviceLimits& l = m_info.limits;
    l.maxTextureSize2D = l.maxTextureSizeCube = 4096;
    l.maxUniformBufferRange = 65536;
    l.maxStorageBufferRange = 1u << 30;
    l.uniformBufferOffsetAlignment = 256;
    l.storageBufferOffsetAlignment = 16;
    l.maxBoundBlocks = 8;
    l.timestamps = true;
}

NullDevice::~NullDevice() {
    (void)waitIdle();
    releaseFinishedWork();
}

Result<Ref<Buffer>> NullDevice::createBufferImpl(const BufferDesc& desc, const void*) {
    return Ref<Buffer>(std::make_shared<NullBuffer>(*this, desc));
}
Result<Ref<Texture>> NullDevice::createTextureImpl(const TextureDesc& desc) {
    return Ref<Texture>(std::make_shared<NullTexture>(*this, desc));
}
Result<Ref<Sampler>> NullDevice::createSamplerImpl(const SamplerDesc& desc) {
    return Ref<Sampler>(std::make_shared<NullSampler>(*this, desc));
}
Result<Ref<QueryPool>> NullDevice::createQueryPoolImpl(uint32_t count) {
    return Ref<QueryPool>(std::make_shared<NullQueryPool>(*this, count));
}
Result<Ref<BlockLayout>> NullDevice::createBlockLayoutImpl(const BlockLayoutDesc& desc) {
    return Ref<BlockLayout>(std::make_shared<NullLayout>(*this, desc));
}
Result<Ref<ParameterBlock>> NullDevice::createParameterBlockImpl(const Ref<BlockLayout>& layout) {
    return Ref<ParameterBlock>(std::make_shared<NullBlock>(*this, layout));
}
Result<Ref<ShaderProgram>> NullDevice::createProgramImpl(const ProgramDesc& desc) {
    return Ref<ShaderProgram>(std::make_shared<NullProgram>(*this, desc));
}
Result<Ref<Pipeline>> NullDevice::createGraphicsPipelineImpl(const GraphicsPipelineDesc& desc) {
    return Ref<Pipeline>(std::make_shared<NullPipeline>(*this, desc));
}
Result<Ref<Pipeline>> NullDevice::createComputePipelineImpl(const ComputePipelineDesc& desc) {
    return Ref<Pipeline>(std::make_shared<NullPipeline>(*this, desc));
}
std::unique_ptr<CommandEncoder> NullDevice::createCommandEncoderImpl() { return std::make_unique<NullEncoder>(*this); }

}  // namespace facet::test
