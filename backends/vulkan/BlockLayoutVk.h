#pragma once
// BlockLayoutVk: a block layout as a VkDescriptorSetLayout (block index i is bound as descriptor set i),
// plus the precomputed shape of the descriptor writes every block of this layout performs at commit.
#include <vulkan/vulkan.h>

#include <vector>

#include "DescriptorAllocatorVk.h"
#include "facet/rhi/BlockLayout.h"

namespace facet::rhi::vk {

class DeviceVk;

class BlockLayoutVk final : public BlockLayout {
public:
    BlockLayoutVk(DeviceVk& device, const BlockLayoutDesc& desc);
    ~BlockLayoutVk() override;
    Status init();

    VkDescriptorSetLayout handle() const { return m_setLayout; }
    const DescriptorCounts& counts() const { return m_counts; }

    /// Where slot `i`'s elements live in a block's image-info or buffer-info array (by slot kind).
    uint32_t infoStart(uint32_t slot) const { return m_infoStart[slot]; }
    bool usesImageInfo(uint32_t slot) const;
    /// Texel buffer slots take buffer-info positions too; their descriptors are buffer views.
    bool usesTexelView(uint32_t slot) const;
    uint32_t imageInfoCount() const { return m_imageInfoCount; }
    /// Buffer info 0 is the uniform data when the layout has any.
    uint32_t bufferInfoCount() const { return m_bufferInfoCount; }

private:
    DeviceVk& m_deviceVk;
    VkDescriptorSetLayout m_setLayout = VK_NULL_HANDLE;
    DescriptorCounts m_counts;
    std::vector<uint32_t> m_infoStart;
    uint32_t m_imageInfoCount = 0;
    uint32_t m_bufferInfoCount = 0;
};

}  // namespace facet::rhi::vk
