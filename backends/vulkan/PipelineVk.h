#pragma once
// PipelineVk: a graphics pipeline for dynamic rendering (viewport and scissor dynamic) or a compute pipeline.
#include <vulkan/vulkan.h>

#include "facet/common/Result.h"
#include "facet/rhi/Program.h"

namespace facet::rhi::vk {

class DeviceVk;

class PipelineVk final : public Pipeline {
public:
    PipelineVk(DeviceVk& device, const GraphicsPipelineDesc& desc);
    PipelineVk(DeviceVk& device, const ComputePipelineDesc& desc);
    ~PipelineVk() override;
    Status initGraphics();
    Status initCompute(const std::string& label);

    VkPipeline handle() const { return m_pipeline; }
    VkPipelineLayout layout() const { return m_layout; }
    VkPipelineBindPoint bindPoint() const { return m_bindPoint; }
    /// Bit i set for every block index the program declares.
    uint32_t blockMask() const { return m_blockMask; }

private:
    DeviceVk& m_deviceVk;
    VkPipeline m_pipeline = VK_NULL_HANDLE;
    VkPipelineLayout m_layout = VK_NULL_HANDLE;  // owned by the program's shared pipeline layout
    VkPipelineBindPoint m_bindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    uint32_t m_blockMask = 0;
};

}  // namespace facet::rhi::vk
