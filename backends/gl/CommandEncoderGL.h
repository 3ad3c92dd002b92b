#pragma once
// Records the neutral commands (already validated by CommandEncoder) into a CommandListGL stream.
#include <vector>

#include "CommandListGL.h"
#include "DeviceGL.h"
#include "facet/rhi/CommandEncoder.h"

namespace facet::rhi::gl {

class CommandEncoderGL final : public CommandEncoder {
public:
    explicit CommandEncoderGL(DeviceGL& device) : CommandEncoder(device) {
        m_commands.reserve(device.commandReserveHint());
    }

protected:
    void beginRenderPassImpl(const RenderPassDesc& desc, uint32_t width, uint32_t height) override;
    void endRenderPassImpl() override;
    void setViewportImpl(const Viewport& viewport) override;
    void setScissorImpl(int32_t x, int32_t y, uint32_t width, uint32_t height) override;
    void setPipelineImpl(Pipeline& pipeline) override;
    void setBlockImpl(uint32_t index, ParameterBlock& block) override;
    void setVertexBufferImpl(uint32_t slot, Buffer& buffer, uint64_t offset) override;
    void setIndexBufferImpl(Buffer& buffer, IndexFormat format, uint64_t offset) override;
    void drawImpl(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex, uint32_t firstInstance) override;
    void drawIndexedImpl(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex, int32_t vertexOffset,
                         uint32_t firstInstance) override;
    void dispatchImpl(uint32_t x, uint32_t y, uint32_t z) override;
    void copyBufferImpl(Buffer& source, uint64_t sourceOffset, Buffer& destination, uint64_t destinationOffset,
                        uint64_t size) override;
    void copyTextureToBufferImpl(Texture& source, uint32_t mipLevel, uint32_t layer, Buffer& destination,
                                 uint64_t destinationOffset) override;
    void writeTimestampImpl(QueryPool& pool, uint32_t index) override;
    Result<Ref<CommandList>> finishImpl() override;

private:
    Cmd& push(CmdOp op) {
        Cmd& cmd = m_commands.emplace_back();
        cmd.op = op;
        return cmd;
    }
    std::vector<Cmd> m_commands;
    std::vector<PassGL> m_passes;
};

}  // namespace facet::rhi::gl
