// rhi::createDevice: picks the backend named in the description. Never falls back to another backend.
#include "facet/rhi/Device.h"
#include "gl/GlDeviceFactory.h"
#include "vulkan/VkDeviceFactory.h"

namespace facet::rhi {

Result<std::unique_ptr<Device>> createDevice(const DeviceDesc& desc) {
    switch (desc.backend) {
        case Backend::Vulkan: return vk::createVulkanDevice(desc);
        case Backend::GlEgl:
        case Backend::GlOsmesa: return gl::createGlDevice(desc);
    }
    return makeError("createDevice: unknown backend");
}

}  // namespace facet::rhi
