#include "CommandEncoderVk.h"


#include "BufferVk.h"
#include "DeviceVk.h"
#include "ParameterBlockVk.h"
#include "PipelineVk.h"
#include "QueryPoolVk.h"
#include "TextureVk.h"

namespace facet::rhi::vk {

namespace {
void pipelineBarrier(VkCommandBuffer cmd, const VkMemoryBarrier2* memory, const VkImageMemoryBarrier2* images,
                     uint32_t imageCount) {
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = memory ? 1 : 0;
    dep.pMemoryBarriers = memory;
    dep.imageMemoryBarrierCount = imageCount;
    dep.pImageMemoryBarriers = images;
    vkCmdPipelineBarrier2(cmd, &dep);
}
}  // namespace

CommandListVk::CommandListVk(DeviceVk& device, VkCommandBuffer cmd)
    : CommandList(device), m_deviceVk(device), m_cmd(cmd) {}

CommandListVk::~CommandListVk() { m_deviceVk.recycleCommandBuffer(m_cmd); }

CommandEncoderVk::CommandEncoderVk(DeviceVk& device, VkCommandBuffer cmd, const std::string& error)
    : CommandEncoder(device), m_deviceVk(device), m_cmd(cmd) {
    if (!cmd) fail("createCommandEncoder", error);
}

CommandEncoderVk::~CommandEncoderVk() {
    // Still holding the buffer means finish() was not reached or failed: it is discarded, never submitted.
    if (m_cmd) m_deviceVk.recycleCommandBuffer(m_cmd);
}

void CommandEncoderVk::barrierIfNeeded() {
    if (!m_lastWasBarrier) cmdFullBarrier(m_cmd);
}

void CommandEncoderVk::beginRenderPassImpl(const RenderPassDesc& desc, uint32_t width, uint32_t height) {
    VkImageMemoryBarrier2 barriers[kMaxColorAttachments + 1];
    VkRenderingAttachmentInfo colors[kMaxColorAttachments];
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    m_passAttachmentCount = 0;
    for (size_t i = 0; i < desc.colors.size(); ++i) {
        const ColorAttachment& c = desc.colors[i];
        auto* texture = static_cast<TextureVk*>(c.texture.get());
        // Contents that will be cleared or discarded need not survive the transition.
        VkImageLayout from = c.load == LoadOp::Load ? texture->restingLayout() : VK_IMAGE_LAYOUT_UNDEFINED;
        barriers[m_passAttachmentCount] = texture->attachmentBarrier(c.mipLevel, c.layer, from, false);
        m_passAttachments[m_passAttachmentCount++] = {texture, c.mipLevel, c.layer};
        VkRenderingAttachmentInfo& a = colors[i];
        a = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        a.imageView = texture->attachmentView(c.mipLevel, c.layer);
        a.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        a.loadOp = toVkLoadOp(c.load);
        a.storeOp = toVkStoreOp(c.store);
        if (texture->desc().format == Format::R32Uint) {
            for (int k = 0; k < 4; ++k) a.clearValue.color.uint32[k] = uint32_t(c.clearColor[k]);
        } else {
            for (int k = 0; k < 4; ++k) a.clearValue.color.float32[k] = c.clearColor[k];
        }
    }
    if (desc.depth) {
        auto* texture = static_cast<TextureVk*>(desc.depth->texture.get());
        VkImageLayout from = desc.depth->load == LoadOp::Load ? texture->restingLayout() : VK_IMAGE_LAYOUT_UNDEFINED;
        barriers[m_passAttachmentCount] = texture->attachmentBarrier(0, 0, from, false);
        m_passAttachments[m_passAttachmentCount++] = {texture, 0, 0};
        depth.imageView = texture->attachmentView(0, 0);
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
        depth.loadOp = toVkLoadOp(desc.depth->load);
        depth.storeOp = toVkStoreOp(desc.depth->store);
        depth.clearValue.depthStencil = {desc.depth->clearDepth, 0};
    }
    // The memory barrier makes storage-buffer and other writes of earlier commands visible to the pass.
    VkMemoryBarrier2 memory = fullMemoryBarrier();
    pipelineBarrier(m_cmd, &memory, barriers, m_passAttachmentCount);

    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, {width, height}};
    info.layerCount = 1;
    info.colorAttachmentCount = uint32_t(desc.colors.size());
    info.pColorAttachments = colors;
    info.pDepthAttachment = desc.depth ? &depth : nullptr;
    vkCmdBeginRendering(m_cmd, &info);
    VkViewport viewport{0, 0, float(width), float(height), 0, 1};
    VkRect2D scissor{{0, 0}, {width, height}};
    vkCmdSetViewport(m_cmd, 0, 1, &viewport);
    vkCmdSetScissor(m_cmd, 0, 1, &scissor);
    m_lastWasBarrier = false;
}

void CommandEncoderVk::endRenderPassImpl() {
    vkCmdEndRendering(m_cmd);
    VkImageMemoryBarrier2 barriers[kMaxColorAttachments + 1];
    for (uint32_t i = 0; i < m_passAttachmentCount; ++i) {
        const PassAttachment& a = m_passAttachments[i];
        barriers[i] = a.texture->attachmentBarrier(a.mip, a.layer, a.texture->attachmentLayout(), true);
    }
    pipelineBarrier(m_cmd, nullptr, barriers, m_passAttachmentCount);
    m_passAttachmentCount = 0;
    m_lastWasBarrier = false;  // image barriers only: buffer writes of the pass still need one
}

void CommandEncoderVk::setViewportImpl(const Viewport& v) {
    VkViewport viewport{v.x, v.y, v.width, v.height, v.minDepth, v.maxDepth};
    vkCmdSetViewport(m_cmd, 0, 1, &viewport);
}

void CommandEncoderVk::setScissorImpl(int32_t x, int32_t y, uint32_t width, uint32_t height) {
    VkRect2D scissor{{x, y}, {width, height}};
    vkCmdSetScissor(m_cmd, 0, 1, &scissor);
}

void CommandEncoderVk::setPipelineImpl(Pipeline& pipeline) {
    auto& p = static_cast<PipelineVk&>(pipeline);
    vkCmdBindPipeline(m_cmd, p.bindPoint(), p.handle());
    if (p.layout() != m_layout || p.bindPoint() != m_bindPoint) {
        m_layout = p.layout();
        m_bindPoint = p.bindPoint();
        m_dirtyMask = m_boundMask;
    }
    m_programMask = p.blockMask();
}

void CommandEncoderVk::setBlockImpl(uint32_t index, ParameterBlock& block) {
    auto& b = static_cast<ParameterBlockVk&>(block);
    m_sets[index] = b.descriptorSet();
    m_boundMask |= 1u << index;
    m_dirtyMask |= 1u << index;
}

void CommandEncoderVk::bindDirtySets() {
    uint32_t mask = m_dirtyMask & m_programMask;
    m_dirtyMask &= ~mask;
    while (mask) {
        uint32_t first = uint32_t(__builtin_ctz(mask));
        uint32_t run = uint32_t(__builtin_ctz(~(mask >> first)));
        vkCmdBindDescriptorSets(m_cmd, m_bindPoint, m_layout, first, run, &m_sets[first], 0, nullptr);
        mask &= ~(((1u << run) - 1) << first);
    }
}

void CommandEncoderVk::setVertexBufferImpl(uint32_t slot, Buffer& buffer, uint64_t offset) {
    VkBuffer handle = static_cast<BufferVk&>(buffer).handle();
    VkDeviceSize vkOffset = offset;
    vkCmdBindVertexBuffers(m_cmd, slot, 1, &handle, &vkOffset);
}

void CommandEncoderVk::setIndexBufferImpl(Buffer& buffer, IndexFormat format, uint64_t offset) {
    vkCmdBindIndexBuffer(m_cmd, static_cast<BufferVk&>(buffer).handle(), offset, toVkIndexType(format));
}

void CommandEncoderVk::drawImpl(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
                                uint32_t firstInstance) {
    if (m_dirtyMask & m_programMask) bindDirtySets();
    vkCmdDraw(m_cmd, vertexCount, instanceCount, firstVertex, firstInstance);
}

void CommandEncoderVk::drawIndexedImpl(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex,
                                       int32_t vertexOffset, uint32_t firstInstance) {
    if (m_dirtyMask & m_programMask) bindDirtySets();
    vkCmdDrawIndexed(m_cmd, indexCount, instanceCount, firstIndex, vertexOffset, firstInstance);
}

void CommandEncoderVk::dispatchImpl(uint32_t x, uint32_t y, uint32_t z) {
    if (m_dirtyMask & m_programMask) bindDirtySets();
    // Before: earlier writes (uploads, passes, other dispatches) reach the shader. After: its writes reach
    // whatever comes next, including the host once the list completes.
    barrierIfNeeded();
    vkCmdDispatch(m_cmd, x, y, z);
    cmdFullBarrier(m_cmd);
    m_lastWasBarrier = true;
}

void CommandEncoderVk::copyBufferImpl(Buffer& source, uint64_t sourceOffset, Buffer& destination,
                                      uint64_t destinationOffset, uint64_t size) {
    barrierIfNeeded();
    VkBufferCopy region{sourceOffset, destinationOffset, size};
    vkCmdCopyBuffer(m_cmd, static_cast<BufferVk&>(source).handle(), static_cast<BufferVk&>(destination).handle(), 1,
                    &region);
    cmdFullBarrier(m_cmd);
    m_lastWasBarrier = true;
}

void CommandEncoderVk::copyTextureToBufferImpl(Texture& source, uint32_t mipLevel, uint32_t layer, Buffer& destination,
                                               uint64_t destinationOffset) {
    auto& texture = static_cast<TextureVk&>(source);
    VkMemoryBarrier2 memory = fullMemoryBarrier();
    VkImageMemoryBarrier2 toTransfer =
        texture.barrier(mipLevel, layer, texture.restingLayout(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    pipelineBarrier(m_cmd, &memory, &toTransfer, 1);
    VkBufferImageCopy region{};
    region.bufferOffset = destinationOffset;  // row length 0: rows tightly packed
    region.imageSubresource = {texture.aspect(), mipLevel, layer, 1};
    region.imageExtent = {texture.mipWidth(mipLevel), texture.mipHeight(mipLevel), 1};
    vkCmdCopyImageToBuffer(m_cmd, texture.image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           static_cast<BufferVk&>(destination).handle(), 1, &region);
    VkImageMemoryBarrier2 back =
        texture.barrier(mipLevel, layer, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, texture.restingLayout());
    pipelineBarrier(m_cmd, &memory, &back, 1);
    m_lastWasBarrier = true;
}

void CommandEncoderVk::writeTimestampImpl(QueryPool& pool, uint32_t index) {
    vkCmdWriteTimestamp2(m_cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, static_cast<QueryPoolVk&>(pool).handle(),
                         index);
}

Result<Ref<CommandList>> CommandEncoderVk::finishImpl() {
    // Device writes become visible to the host (mapped readback buffers) once the list's serial completes.
    VkMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    toHost.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    toHost.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
    toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    pipelineBarrier(m_cmd, &toHost, nullptr, 0);
    VkResult result = vkEndCommandBuffer(m_cmd);
    if (result != VK_SUCCESS) return vkError("finish", "vkEndCommandBuffer", result);
    auto list = std::make_shared<CommandListVk>(m_deviceVk, m_cmd);
    m_cmd = VK_NULL_HANDLE;
    return Ref<CommandList>(std::move(list));
}

}  // namespace facet::rhi::vk
