#include "DescriptorAllocatorVk.h"

#include <algorithm>

#include "DeviceVk.h"

namespace facet::rhi::vk {

namespace {
constexpr VkDescriptorType kTypeOfIndex[DescriptorCounts::kTypes] = {
    VK_DESCRIPTOR_TYPE_SAMPLER,       VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE,
    VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,         VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
    VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER,
};
// Descriptors of each type a pool holds per set: generous for the kinds blocks use most.
constexpr uint32_t kPerSet[DescriptorCounts::kTypes] = {2, 4, 4, 1, 2, 2, 1, 1};
}  // namespace

size_t DescriptorCounts::typeIndex(VkDescriptorType type) {
    for (size_t i = 0; i < kTypes; ++i)
        if (kTypeOfIndex[i] == type) return i;
    return 0;
}

DescriptorAllocatorVk::~DescriptorAllocatorVk() {
    for (Pool& pool : m_pools) vkDestroyDescriptorPool(m_device.vkDevice(), pool.pool, nullptr);
}

bool DescriptorAllocatorVk::fits(const Pool& pool, const DescriptorCounts& counts) const {
    if (pool.freeSets == 0) return false;
    for (size_t i = 0; i < DescriptorCounts::kTypes; ++i)
        if (pool.free[i] < counts.perType[i]) return false;
    return true;
}

Status DescriptorAllocatorVk::addPool(const DescriptorCounts& atLeast) {
    Pool pool;
    pool.freeSets = m_nextPoolSets;
    std::array<VkDescriptorPoolSize, DescriptorCounts::kTypes> sizes{};
    for (size_t i = 0; i < DescriptorCounts::kTypes; ++i) {
        // A set larger than the usual proportions still fits a fresh pool, a few times over.
        pool.free[i] = std::max(kPerSet[i] * m_nextPoolSets, atLeast.perType[i] * 4);
        sizes[i] = {kTypeOfIndex[i], pool.free[i]};
    }
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    info.maxSets = pool.freeSets;
    info.poolSizeCount = uint32_t(sizes.size());
    info.pPoolSizes = sizes.data();
    FACET_VK_TRY("descriptor pool", vkCreateDescriptorPool(m_device.vkDevice(), &info, nullptr, &pool.pool));
    m_pools.push_back(pool);
    m_nextPoolSets = std::min(m_nextPoolSets * 2, kMaxPoolSets);
    return {};
}

Result<DescriptorAllocation> DescriptorAllocatorVk::allocate(VkDescriptorSetLayout layout,
                                                             const DescriptorCounts& counts) {
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    auto tryPool = [&](uint32_t index, DescriptorAllocation& out) {
        Pool& pool = m_pools[index];
        info.descriptorPool = pool.pool;
        VkDescriptorSet set = VK_NULL_HANDLE;
        // Fragmentation can refuse a set the counts say fits; the chain then moves on to another pool.
        if (vkAllocateDescriptorSets(m_device.vkDevice(), &info, &set) != VK_SUCCESS) return false;
        --pool.freeSets;
        for (size_t i = 0; i < DescriptorCounts::kTypes; ++i) pool.free[i] -= counts.perType[i];
        out = {set, index};
        ++m_liveSets;
        return true;
    };
    DescriptorAllocation allocation;
    // Newest pools first: they are the largest and the most likely to have room.
    for (size_t i = m_pools.size(); i-- > 0;)
        if (fits(m_pools[i], counts) && tryPool(uint32_t(i), allocation)) return allocation;
    FACET_TRY(addPool(counts));
    if (tryPool(uint32_t(m_pools.size() - 1), allocation)) return allocation;
    return makeError("vulkan: vkAllocateDescriptorSets failed on a fresh descriptor pool");
}

void DescriptorAllocatorVk::free(const DescriptorAllocation& allocation, const DescriptorCounts& counts) {
    if (!allocation.set) return;
    Pool& pool = m_pools[allocation.pool];
    vkFreeDescriptorSets(m_device.vkDevice(), pool.pool, 1, &allocation.set);
    ++pool.freeSets;
    for (size_t i = 0; i < DescriptorCounts::kTypes; ++i) pool.free[i] += counts.perType[i];
    --m_liveSets;
}

}  // namespace facet::rhi::vk
