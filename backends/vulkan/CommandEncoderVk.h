#pragma once
// CommandEncoderVk records straight into a VkCommandBuffer; CommandListVk owns the finished buffer and hands
// it back to the device when it dies.
//
// Blocks are bound lazily: setBlock only stores the set and marks it dirty; the next draw or dispatch binds
// the dirty sets of the current program, one vkCmdBindDescriptorSets per contiguous run. The per-draw path
// touches only fixed-size arrays.
#include <vulkan/vulkan.h>

#include <vector>

#include "facet/rhi/CommandEncoder.h"

namespace facet::rhi::vk {

class DeviceVk;
class ParameterBlockVk;
class TextureVk;

class CommandListVk final : public CommandList {
public:
    CommandListVk(DeviceVk& device, VkCommandBuffer cmd);
    ~CommandListVk() override;
    VkCommandBuffer commandBuffer() const { return m_cmd; }

private:
    DeviceVk& m_deviceVk;
    VkCommandBuffer m_cmd;
};

class CommandEncoderVk final : public CommandEncoder {
public:
    /// cmd may be null when no command buffer could be had; the encoder then fails with `error`.
    CommandEncoderVk(DeviceVk& device, VkCommandBuffer cmd, const std::string& error);
    ~CommandEncoderVk() override;

protected:
    void beginRenderPassImpl(const RenderPassDesc& desc, uint32_t width, uint32_t height) override;
    void endRenderPassImpl() override;
    void setViewportImpl(const Viewport& viewport) override;
    void setScissorImpl(int32_t x, int32_t y, uint32_t width, uint32_t height) override;
    void setPipelineImpl(Pipeline& pipeline) override;
    void setBlockImpl(uint32_t index, ParameterBlock& block) override;
    void setVertexBufferImpl(uint32_t slot, Buffer& buffer, uint64_t offset) override;
    void setIndexBufferImpl(Buffer& buffer, IndexFormat format, uint64_t offset) override;
    void drawImpl(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
                  uint32_t firstInstance) override;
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
    void bindDirtySets();
    /// A full memory barrier unless the previous command already ended with one.
    void barrierIfNeeded();

    struct PassAttachment {
        TextureVk* texture = nullptr;  // kept alive by the neutral encoder
        uint32_t mip = 0, layer = 0;
    };

    DeviceVk& m_deviceVk;
    VkCommandBuffer m_cmd;

    VkPipelineLayout m_layout = VK_NULL_HANDLE;
    VkPipelineBindPoint m_bindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    uint32_t m_programMask = 0;  // blocks the current pipeline's program declares
    uint32_t m_boundMask = 0;    // indices with a set in m_sets
    uint32_t m_dirtyMask = 0;    // sets not yet bound for the current layout and bind point
    VkDescriptorSet m_sets[kMaxBlocks] = {};

    PassAttachment m_passAttachments[kMaxColorAttachments + 1];
    uint32_t m_passAttachmentCount = 0;
    bool m_lastWasBarrier = false;

};

}  // namespace facet::rhi::vk
