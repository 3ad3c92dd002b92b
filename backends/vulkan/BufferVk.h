#pragma once
// BufferVk: an rhi::Buffer with its own VkDeviceMemory. RawBufferVk: the backend's internal host-visible
// buffers (staging, uniform arena chunks), which are not RHI objects and do not count as live objects.
#include <vulkan/vulkan.h>

#include "facet/common/Result.h"
#include "facet/rhi/Resources.h"

namespace facet::rhi::vk {

class DeviceVk;

struct RawBufferVk {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;
    VkDeviceSize size = 0;
};

/// A persistently mapped HOST_VISIBLE | HOST_COHERENT buffer.
Status createRawHostBuffer(DeviceVk& device, VkDeviceSize size, VkBufferUsageFlags usage, const std::string& what,
                           RawBufferVk& out);
void destroyRawBuffer(VkDevice device, RawBufferVk& buffer);

class BufferVk final : public Buffer {
public:
    BufferVk(DeviceVk& device, const BufferDesc& desc);
    ~BufferVk() override;
    Status init();

    VkBuffer handle() const { return m_buffer; }
    /// CPU pointer when the memory is host visible and coherent (also for DeviceLocal memory that happens
    /// to be, as on integrated GPUs and lavapipe); nullptr when transfers need a staging buffer.
    uint8_t* hostPointer() const { return static_cast<uint8_t*>(m_hostPointer); }

private:
    DeviceVk& m_deviceVk;
    VkBuffer m_buffer = VK_NULL_HANDLE;
    VkDeviceMemory m_memory = VK_NULL_HANDLE;
    void* m_hostPointer = nullptr;
};

}  // namespace facet::rhi::vk
