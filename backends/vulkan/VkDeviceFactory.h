#pragma once
// Entry point of the Vulkan backend, used only by backends/DeviceFactory.cpp.
#include <memory>

#include "facet/rhi/Device.h"

namespace facet::rhi::vk {

/// Creates a Vulkan device (lavapipe unless VK_DRIVER_FILES says otherwise). Fails with a message naming what
/// is missing: the loader, a driver, Vulkan 1.3, a required feature, or the validation layer when requested.
Result<std::unique_ptr<Device>> createVulkanDevice(const DeviceDesc& desc);

}  // namespace facet::rhi::vk
