#pragma once
// ProgramVk: one VkShaderModule per stage and the pipeline layout (set i = block i). Pipeline layouts are
// shared through the device's cache, keyed by the sequence of block layouts, so every program over the same
// blocks has the same VkPipelineLayout and descriptor sets bound for one stay bound for the next.
#include <vulkan/vulkan.h>

#include <memory>
#include <vector>

#include "facet/common/Result.h"
#include "facet/rhi/Program.h"

namespace facet::rhi::vk {

class DeviceVk;

class PipelineLayoutVk {
public:
    PipelineLayoutVk(VkDevice device, VkPipelineLayout layout, std::vector<Ref<BlockLayout>> blocks)
        : m_device(device), m_layout(layout), m_blocks(std::move(blocks)) {}
    ~PipelineLayoutVk() { vkDestroyPipelineLayout(m_device, m_layout, nullptr); }
    PipelineLayoutVk(const PipelineLayoutVk&) = delete;
    PipelineLayoutVk& operator=(const PipelineLayoutVk&) = delete;
    VkPipelineLayout handle() const { return m_layout; }

private:
    VkDevice m_device;
    VkPipelineLayout m_layout;
    // Held so the layouts' addresses, which key the cache, cannot be reused while this layout lives.
    std::vector<Ref<BlockLayout>> m_blocks;
};

/// Checks a SPIR-V module's header and instruction stream and that it declares `entryPoint` for `stage`;
/// runs the full SPIR-V validator too when `fullValidation` is set.
Status checkSpirv(const std::vector<uint32_t>& words, ShaderStage stage, const std::string& entryPoint,
                  bool fullValidation);

class ProgramVk final : public ShaderProgram {
public:
    ProgramVk(DeviceVk& device, const ProgramDesc& desc);
    ~ProgramVk() override;
    Status init();

    VkPipelineLayout pipelineLayout() const { return m_pipelineLayout->handle(); }
    /// Stage infos for pipeline creation (they point at this program's entry-point names).
    const std::vector<VkPipelineShaderStageCreateInfo>& stageInfos() const { return m_stageInfos; }

private:
    DeviceVk& m_deviceVk;
    std::vector<VkShaderModule> m_modules;
    std::vector<VkPipelineShaderStageCreateInfo> m_stageInfos;
    std::shared_ptr<PipelineLayoutVk> m_pipelineLayout;
};

}  // namespace facet::rhi::vk
