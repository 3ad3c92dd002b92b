// DeviceVk object creation and the synchronous transfers (writeBuffer, readBuffer, writeTexture,
// readTexture, readTimestamps). The neutral layer has already checked arguments and waited for idle.
#include <algorithm>
#include <cstring>

#include "BlockLayoutVk.h"
#include "BufferVk.h"
#include "DeviceVk.h"
#include "ParameterBlockVk.h"
#include "PipelineVk.h"
#include "ProgramVk.h"
#include "QueryPoolVk.h"
#include "TextureVk.h"

namespace facet::rhi::vk {

namespace {
// Staging buffers above this size are released after use rather than kept for the next transfer.
constexpr uint64_t kKeptStagingSize = 64ull << 20;

template <class Base, class T>
Result<Ref<Base>> finishCreate(std::shared_ptr<T> object, Status status) {
    if (!status.ok()) return status.error();
    return Ref<Base>(std::move(object));
}

void copyBarrier(VkCommandBuffer cmd, const VkImageMemoryBarrier2* image) {
    VkMemoryBarrier2 memory = fullMemoryBarrier();
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &memory;
    dep.imageMemoryBarrierCount = image ? 1 : 0;
    dep.pImageMemoryBarriers = image;
    vkCmdPipelineBarrier2(cmd, &dep);
}
}  // namespace

Result<Ref<Buffer>> DeviceVk::createBufferImpl(const BufferDesc& desc, const void* initialData) {
    auto buffer = std::make_shared<BufferVk>(*this, desc);
    FACET_TRY(buffer->init());
    if (initialData) FACET_TRY(writeBufferImpl(*buffer, 0, initialData, desc.size));
    return Ref<Buffer>(std::move(buffer));
}

Result<Ref<Texture>> DeviceVk::createTextureImpl(const TextureDesc& desc) {
    auto texture = std::make_shared<TextureVk>(*this, desc);
    return finishCreate<Texture>(texture, texture->init());
}

Result<Ref<Sampler>> DeviceVk::createSamplerImpl(const SamplerDesc& desc) {
    auto sampler = std::make_shared<SamplerVk>(*this, desc);
    return finishCreate<Sampler>(sampler, sampler->init());
}

Result<Ref<QueryPool>> DeviceVk::createQueryPoolImpl(uint32_t count) {
    auto pool = std::make_shared<QueryPoolVk>(*this, count);
    return finishCreate<QueryPool>(pool, pool->init());
}

Result<Ref<BlockLayout>> DeviceVk::createBlockLayoutImpl(const BlockLayoutDesc& desc) {
    auto layout = std::make_shared<BlockLayoutVk>(*this, desc);
    return finishCreate<BlockLayout>(layout, layout->init());
}

Result<Ref<ParameterBlock>> DeviceVk::createParameterBlockImpl(const Ref<BlockLayout>& layout) {
    auto block = std::make_shared<ParameterBlockVk>(*this, layout);
    return finishCreate<ParameterBlock>(block, block->init());
}

Result<Ref<ShaderProgram>> DeviceVk::createProgramImpl(const ProgramDesc& desc) {
    auto program = std::make_shared<ProgramVk>(*this, desc);
    return finishCreate<ShaderProgram>(program, program->init());
}

Result<Ref<Pipeline>> DeviceVk::createGraphicsPipelineImpl(const GraphicsPipelineDesc& desc) {
    auto pipeline = std::make_shared<PipelineVk>(*this, desc);
    return finishCreate<Pipeline>(pipeline, pipeline->initGraphics());
}

Result<Ref<Pipeline>> DeviceVk::createComputePipelineImpl(const ComputePipelineDesc& desc) {
    auto pipeline = std::make_shared<PipelineVk>(*this, desc);
    return finishCreate<Pipeline>(pipeline, pipeline->initCompute(desc.label));
}

Result<RawBufferVk*> DeviceVk::stagingBuffer(uint64_t size) {
    if (m_staging.buffer && m_staging.size >= size) return &m_staging;
    destroyRawBuffer(m_device, m_staging);
    uint64_t capacity = std::max<uint64_t>(size, 1u << 20);
    FACET_TRY(createRawHostBuffer(*this, capacity, VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                  "staging buffer", m_staging));
    return &m_staging;
}

Status DeviceVk::writeBufferImpl(Buffer& buffer, uint64_t offset, const void* data, uint64_t size) {
    auto& target = static_cast<BufferVk&>(buffer);
    if (target.hostPointer()) {
        std::memcpy(target.hostPointer() + offset, data, size);
        return {};
    }
    const std::string what = "writeBuffer '" + buffer.desc().label + "'";
    Result<RawBufferVk*> staging = stagingBuffer(size);
    if (!staging.ok()) return staging.error();
    std::memcpy(staging.value()->mapped, data, size);
    Result<VkCommandBuffer> cmd = beginOneShot(what);
    if (!cmd.ok()) return cmd.error();
    copyBarrier(cmd.value(), nullptr);
    VkBufferCopy region{0, offset, size};
    vkCmdCopyBuffer(cmd.value(), staging.value()->buffer, target.handle(), 1, &region);
    Status done = endOneShot(cmd.value(), what);
    if (m_staging.size > kKeptStagingSize) destroyRawBuffer(m_device, m_staging);
    return done;
}

Status DeviceVk::readBufferImpl(Buffer& buffer, uint64_t offset, uint64_t size, uint8_t* out) {
    auto& source = static_cast<BufferVk&>(buffer);
    if (source.hostPointer()) {
        std::memcpy(out, source.hostPointer() + offset, size);
        return {};
    }
    const std::string what = "readBuffer '" + buffer.desc().label + "'";
    Result<RawBufferVk*> staging = stagingBuffer(size);
    if (!staging.ok()) return staging.error();
    Result<VkCommandBuffer> cmd = beginOneShot(what);
    if (!cmd.ok()) return cmd.error();
    copyBarrier(cmd.value(), nullptr);
    VkBufferCopy region{offset, 0, size};
    vkCmdCopyBuffer(cmd.value(), source.handle(), staging.value()->buffer, 1, &region);
    Status done = endOneShot(cmd.value(), what);
    if (done.ok()) std::memcpy(out, staging.value()->mapped, size);
    if (m_staging.size > kKeptStagingSize) destroyRawBuffer(m_device, m_staging);
    return done;
}

Status DeviceVk::writeTextureImpl(Texture& texture, uint32_t mipLevel, uint32_t layer, const void* data) {
    auto& target = static_cast<TextureVk&>(texture);
    const std::string what = "writeTexture '" + texture.desc().label + "'";
    uint64_t size = uint64_t(target.mipWidth(mipLevel)) * target.mipHeight(mipLevel) * formatTexelSize(target.desc().format);
    Result<RawBufferVk*> staging = stagingBuffer(size);
    if (!staging.ok()) return staging.error();
    std::memcpy(staging.value()->mapped, data, size);
    Result<VkCommandBuffer> cmd = beginOneShot(what);
    if (!cmd.ok()) return cmd.error();
    // The whole subresource is replaced, so its old contents need not survive the transition.
    VkImageMemoryBarrier2 toCopy =
        target.barrier(mipLevel, layer, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    copyBarrier(cmd.value(), &toCopy);
    VkBufferImageCopy region{};
    region.imageSubresource = {target.aspect(), mipLevel, layer, 1};
    region.imageExtent = {target.mipWidth(mipLevel), target.mipHeight(mipLevel), 1};
    vkCmdCopyBufferToImage(cmd.value(), staging.value()->buffer, target.image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           1, &region);
    VkImageMemoryBarrier2 back =
        target.barrier(mipLevel, layer, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, target.restingLayout());
    copyBarrier(cmd.value(), &back);
    Status done = endOneShot(cmd.value(), what);
    if (m_staging.size > kKeptStagingSize) destroyRawBuffer(m_device, m_staging);
    return done;
}

Status DeviceVk::readTextureImpl(Texture& texture, uint32_t mipLevel, uint32_t layer, uint8_t* out) {
    auto& source = static_cast<TextureVk&>(texture);
    const std::string what = "readTexture '" + texture.desc().label + "'";
    uint64_t size = uint64_t(source.mipWidth(mipLevel)) * source.mipHeight(mipLevel) * formatTexelSize(source.desc().format);
    Result<RawBufferVk*> staging = stagingBuffer(size);
    if (!staging.ok()) return staging.error();
    Result<VkCommandBuffer> cmd = beginOneShot(what);
    if (!cmd.ok()) return cmd.error();
    VkImageMemoryBarrier2 toCopy =
        source.barrier(mipLevel, layer, source.restingLayout(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    copyBarrier(cmd.value(), &toCopy);
    VkBufferImageCopy region{};  // buffer row length 0: rows tightly packed, row 0 first
    region.imageSubresource = {source.aspect(), mipLevel, layer, 1};
    region.imageExtent = {source.mipWidth(mipLevel), source.mipHeight(mipLevel), 1};
    vkCmdCopyImageToBuffer(cmd.value(), source.image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.value()->buffer,
                           1, &region);
    VkImageMemoryBarrier2 back =
        source.barrier(mipLevel, layer, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, source.restingLayout());
    copyBarrier(cmd.value(), &back);
    Status done = endOneShot(cmd.value(), what);
    if (done.ok()) std::memcpy(out, staging.value()->mapped, size);
    if (m_staging.size > kKeptStagingSize) destroyRawBuffer(m_device, m_staging);
    return done;
}

Status DeviceVk::readTimestampsImpl(QueryPool& pool, uint32_t first, uint32_t count, uint64_t* out) {
    return static_cast<QueryPoolVk&>(pool).read(first, count, out);
}

}  // namespace facet::rhi::vk
