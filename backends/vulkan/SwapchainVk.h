#pragma once
// SwapchainVk: the window's surface images. present() copies an RGBA8 texture into the next image (a blit,
// which also swizzles to a BGRA surface) and queues it for display, synchronously.
#include <vulkan/vulkan.h>

#include <memory>
#include <vector>

#include "facet/common/Result.h"

struct GLFWwindow;

namespace facet::rhi::vk {

class DeviceVk;
class TextureVk;

/// Instance extensions GLFW needs for a surface (glfwGetRequiredInstanceExtensions).
Result<std::vector<const char*>> surfaceInstanceExtensions();
/// glfwCreateWindowSurface on the device's instance.
Result<VkSurfaceKHR> createWindowSurface(VkInstance instance, void* window);

class SwapchainVk {
public:
    static Result<std::unique_ptr<SwapchainVk>> create(DeviceVk& device, VkSurfaceKHR surface, void* window);
    ~SwapchainVk();
    SwapchainVk(const SwapchainVk&) = delete;
    SwapchainVk& operator=(const SwapchainVk&) = delete;

    Status present(TextureVk& texture);

private:
    SwapchainVk(DeviceVk& device, VkSurfaceKHR surface, GLFWwindow* window)
        : m_device(device), m_surface(surface), m_window(window) {}
    Status build();
    void destroySwapchain();

    DeviceVk& m_device;
    VkSurfaceKHR m_surface;
    GLFWwindow* m_window;
    VkSwapchainKHR m_swapchain = VK_NULL_HANDLE;
    VkFormat m_format = VK_FORMAT_UNDEFINED;
    VkExtent2D m_extent{};
    std::vector<VkImage> m_images;
    std::vector<VkSemaphore> m_presentReady;  // one per image: reused only once that image is acquired again
    VkSemaphore m_acquired = VK_NULL_HANDLE;
    VkFence m_done = VK_NULL_HANDLE;
    VkCommandBuffer m_cmd = VK_NULL_HANDLE;
};

}  // namespace facet::rhi::vk
