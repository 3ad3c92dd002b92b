// DeviceVk queue work: command-buffer recycling, submission with timeline-semaphore serials, waiting, and the
// synchronous one-shot submissions used by transfers and resource set-up.
#include "CommandEncoderVk.h"
#include "DeviceVk.h"
#include "SwapchainVk.h"
#include "TextureVk.h"

namespace facet::rhi::vk {

namespace {
// Long enough for any honest workload on a software rasterizer; a hang becomes an error, not a freeze.
constexpr uint64_t kWaitTimeoutNs = 120ull * 1000 * 1000 * 1000;
}  // namespace

Result<VkCommandBuffer> DeviceVk::acquireCommandBuffer() {
    if (!m_freeCommandBuffers.empty()) {
        VkCommandBuffer cmd = m_freeCommandBuffers.back();
        m_freeCommandBuffers.pop_back();
        return cmd;
    }
    VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    info.commandPool = m_commandPool;
    info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    info.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    FACET_VK_TRY("command buffer", vkAllocateCommandBuffers(m_device, &info, &cmd));
    return cmd;
}

void DeviceVk::recycleCommandBuffer(VkCommandBuffer cmd) {
    // An explicit reset also covers buffers abandoned mid-recording, which vkBeginCommandBuffer cannot reset.
    vkResetCommandBuffer(cmd, 0);
    m_freeCommandBuffers.push_back(cmd);
}

std::unique_ptr<CommandEncoder> DeviceVk::createCommandEncoderImpl() {
    Result<VkCommandBuffer> cmd = acquireCommandBuffer();
    if (!cmd.ok()) return std::make_unique<CommandEncoderVk>(*this, VK_NULL_HANDLE, cmd.error().message);
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    // No ONE_TIME_SUBMIT: a finished list may be submitted any number of times.
    VkResult result = vkBeginCommandBuffer(cmd.value(), &begin);
    if (result != VK_SUCCESS) {
        recycleCommandBuffer(cmd.value());
        return std::make_unique<CommandEncoderVk>(*this, VK_NULL_HANDLE,
                                                  vkError("encoder", "vkBeginCommandBuffer", result).message);
    }
    return std::make_unique<CommandEncoderVk>(*this, cmd.value(), std::string());
}

Status DeviceVk::submitImpl(CommandList& list, uint64_t serial) {
    auto& listVk = static_cast<CommandListVk&>(list);
    // A command buffer may not be pending twice (no SIMULTANEOUS_USE, which costs on some drivers): a list
    // resubmitted before its previous run finished waits for that run first.
    if (list.lastSubmitSerial() > completedSerial()) FACET_TRY(wait(list.lastSubmitSerial()));
    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = listVk.commandBuffer();
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = m_timeline;
    signal.value = serial;
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    submit.signalSemaphoreInfoCount = 1;
    submit.pSignalSemaphoreInfos = &signal;
    FACET_VK_TRY("submit", vkQueueSubmit2(m_queue, 1, &submit, VK_NULL_HANDLE));
    return {};
}

Status DeviceVk::waitImpl(uint64_t serial) { return waitSerial(serial); }

Status DeviceVk::waitSerial(uint64_t serial) {
    VkSemaphoreWaitInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_WAIT_INFO};
    info.semaphoreCount = 1;
    info.pSemaphores = &m_timeline;
    info.pValues = &serial;
    VkResult result = vkWaitSemaphores(m_device, &info, kWaitTimeoutNs);
    if (result == VK_TIMEOUT)
        return makeError("wait: submission " + std::to_string(serial) + " did not finish within 120 s");
    if (result != VK_SUCCESS) return vkError("wait", "vkWaitSemaphores", result);
    return {};
}

uint64_t DeviceVk::pollCompletedSerialImpl() {
    uint64_t value = 0;
    if (vkGetSemaphoreCounterValue(m_device, m_timeline, &value) != VK_SUCCESS) return m_completedSerial;
    return value;
}

Result<VkCommandBuffer> DeviceVk::beginOneShot(const std::string& what) {
    Result<VkCommandBuffer> cmd = acquireCommandBuffer();
    if (!cmd.ok()) return cmd;
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VkResult result = vkBeginCommandBuffer(cmd.value(), &begin);
    if (result != VK_SUCCESS) {
        recycleCommandBuffer(cmd.value());
        return vkError(what, "vkBeginCommandBuffer", result);
    }
    return cmd;
}

Status DeviceVk::endOneShot(VkCommandBuffer cmd, const std::string& what) {
    VkMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    toHost.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    toHost.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
    toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT | VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT | VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &toHost;
    vkCmdPipelineBarrier2(cmd, &dep);
    VkResult result = vkEndCommandBuffer(cmd);
    if (result == VK_SUCCESS) {
        VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        cmdInfo.commandBuffer = cmd;
        VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        submit.commandBufferInfoCount = 1;
        submit.pCommandBufferInfos = &cmdInfo;
        result = vkQueueSubmit2(m_queue, 1, &submit, m_oneShotFence);
        if (result == VK_SUCCESS) {
            result = vkWaitForFences(m_device, 1, &m_oneShotFence, VK_TRUE, kWaitTimeoutNs);
            vkResetFences(m_device, 1, &m_oneShotFence);
        }
    }
    recycleCommandBuffer(cmd);
    if (result != VK_SUCCESS) return vkError(what, "one-shot submission", result);
    return {};
}

Status DeviceVk::presentImpl(Texture& texture) {
    if (!m_swapchain) return makeError("present: the device has no swapchain");
    return m_swapchain->present(static_cast<TextureVk&>(texture));
}

}  // namespace facet::rhi::vk
