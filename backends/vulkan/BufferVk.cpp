#include "BufferVk.h"

#include "DeviceVk.h"

namespace facet::rhi::vk {

Status createRawHostBuffer(DeviceVk& device, VkDeviceSize size, VkBufferUsageFlags usage, const std::string& what,
                           RawBufferVk& out) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    RawBufferVk buffer;
    buffer.size = size;
    FACET_VK_TRY(what, vkCreateBuffer(device.vkDevice(), &info, nullptr, &buffer.buffer));
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(device.vkDevice(), buffer.buffer, &requirements);
    VkMemoryPropertyFlags flags = 0;
    Status allocated = device.allocateMemory(
        requirements, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, 0, what,
        buffer.memory, flags);
    VkResult result = VK_SUCCESS;
    if (allocated.ok()) result = vkBindBufferMemory(device.vkDevice(), buffer.buffer, buffer.memory, 0);
    if (allocated.ok() && result == VK_SUCCESS)
        result = vkMapMemory(device.vkDevice(), buffer.memory, 0, VK_WHOLE_SIZE, 0, &buffer.mapped);
    if (!allocated.ok() || result != VK_SUCCESS) {
        destroyRawBuffer(device.vkDevice(), buffer);
        return allocated.ok() ? Status(vkError(what, "vkBindBufferMemory/vkMapMemory", result)) : allocated;
    }
    out = buffer;
    return {};
}

void destroyRawBuffer(VkDevice device, RawBufferVk& buffer) {
    // Unmapping is implicit in vkFreeMemory.
    if (buffer.buffer) vkDestroyBuffer(device, buffer.buffer, nullptr);
    if (buffer.memory) vkFreeMemory(device, buffer.memory, nullptr);
    buffer = RawBufferVk{};
}

BufferVk::BufferVk(DeviceVk& device, const BufferDesc& desc) : Buffer(device, desc), m_deviceVk(device) {}

BufferVk::~BufferVk() {
    VkDevice device = m_deviceVk.vkDevice();
    if (m_buffer) vkDestroyBuffer(device, m_buffer, nullptr);
    if (m_memory) vkFreeMemory(device, m_memory, nullptr);
}

Status BufferVk::init() {
    const std::string what = "createBuffer '" + m_desc.label + "'";
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = m_desc.size;
    // Transfers are always allowed so writeBuffer/readBuffer can stage through a copy whatever the usage.
    info.usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    if (hasFlag(m_desc.usage, BufferUsage::Vertex)) info.usage |= VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    if (hasFlag(m_desc.usage, BufferUsage::Index)) info.usage |= VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
    if (hasFlag(m_desc.usage, BufferUsage::Uniform)) info.usage |= VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
    // A storage buffer may also be bound as a typed (texel) buffer: ParameterBlock::setTexelBuffer.
    if (hasFlag(m_desc.usage, BufferUsage::Storage))
        info.usage |= VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT |
                      VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    FACET_VK_TRY(what, vkCreateBuffer(m_deviceVk.vkDevice(), &info, nullptr, &m_buffer));

    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(m_deviceVk.vkDevice(), m_buffer, &requirements);
    const VkMemoryPropertyFlags hostFlags = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    VkMemoryPropertyFlags required = 0, preferred = 0;
    switch (m_desc.memory) {
        case MemoryLocation::DeviceLocal: preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT; break;
        case MemoryLocation::HostUpload: required = hostFlags; break;
        case MemoryLocation::HostReadback:
            required = hostFlags;
            preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
            break;
    }
    VkMemoryPropertyFlags got = 0;
    FACET_TRY(m_deviceVk.allocateMemory(requirements, required, preferred, what, m_memory, got));
    FACET_VK_TRY(what, vkBindBufferMemory(m_deviceVk.vkDevice(), m_buffer, m_memory, 0));
    bool directAccess = (got & hostFlags) == hostFlags &&
                        !(m_desc.memory == MemoryLocation::DeviceLocal && m_deviceVk.forceStaging());
    if (directAccess) {
        FACET_VK_TRY(what, vkMapMemory(m_deviceVk.vkDevice(), m_memory, 0, VK_WHOLE_SIZE, 0, &m_hostPointer));
        if (m_desc.memory != MemoryLocation::DeviceLocal) m_mapped = m_hostPointer;
    }
    return {};
}

}  // namespace facet::rhi::vk
