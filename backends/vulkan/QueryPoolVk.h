#pragma once
// QueryPoolVk: a timestamp query pool. Slots are reset on the host (hostQueryReset) at creation and after
// each read, so no command list needs a reset command and a list can be recorded before or after a read.
#include <vulkan/vulkan.h>

#include "facet/common/Result.h"
#include "facet/rhi/Resources.h"

namespace facet::rhi::vk {

class DeviceVk;

class QueryPoolVk final : public QueryPool {
public:
    QueryPoolVk(DeviceVk& device, uint32_t count);
    ~QueryPoolVk() override;
    Status init();
    VkQueryPool handle() const { return m_pool; }
    /// Reads slots [first, first + count) in nanoseconds and resets them.
    Status read(uint32_t first, uint32_t count, uint64_t* out);

private:
    DeviceVk& m_deviceVk;
    VkQueryPool m_pool = VK_NULL_HANDLE;
};

}  // namespace facet::rhi::vk
