#include "QueryPoolVk.h"

#include <vector>

#include "DeviceVk.h"

namespace facet::rhi::vk {

QueryPoolVk::QueryPoolVk(DeviceVk& device, uint32_t count) : QueryPool(device, count), m_deviceVk(device) {}

QueryPoolVk::~QueryPoolVk() {
    if (m_pool) vkDestroyQueryPool(m_deviceVk.vkDevice(), m_pool, nullptr);
}

Status QueryPoolVk::init() {
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = m_count;
    FACET_VK_TRY("createQueryPool", vkCreateQueryPool(m_deviceVk.vkDevice(), &info, nullptr, &m_pool));
    vkResetQueryPool(m_deviceVk.vkDevice(), m_pool, 0, m_count);
    return {};
}

Status QueryPoolVk::read(uint32_t first, uint32_t count, uint64_t* out) {
    // Availability instead of WAIT_BIT: waiting on a slot that no submitted work writes would never return.
    std::vector<uint64_t> pairs(size_t(count) * 2);
    VkResult result = vkGetQueryPoolResults(m_deviceVk.vkDevice(), m_pool, first, count,
                                            pairs.size() * sizeof(uint64_t), pairs.data(), 2 * sizeof(uint64_t),
                                            VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT);
    if (result < 0) return vkError("readTimestamps", "vkGetQueryPoolResults", result);
    const double period = m_deviceVk.properties().limits.timestampPeriod;
    for (uint32_t i = 0; i < count; ++i) {
        if (pairs[2 * i + 1] == 0) {
            vkResetQueryPool(m_deviceVk.vkDevice(), m_pool, first, count);
            return makeError("readTimestamps: slot " + std::to_string(first + i) +
                             " holds no timestamp (no submitted command list wrote it since it was last read)");
        }
        out[i] = uint64_t(double(pairs[2 * i]) * period + 0.5);
    }
    vkResetQueryPool(m_deviceVk.vkDevice(), m_pool, first, count);
    return {};
}

}  // namespace facet::rhi::vk
