#include "VkDeviceFactory.h"
namespace facet::rhi::vk {
Result<std::unique_ptr<Device>> createVulkanDevice(const DeviceDesc&) { return makeError("vulkan: not built yet"); }
}
