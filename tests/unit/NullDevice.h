#pragma once
// A Device whose backend does nothing: it lets unit tests exercise the neutral RHI layer (validation,
// deduplication, submission bookkeeping) without a GPU, and lets a test decide when submissions complete.
#include "facet/rhi/Rhi.h"

namespace facet::test {

class NullDevice final : public rhi::Device {
public:
    NullDevice();
    ~NullDevice() override;
    /// Submissions complete only when the test says so (or a wait asks for them).
    void completeUpTo(uint64_t serial) { m_gpuDone = serial; }
    uint32_t bindCount = 0;  // setBlockImpl calls, to check that redundant binds are filtered
    uint32_t commitCount = 0;

protected:
    Result<rhi::Ref<rhi::Buffer>> createBufferImpl(const rhi::BufferDesc& desc, const void*) override;
    Result<rhi::Ref<rhi::Texture>> createTextureImpl(const rhi::TextureDesc& desc) override;
    Result<rhi::Ref<rhi::Sampler>> createSamplerImpl(const rhi::SamplerDesc& desc) override;
    Result<rhi::Ref<rhi::QueryPool>> createQueryPoolImpl(uint32_t count) override;
    Result<rhi::Ref<rhi::BlockLayout>> createBlockLayoutImpl(const rhi::BlockLayoutDesc& desc) override;
    Result<rhi::Ref<rhi::ParameterBlock>> createParameterBlockImpl(const rhi::Ref<rhi::BlockLayout>& layout) override;
    Result<rhi::Ref<rhi::ShaderProgram>> createProgramImpl(const rhi::ProgramDesc& desc) override;
    Result<rhi::Ref<rhi::Pipeline>> createGraphicsPipelineImpl(const rhi::GraphicsPipelineDesc& desc) override;
    Result<rhi::Ref<rhi::Pipeline>> createComputePipelineImpl(const rhi::ComputePipelineDesc& desc) override;
    std::unique_ptr<rhi::CommandEncoder> createCommandEncoderImpl() override;
    Status writeBufferImpl(rhi::Buffer&, uint64_t, const void*, uint64_t) override { return {}; }
    Status readBufferImpl(rhi::Buffer&, uint64_t, uint64_t, uint8_t*) override { return {}; }
    Status writeTextureImpl(rhi::Texture&, uint32_t, uint32_t, const void*) override { return {}; }
    Status readTextureImpl(rhi::Texture&, uint32_t, uint32_t, uint8_t*) override { return {}; }
    Status readTimestampsImpl(rhi::QueryPool&, uint32_t, uint32_t, uint64_t*) override { return {}; }
    Status submitImpl(rhi::CommandList&, uint64_t) override { return {}; }
    Status waitImpl(uint64_t serial) override {
        if (serial > m_gpuDone) m_gpuDone = serial;
        return {};
    }
    uint64_t pollCompletedSerialImpl() override { return m_gpuDone; }
    Status presentImpl(rhi::Texture&) override { return makeError("null device has no window"); }

private:
    uint64_t m_gpuDone = 0;
};

}  // namespace facet::test
