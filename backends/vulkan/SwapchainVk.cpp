#include "SwapchainVk.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>

#include "DeviceVk.h"
#include "TextureVk.h"

namespace facet::rhi::vk {

Result<std::vector<const char*>> surfaceInstanceExtensions() {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names)
        return makeError("vulkan: GLFW reports no Vulkan surface support (glfwGetRequiredInstanceExtensions "
                         "failed; was the window opened with rhi::Window for the vulkan backend?)");
    return std::vector<const char*>(names, names + count);
}

Result<VkSurfaceKHR> createWindowSurface(VkInstance instance, void* window) {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    VkResult result = glfwCreateWindowSurface(instance, static_cast<GLFWwindow*>(window), nullptr, &surface);
    if (result != VK_SUCCESS) return vkError("window surface", "glfwCreateWindowSurface", result);
    return surface;
}

Result<std::unique_ptr<SwapchainVk>> SwapchainVk::create(DeviceVk& device, VkSurfaceKHR surface, void* window) {
    std::unique_ptr<SwapchainVk> swapchain(new SwapchainVk(device, surface, static_cast<GLFWwindow*>(window)));
    VkDevice vkDevice = device.vkDevice();
    VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    FACET_VK_TRY("swapchain", vkCreateSemaphore(vkDevice, &semaphoreInfo, nullptr, &swapchain->m_acquired));
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    FACET_VK_TRY("swapchain", vkCreateFence(vkDevice, &fenceInfo, nullptr, &swapchain->m_done));
    Result<VkCommandBuffer> cmd = device.acquireCommandBuffer();
    if (!cmd.ok()) return cmd.error();
    swapchain->m_cmd = cmd.value();
    FACET_TRY(swapchain->build());
    return swapchain;
}

SwapchainVk::~SwapchainVk() {
    VkDevice device = m_device.vkDevice();
    vkDeviceWaitIdle(device);
    destroySwapchain();
    if (m_cmd) m_device.recycleCommandBuffer(m_cmd);
    if (m_acquired) vkDestroySemaphore(device, m_acquired, nullptr);
    if (m_done) vkDestroyFence(device, m_done, nullptr);
}

void SwapchainVk::destroySwapchain() {
    VkDevice device = m_device.vkDevice();
    for (VkSemaphore s : m_presentReady) vkDestroySemaphore(device, s, nullptr);
    m_presentReady.clear();
    if (m_swapchain) vkDestroySwapchainKHR(device, m_swapchain, nullptr);
    m_swapchain = VK_NULL_HANDLE;
    m_images.clear();
}

Status SwapchainVk::build() {
    VkPhysicalDevice gpu = m_device.physicalDevice();
    VkSurfaceCapabilitiesKHR caps;
    FACET_VK_TRY("swapchain", vkGetPhysicalDeviceSurfaceCapabilitiesKHR(gpu, m_surface, &caps));
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
        return makeError("vulkan: swapchain: the surface's images cannot be copied to (no TRANSFER_DST usage)");
    uint32_t formatCount = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, m_surface, &formatCount, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(formatCount);
    vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, m_surface, &formatCount, formats.data());
    if (formats.empty()) return makeError("vulkan: swapchain: the surface reports no formats");
    // UNORM so the texture's bytes reach the screen unchanged, as GL's default framebuffer shows them.
    VkSurfaceFormatKHR chosen = formats[0];
    for (const VkSurfaceFormatKHR& f : formats)
        if ((f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) &&
            f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
            chosen = f;
            break;
        }
    m_format = chosen.format;
    if (!(m_device.formatFeatures(m_format) & VK_FORMAT_FEATURE_BLIT_DST_BIT))
        return makeError("vulkan: swapchain: the surface format cannot be a blit destination");
    m_extent = caps.currentExtent;
    if (m_extent.width == 0xFFFFFFFFu) {
        int width = 0, height = 0;
        glfwGetFramebufferSize(m_window, &width, &height);
        m_extent = {std::clamp(uint32_t(width), caps.minImageExtent.width, caps.maxImageExtent.width),
                    std::clamp(uint32_t(height), caps.minImageExtent.height, caps.maxImageExtent.height)};
    }
    uint32_t imageCount = caps.minImageCount + 1;
    if (caps.maxImageCount) imageCount = std::min(imageCount, caps.maxImageCount);

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = m_surface;
    info.minImageCount = imageCount;
    info.imageFormat = chosen.format;
    info.imageColorSpace = chosen.colorSpace;
    info.imageExtent = m_extent;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // the one mode every implementation has
    info.clipped = VK_TRUE;
    info.oldSwapchain = m_swapchain;
    VkSwapchainKHR created = VK_NULL_HANDLE;
    FACET_VK_TRY("swapchain", vkCreateSwapchainKHR(m_device.vkDevice(), &info, nullptr, &created));
    destroySwapchain();
    m_swapchain = created;
    uint32_t count = 0;
    vkGetSwapchainImagesKHR(m_device.vkDevice(), m_swapchain, &count, nullptr);
    m_images.resize(count);
    vkGetSwapchainImagesKHR(m_device.vkDevice(), m_swapchain, &count, m_images.data());
    VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    m_presentReady.assign(count, VK_NULL_HANDLE);
    for (VkSemaphore& s : m_presentReady)
        FACET_VK_TRY("swapchain", vkCreateSemaphore(m_device.vkDevice(), &semaphoreInfo, nullptr, &s));
    return {};
}

Status SwapchainVk::present(TextureVk& texture) {
    if (texture.desc().format != Format::RGBA8Unorm && texture.desc().format != Format::RGBA8Srgb)
        return makeError("present: texture '" + texture.desc().label + "' is " +
                         std::string(formatName(texture.desc().format)) + ", not RGBA8");
    VkDevice device = m_device.vkDevice();
    uint32_t index = 0;
    VkResult acquired = VK_ERROR_OUT_OF_DATE_KHR;
    for (int attempt = 0; attempt < 2 && acquired == VK_ERROR_OUT_OF_DATE_KHR; ++attempt) {
        if (attempt > 0) {
            vkDeviceWaitIdle(device);
            FACET_TRY(build());
        }
        acquired = vkAcquireNextImageKHR(device, m_swapchain, UINT64_MAX, m_acquired, VK_NULL_HANDLE, &index);
    }
    if (acquired < 0) return vkError("present", "vkAcquireNextImageKHR", acquired);

    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    FACET_VK_TRY("present", vkBeginCommandBuffer(m_cmd, &begin));
    VkImageMemoryBarrier2 barriers[2];
    barriers[0] = texture.barrier(0, 0, texture.restingLayout(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    barriers[1] = texture.barrier(0, 0, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    barriers[1].image = m_images[index];
    barriers[1].subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 2;
    dep.pImageMemoryBarriers = barriers;
    vkCmdPipelineBarrier2(m_cmd, &dep);
    VkImageBlit region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.srcOffsets[1] = {int32_t(texture.desc().width), int32_t(texture.desc().height), 1};
    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstOffsets[1] = {int32_t(m_extent.width), int32_t(m_extent.height), 1};
    vkCmdBlitImage(m_cmd, texture.image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, m_images[index],
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_NEAREST);
    barriers[0] = texture.barrier(0, 0, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, texture.restingLayout());
    barriers[1].oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    barriers[1].newLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    barriers[1].srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
    barriers[1].dstAccessMask = 0;  // presentation needs no access mask; the semaphore orders it
    vkCmdPipelineBarrier2(m_cmd, &dep);
    FACET_VK_TRY("present", vkEndCommandBuffer(m_cmd));

    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = m_acquired;
    wait.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = m_presentReady[index];
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = m_cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = 1;
    submit.pWaitSemaphoreInfos = &wait;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    submit.signalSemaphoreInfoCount = 1;
    submit.pSignalSemaphoreInfos = &signal;
    FACET_VK_TRY("present", vkQueueSubmit2(m_device.queue(), 1, &submit, m_done));

    VkPresentInfoKHR presentInfo{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    presentInfo.waitSemaphoreCount = 1;
    presentInfo.pWaitSemaphores = &m_presentReady[index];
    presentInfo.swapchainCount = 1;
    presentInfo.pSwapchains = &m_swapchain;
    presentInfo.pImageIndices = &index;
    VkResult presented = vkQueuePresentKHR(m_device.queue(), &presentInfo);
    // Waiting here keeps present() synchronous like every other transfer, and frees m_cmd and m_acquired.
    VkResult waited = vkWaitForFences(device, 1, &m_done, VK_TRUE, UINT64_MAX);
    vkResetFences(device, 1, &m_done);
    if (waited != VK_SUCCESS) return vkError("present", "vkWaitForFences", waited);
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) {
        vkDeviceWaitIdle(device);
        return build();
    }
    if (presented < 0) return vkError("present", "vkQueuePresentKHR", presented);
    return {};
}

}  // namespace facet::rhi::vk
