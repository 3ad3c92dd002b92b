#include "BlockLayoutVk.h"

#include "DeviceVk.h"

namespace facet::rhi::vk {

BlockLayoutVk::BlockLayoutVk(DeviceVk& device, const BlockLayoutDesc& desc)
    : BlockLayout(device, desc), m_deviceVk(device) {}

BlockLayoutVk::~BlockLayoutVk() {
    if (m_setLayout) vkDestroyDescriptorSetLayout(m_deviceVk.vkDevice(), m_setLayout, nullptr);
}

bool BlockLayoutVk::usesImageInfo(uint32_t slot) const {
    SlotKind kind = m_desc.slots[slot].kind;
    return kind != SlotKind::UniformBuffer && kind != SlotKind::StorageBuffer && !usesTexelView(slot);
}

bool BlockLayoutVk::usesTexelView(uint32_t slot) const {
    SlotKind kind = m_desc.slots[slot].kind;
    return kind == SlotKind::UniformTexelBuffer || kind == SlotKind::StorageTexelBuffer;
}

Status BlockLayoutVk::init() {
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    if (m_desc.uniformSize > 0) {
        VkDescriptorSetLayoutBinding b{};
        b.binding = m_desc.uniformVkBinding;
        b.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        b.descriptorCount = 1;
        // The plain data of a block may be read by any stage of any program that uses the block.
        b.stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
        bindings.push_back(b);
        m_counts.add(b.descriptorType, 1);
        m_bufferInfoCount = 1;
    }
    m_infoStart.resize(m_desc.slots.size());
    for (uint32_t i = 0; i < m_desc.slots.size(); ++i) {
        const SlotDesc& slot = m_desc.slots[i];
        VkDescriptorSetLayoutBinding b{};
        b.binding = slot.vkBinding;
        b.descriptorType = toVkDescriptorType(slot.kind);
        b.descriptorCount = slot.count;
        b.stageFlags = toVkShaderStages(slot.stages);
        bindings.push_back(b);
        m_counts.add(b.descriptorType, slot.count);
        if (usesImageInfo(i)) {
            m_infoStart[i] = m_imageInfoCount;
            m_imageInfoCount += slot.count;
        } else {
            m_infoStart[i] = m_bufferInfoCount;
            m_bufferInfoCount += slot.count;
        }
    }
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = uint32_t(bindings.size());
    info.pBindings = bindings.data();
    FACET_VK_TRY("block layout '" + m_desc.name + "'",
                 vkCreateDescriptorSetLayout(m_deviceVk.vkDevice(), &info, nullptr, &m_setLayout));
    return {};
}

}  // namespace facet::rhi::vk
