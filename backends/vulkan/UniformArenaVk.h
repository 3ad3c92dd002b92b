#pragma once
// UniformArenaVk: the uniform data of every parameter block, sub-allocated from a few large persistently
// mapped host-coherent buffers. A block takes a range at creation and gives it back when it dies (the base
// Device keeps a block alive until the GPU work that used it completed, so a freed range is never in use).
// Ranges are grouped by their rounded size: blocks of one layout all take the same size, so a freed range
// is reused exactly by the next block of that layout and the arena does not fragment.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "BufferVk.h"
#include "facet/common/Result.h"

namespace facet::rhi::vk {

class DeviceVk;

struct UniformRange {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;  // rounded up to the alignment
    uint8_t* mapped = nullptr;  // CPU address of offset 0 of the range
};

class UniformArenaVk {
public:
    explicit UniformArenaVk(DeviceVk& device);
    ~UniformArenaVk();
    UniformArenaVk(const UniformArenaVk&) = delete;
    UniformArenaVk& operator=(const UniformArenaVk&) = delete;

    Result<UniformRange> allocate(uint32_t size);
    void free(const UniformRange& range);
    /// Bytes taken from chunks so far (ranges in use or waiting in a free list); for leak checks.
    VkDeviceSize reservedBytes() const { return m_reserved; }
    size_t chunkCount() const { return m_chunks.size(); }

private:
    static constexpr VkDeviceSize kChunkSize = 4u << 20;
    DeviceVk& m_device;
    VkDeviceSize m_alignment;
    std::vector<RawBufferVk> m_chunks;
    VkDeviceSize m_chunkUsed = 0;  // bump pointer in the last chunk
    VkDeviceSize m_reserved = 0;
    std::unordered_map<VkDeviceSize, std::vector<UniformRange>> m_free;  // by rounded size
};

}  // namespace facet::rhi::vk
