#include "UniformArenaVk.h"

#include <algorithm>

#include "DeviceVk.h"

namespace facet::rhi::vk {

UniformArenaVk::UniformArenaVk(DeviceVk& device)
    : m_device(device),
      m_alignment(std::max<VkDeviceSize>(16, device.properties().limits.minUniformBufferOffsetAlignment)) {}

UniformArenaVk::~UniformArenaVk() {
    for (RawBufferVk& chunk : m_chunks) destroyRawBuffer(m_device.vkDevice(), chunk);
}

Result<UniformRange> UniformArenaVk::allocate(uint32_t size) {
    VkDeviceSize rounded = (VkDeviceSize(size) + m_alignment - 1) / m_alignment * m_alignment;
    auto it = m_free.find(rounded);
    if (it != m_free.end() && !it->second.empty()) {
        UniformRange range = it->second.back();
        it->second.pop_back();
        return range;
    }
    if (m_chunks.empty() || m_chunkUsed + rounded > m_chunks.back().size) {
        RawBufferVk chunk;
        FACET_TRY(createRawHostBuffer(m_device, std::max(kChunkSize, rounded), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                      "uniform arena", chunk));
        m_chunks.push_back(chunk);
        m_chunkUsed = 0;
    }
    const RawBufferVk& chunk = m_chunks.back();
    UniformRange range;
    range.buffer = chunk.buffer;
    range.offset = m_chunkUsed;
    range.size = rounded;
    range.mapped = static_cast<uint8_t*>(chunk.mapped) + m_chunkUsed;
    m_chunkUsed += rounded;
    m_reserved += rounded;
    return range;
}

void UniformArenaVk::free(const UniformRange& range) {
    if (range.buffer) m_free[range.size].push_back(range);
}

}  // namespace facet::rhi::vk
