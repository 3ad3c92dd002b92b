#include "ParameterBlockVk.h"

#include <algorithm>
#include <cstring>

#include "BufferVk.h"
#include "DeviceVk.h"
#include "TextureVk.h"

namespace facet::rhi::vk {

ParameterBlockVk::ParameterBlockVk(DeviceVk& device, Ref<BlockLayout> layout)
    : ParameterBlock(device, std::move(layout)),
      m_deviceVk(device),
      m_layoutVk(static_cast<const BlockLayoutVk&>(*m_layout)) {}

ParameterBlockVk::~ParameterBlockVk() {
    // Command lists keep the blocks they bind alive until their work completes: no view is still in use.
    for (VkBufferView view : m_texelViews)
        if (view) vkDestroyBufferView(m_deviceVk.vkDevice(), view, nullptr);
    m_deviceVk.descriptorAllocator().free(m_set, m_layoutVk.counts());
    m_deviceVk.uniformArena().free(m_uniform);
}

Status ParameterBlockVk::init() {
    Result<DescriptorAllocation> set =
        m_deviceVk.descriptorAllocator().allocate(m_layoutVk.handle(), m_layoutVk.counts());
    if (!set.ok()) return makeError("createParameterBlock '" + m_layout->name() + "': " + set.error().message);
    m_set = set.value();
    if (m_layout->uniformSize() > 0) {
        Result<UniformRange> range = m_deviceVk.uniformArena().allocate(m_layout->uniformSize());
        if (!range.ok())
            return makeError("createParameterBlock '" + m_layout->name() + "': " + range.error().message);
        m_uniform = range.value();
    }

    // The write list is fixed by the layout; only the infos it points at change from commit to commit.
    m_imageInfos.assign(m_layoutVk.imageInfoCount(), VkDescriptorImageInfo{});
    m_bufferInfos.assign(m_layoutVk.bufferInfoCount(), VkDescriptorBufferInfo{});
    m_texelViews.assign(m_layoutVk.bufferInfoCount(), VK_NULL_HANDLE);
    const BlockLayoutDesc& desc = m_layout->desc();
    if (desc.uniformSize > 0) {
        m_bufferInfos[0] = {m_uniform.buffer, m_uniform.offset, desc.uniformSize};
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstSet = m_set.set;
        write.dstBinding = desc.uniformVkBinding;
        write.descriptorCount = 1;
        write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        write.pBufferInfo = &m_bufferInfos[0];
        m_writes.push_back(write);
    }
    for (uint32_t i = 0; i < desc.slots.size(); ++i) {
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstSet = m_set.set;
        write.dstBinding = desc.slots[i].vkBinding;
        write.descriptorCount = desc.slots[i].count;
        write.descriptorType = toVkDescriptorType(desc.slots[i].kind);
        if (m_layoutVk.usesImageInfo(i)) write.pImageInfo = &m_imageInfos[m_layoutVk.infoStart(i)];
        else if (m_layoutVk.usesTexelView(i)) write.pTexelBufferView = &m_texelViews[m_layoutVk.infoStart(i)];
        else write.pBufferInfo = &m_bufferInfos[m_layoutVk.infoStart(i)];
        m_writes.push_back(write);
    }
    return {};
}

Status ParameterBlockVk::fillInfos() {
    const BlockLayoutDesc& desc = m_layout->desc();
    const VkPhysicalDeviceLimits& limits = m_deviceVk.properties().limits;
    for (uint32_t i = 0; i < desc.slots.size(); ++i) {
        const SlotDesc& slot = desc.slots[i];
        for (uint32_t e = 0; e < slot.count; ++e) {
            const SlotBinding& b = binding(i, e);
            const uint32_t at = m_layoutVk.infoStart(i) + e;
            auto* texture = static_cast<TextureVk*>(b.texture.get());
            switch (slot.kind) {
                case SlotKind::SampledTexture:
                    m_imageInfos[at] = {VK_NULL_HANDLE, texture->sampledView(), texture->restingLayout()};
                    break;
                case SlotKind::Sampler:
                    m_imageInfos[at] = {static_cast<SamplerVk&>(*b.sampler).handle(), VK_NULL_HANDLE,
                                        VK_IMAGE_LAYOUT_UNDEFINED};
                    break;
                case SlotKind::CombinedTextureSampler:
                    m_imageInfos[at] = {static_cast<SamplerVk&>(*b.sampler).handle(), texture->sampledView(),
                                        texture->restingLayout()};
                    break;
                case SlotKind::StorageImage:
                    m_imageInfos[at] = {VK_NULL_HANDLE, texture->storageView(b.mipLevel), VK_IMAGE_LAYOUT_GENERAL};
                    break;
                case SlotKind::UniformTexelBuffer:
                case SlotKind::StorageTexelBuffer: {
                    // A new view per commit that changed resources (the old one is unused: commit() refuses while
                    // submitted work reads this block).
                    VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
                    info.buffer = static_cast<BufferVk&>(*b.buffer).handle();
                    info.format = toVkFormat(b.format);
                    info.offset = b.offset;
                    info.range = b.size ? b.size : VK_WHOLE_SIZE;
                    VkBufferView view = VK_NULL_HANDLE;
                    FACET_VK_TRY("texel buffer view of block '" + m_layout->name() + "' slot '" + slot.name + "'",
                                 vkCreateBufferView(m_deviceVk.vkDevice(), &info, nullptr, &view));
                    if (m_texelViews[at]) vkDestroyBufferView(m_deviceVk.vkDevice(), m_texelViews[at], nullptr);
                    m_texelViews[at] = view;
                    break;
                }
                case SlotKind::UniformBuffer:
                case SlotKind::StorageBuffer: {
                    // An explicit range: VK_WHOLE_SIZE may exceed the uniform range limit of large buffers.
                    VkDeviceSize range = b.size ? b.size : b.buffer->size() - b.offset;
                    VkDeviceSize limit = slot.kind == SlotKind::UniformBuffer ? limits.maxUniformBufferRange
                                                                              : limits.maxStorageBufferRange;
                    m_bufferInfos[at] = {static_cast<BufferVk&>(*b.buffer).handle(), b.offset,
                                         std::min(range, limit)};
                    break;
                }
            }
        }
    }
    return {};
}

Status ParameterBlockVk::commitImpl() {
    if (m_uniform.mapped) std::memcpy(m_uniform.mapped, m_uniformData.data(), m_uniformData.size());
    // Same resources as the last commit: the set already points at them (and recorded lists stay valid).
    if (!resourcesChanged()) return {};
    FACET_TRY(fillInfos());
    if (!m_writes.empty())
        vkUpdateDescriptorSets(m_deviceVk.vkDevice(), uint32_t(m_writes.size()), m_writes.data(), 0, nullptr);
    return {};
}

}  // namespace facet::rhi::vk
