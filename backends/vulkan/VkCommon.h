#pragma once
// Small helpers shared by the Vulkan backend files: VkResult checking and the rhi -> Vulkan enum mappings.
#include <vulkan/vulkan.h>

#include <string>

#include "facet/common/Result.h"
#include "facet/rhi/BlockLayout.h"
#include "facet/rhi/CommandEncoder.h"
#include "facet/rhi/Program.h"
#include "facet/rhi/Resources.h"
#include "facet/rhi/Types.h"

namespace facet::rhi::vk {

/// "VK_ERROR_OUT_OF_DEVICE_MEMORY" etc., for messages.
const char* vkResultName(VkResult result);

/// "vulkan: <what>: <call> failed with VK_ERROR_..."; the message names the object and the failing call.
Error vkError(const std::string& what, const char* call, VkResult result);

/// Returns an Error from the enclosing function when a Vulkan call fails.
#define FACET_VK_TRY(what, call)                                                    \
    do {                                                                            \
        VkResult facetVkResult_ = (call);                                           \
        if (facetVkResult_ < 0) return ::facet::rhi::vk::vkError(what, #call, facetVkResult_); \
    } while (0)

VkFormat toVkFormat(Format format);
VkImageAspectFlags aspectOf(Format format);
VkFormat toVkVertexFormat(VertexFormat format);
VkFilter toVkFilter(Filter filter);
VkSamplerMipmapMode toVkMipmapMode(Filter filter);
VkSamplerAddressMode toVkAddressMode(AddressMode mode);
VkCompareOp toVkCompareOp(CompareOp op);
VkBorderColor toVkBorderColor(const float rgba[4]);
VkPrimitiveTopology toVkTopology(PrimitiveTopology topology);
VkCullModeFlags toVkCullMode(CullMode mode);
VkFrontFace toVkFrontFace(FrontFace face);
VkBlendFactor toVkBlendFactor(BlendFactor factor);
VkBlendOp toVkBlendOp(BlendOp op);
VkIndexType toVkIndexType(IndexFormat format);
VkAttachmentLoadOp toVkLoadOp(LoadOp op);
VkAttachmentStoreOp toVkStoreOp(StoreOp op);
VkShaderStageFlagBits toVkShaderStage(ShaderStage stage);
VkShaderStageFlags toVkShaderStages(ShaderStageFlags stages);
VkDescriptorType toVkDescriptorType(SlotKind kind);

/// The full-memory barrier used around dispatches and copies: every earlier write is made visible to every
/// later read or write. Coarse on purpose: it keeps command lists self-contained whatever ran before.
VkMemoryBarrier2 fullMemoryBarrier();
void cmdFullBarrier(VkCommandBuffer cmd);

}  // namespace facet::rhi::vk
