#pragma once
// DescriptorAllocatorVk: descriptor sets for parameter blocks, from a growing chain of pools created with
// FREE_DESCRIPTOR_SET_BIT so a dying block returns its set. The allocator keeps its own count of what each
// pool has left, so it never asks a pool for more than it holds (which is an error path on some drivers and
// a validation complaint on others) and knows when to grow the chain.
#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <vector>

#include "facet/common/Result.h"

namespace facet::rhi::vk {

class DeviceVk;

/// Descriptor elements of each type that one set needs.
struct DescriptorCounts {
    static constexpr size_t kTypes = 8;  // sampler, combined, sampled image, storage image, uniform, storage,
                                         // uniform texel, storage texel
    std::array<uint32_t, kTypes> perType{};
    static size_t typeIndex(VkDescriptorType type);
    void add(VkDescriptorType type, uint32_t count) { perType[typeIndex(type)] += count; }
};

struct DescriptorAllocation {
    VkDescriptorSet set = VK_NULL_HANDLE;
    uint32_t pool = 0;
};

class DescriptorAllocatorVk {
public:
    explicit DescriptorAllocatorVk(DeviceVk& device) : m_device(device) {}
    ~DescriptorAllocatorVk();
    DescriptorAllocatorVk(const DescriptorAllocatorVk&) = delete;
    DescriptorAllocatorVk& operator=(const DescriptorAllocatorVk&) = delete;

    Result<DescriptorAllocation> allocate(VkDescriptorSetLayout layout, const DescriptorCounts& counts);
    void free(const DescriptorAllocation& allocation, const DescriptorCounts& counts);
    size_t poolCount() const { return m_pools.size(); }
    uint32_t liveSets() const { return m_liveSets; }

private:
    struct Pool {
        VkDescriptorPool pool = VK_NULL_HANDLE;
        uint32_t freeSets = 0;
        std::array<uint32_t, DescriptorCounts::kTypes> free{};
    };
    bool fits(const Pool& pool, const DescriptorCounts& counts) const;
    Status addPool(const DescriptorCounts& atLeast);

    DeviceVk& m_device;
    std::vector<Pool> m_pools;
    uint32_t m_nextPoolSets = 64;  // doubles with each new pool, up to kMaxPoolSets
    uint32_t m_liveSets = 0;
    static constexpr uint32_t kMaxPoolSets = 4096;
};

}  // namespace facet::rhi::vk
