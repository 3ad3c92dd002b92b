#pragma once
// ParameterBlockVk: one descriptor set (from the device's pool chain) and one range of the uniform arena.
//
// commit() copies the uniform bytes into the arena range, which the set's uniform descriptor points at for
// the block's whole life, and rewrites the descriptors only when a resource changed. So re-committing new
// uniform values leaves every recorded command list valid. A resource change rewrites the set, which Vulkan
// says invalidates command buffers recorded with it: the neutral ParameterBlock's resource generation lets
// submit refuse those lists with a message instead of handing the driver an invalid command buffer.
#include <vulkan/vulkan.h>

#include <vector>

#include "BlockLayoutVk.h"
#include "DescriptorAllocatorVk.h"
#include "UniformArenaVk.h"
#include "facet/rhi/ParameterBlock.h"

namespace facet::rhi::vk {

class DeviceVk;

class ParameterBlockVk final : public ParameterBlock {
public:
    ParameterBlockVk(DeviceVk& device, Ref<BlockLayout> layout);
    ~ParameterBlockVk() override;
    Status init();

    VkDescriptorSet descriptorSet() const { return m_set.set; }

protected:
    Status commitImpl() override;

private:
    Status fillInfos();

    DeviceVk& m_deviceVk;
    const BlockLayoutVk& m_layoutVk;
    DescriptorAllocation m_set;
    UniformRange m_uniform;
    std::vector<VkDescriptorImageInfo> m_imageInfos;
    std::vector<VkDescriptorBufferInfo> m_bufferInfos;
    std::vector<VkBufferView> m_texelViews;      // texel buffer slots, at their buffer-info positions
    std::vector<VkWriteDescriptorSet> m_writes;  // point into m_imageInfos / m_bufferInfos / m_texelViews
};

}  // namespace facet::rhi::vk
