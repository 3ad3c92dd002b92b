// The Vulkan floor: the leanest correct frame in raw Vulkan on the same driver objects the RHI made (its
// pipeline, its blocks' prebuilt descriptor sets, its target image): one command buffer recorded per frame,
// vkCmdBindDescriptorSets + vkCmdDraw per draw, vkQueueSubmit with a fence, vkWaitForFences.
#include <chrono>

#include "DrawScene.h"
#include "vulkan/DeviceVk.h"
#include "vulkan/ParameterBlockVk.h"
#include "vulkan/PipelineVk.h"
#include "vulkan/TextureVk.h"

namespace facet::bench {

using namespace rhi;
using Clock = std::chrono::steady_clock;

namespace {

struct RawVulkanState {
    vk::DeviceVk* device = nullptr;
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> sets;

    ~RawVulkanState() {
        if (!device) return;
        vkDeviceWaitIdle(device->vkDevice());
        vkDestroyFence(device->vkDevice(), fence, nullptr);
        vkDestroyCommandPool(device->vkDevice(), pool, nullptr);
    }
};

Result<FrameTime> rawFrame(RawVulkanState& s, DrawScene& scene, uint32_t draws) {
    VkDevice device = s.device->vkDevice();
    auto& target = static_cast<vk::TextureVk&>(*scene.target);
    auto& pipeline = static_cast<vk::PipelineVk&>(*scene.pipeline);
    FrameTime time;
    Clock::time_point start = Clock::now();
    vkResetCommandPool(device, s.pool, 0);
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkBeginCommandBuffer(s.cmd, &begin);

    // The same layout edges a correct application needs around a pass on an image used between frames.
    VkImageMemoryBarrier2 enter = target.attachmentBarrier(0, 0, target.restingLayout(), false);
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 1;
    dependency.pImageMemoryBarriers = &enter;
    vkCmdPipelineBarrier2(s.cmd, &dependency);

    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = target.attachmentView(0, 0);
    color.imageLayout = target.attachmentLayout();
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = {{0, 0, 0, 1}};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {kTargetSize, kTargetSize}};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    vkCmdBeginRendering(s.cmd, &rendering);
    vkCmdBindPipeline(s.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.handle());
    VkViewport viewport{0, 0, float(kTargetSize), float(kTargetSize), 0, 1};
    VkRect2D scissor{{0, 0}, {kTargetSize, kTargetSize}};
    vkCmdSetViewport(s.cmd, 0, 1, &viewport);
    vkCmdSetScissor(s.cmd, 0, 1, &scissor);
    for (uint32_t i = 0; i < draws; ++i) {
        vkCmdBindDescriptorSets(s.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.layout(), 0, 1,
                                &s.sets[i % kPrebuiltBlocks], 0, nullptr);
        vkCmdDraw(s.cmd, 3, 1, 0, 0);
    }
    vkCmdEndRendering(s.cmd);
    VkImageMemoryBarrier2 leave = target.attachmentBarrier(0, 0, target.attachmentLayout(), true);
    dependency.pImageMemoryBarriers = &leave;
    vkCmdPipelineBarrier2(s.cmd, &dependency);
    if (vkEndCommandBuffer(s.cmd) != VK_SUCCESS) return makeError("raw vulkan: vkEndCommandBuffer failed");
    Clock::time_point recorded = Clock::now();

    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &s.cmd;
    if (vkQueueSubmit(s.device->queue(), 1, &submit, s.fence) != VK_SUCCESS)
        return makeError("raw vulkan: vkQueueSubmit failed");
    vkWaitForFences(device, 1, &s.fence, VK_TRUE, UINT64_MAX);
    vkResetFences(device, 1, &s.fence);
    time.encodeUs = std::chrono::duration<double, std::micro>(recorded - start).count();
    time.submitUs = std::chrono::duration<double, std::micro>(Clock::now() - recorded).count();
    return time;
}

}  // namespace

Result<Mode> rawVulkanMode(Device& device, DrawScene& scene) {
    if (device.backend() != Backend::Vulkan) return makeError("raw vulkan: not a Vulkan device");
    FACET_TRY(device.waitIdle());
    auto state = std::make_shared<RawVulkanState>();
    state->device = static_cast<vk::DeviceVk*>(&device);
    VkDevice vkDevice = state->device->vkDevice();
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    poolInfo.queueFamilyIndex = state->device->queueFamily();
    if (vkCreateCommandPool(vkDevice, &poolInfo, nullptr, &state->pool) != VK_SUCCESS)
        return makeError("raw vulkan: vkCreateCommandPool failed");
    VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocate.commandPool = state->pool;
    allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocate.commandBufferCount = 1;
    if (vkAllocateCommandBuffers(vkDevice, &allocate, &state->cmd) != VK_SUCCESS)
        return makeError("raw vulkan: vkAllocateCommandBuffers failed");
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    if (vkCreateFence(vkDevice, &fenceInfo, nullptr, &state->fence) != VK_SUCCESS)
        return makeError("raw vulkan: vkCreateFence failed");
    for (const Ref<ParameterBlock>& block : scene.blocks)
        state->sets.push_back(static_cast<vk::ParameterBlockVk&>(*block).descriptorSet());
    return Mode{"raw vulkan (floor)",
                [state, &scene](uint32_t draws) { return rawFrame(*state, scene, draws); }};
}

}  // namespace facet::bench
