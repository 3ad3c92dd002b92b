#include "TextureVk.h"

#include <algorithm>

#include "DeviceVk.h"

namespace facet::rhi::vk {

TextureVk::TextureVk(DeviceVk& device, const TextureDesc& desc) : Texture(device, desc), m_deviceVk(device) {}

TextureVk::~TextureVk() {
    VkDevice device = m_deviceVk.vkDevice();
    for (VkImageView view : m_attachmentViews)
        if (view) vkDestroyImageView(device, view, nullptr);
    for (VkImageView view : m_storageViews)
        if (view) vkDestroyImageView(device, view, nullptr);
    if (m_sampledView) vkDestroyImageView(device, m_sampledView, nullptr);
    if (m_image) vkDestroyImage(device, m_image, nullptr);
    if (m_memory) vkFreeMemory(device, m_memory, nullptr);
}

VkImageLayout TextureVk::attachmentLayout() const {
    return isDepthFormat(m_desc.format) ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL
                                        : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
}

Status TextureVk::createView(VkImageViewType type, uint32_t baseMip, uint32_t mipCount, uint32_t baseLayer,
                             uint32_t layers, VkImageView& out) {
    VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    info.image = m_image;
    info.viewType = type;
    info.format = m_format;
    info.subresourceRange = {m_aspect, baseMip, mipCount, baseLayer, layers};
    FACET_VK_TRY("createTexture '" + m_desc.label + "'", vkCreateImageView(m_deviceVk.vkDevice(), &info, nullptr, &out));
    return {};
}

Status TextureVk::init() {
    const std::string what = "createTexture '" + m_desc.label + "'";
    m_format = toVkFormat(m_desc.format);
    m_aspect = aspectOf(m_desc.format);
    const bool depth = isDepthFormat(m_desc.format);
    const bool sampled = hasFlag(m_desc.usage, TextureUsage::Sampled);
    const bool target = hasFlag(m_desc.usage, TextureUsage::RenderTarget);
    const bool storage = hasFlag(m_desc.usage, TextureUsage::Storage);

    // Refuse what the format cannot do here, with a message, rather than leave it to undefined behaviour.
    VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_TRANSFER_SRC_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
    if (sampled) needed |= VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
    if (target)
        needed |= depth ? VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT : VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT;
    if (storage) needed |= VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT;
    VkFormatFeatureFlags supported = m_deviceVk.formatFeatures(m_format);
    if ((supported & needed) != needed)
        return makeError("vulkan: " + what + ": format " + std::string(formatName(m_desc.format)) +
                         " does not support the requested usage on this device");

    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.flags = m_desc.type == TextureType::TextureCube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0;
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = m_format;
    info.extent = {m_desc.width, m_desc.height, 1};
    info.mipLevels = m_desc.mipLevels;
    info.arrayLayers = layerCount();
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    if (sampled) info.usage |= VK_IMAGE_USAGE_SAMPLED_BIT;
    if (target)
        info.usage |= depth ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT : VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    if (storage) info.usage |= VK_IMAGE_USAGE_STORAGE_BIT;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageFormatProperties limits{};
    VkResult fits = vkGetPhysicalDeviceImageFormatProperties(m_deviceVk.physicalDevice(), info.format,
                                                             info.imageType, info.tiling, info.usage, info.flags,
                                                             &limits);
    if (fits != VK_SUCCESS || limits.maxExtent.width < m_desc.width || limits.maxExtent.height < m_desc.height ||
        limits.maxMipLevels < m_desc.mipLevels || limits.maxArrayLayers < info.arrayLayers)
        return makeError("vulkan: " + what + ": the device does not support a " + std::to_string(m_desc.width) +
                         "x" + std::to_string(m_desc.height) + " " + std::string(formatName(m_desc.format)) +
                         " image with this usage and mip count");
    FACET_VK_TRY(what, vkCreateImage(m_deviceVk.vkDevice(), &info, nullptr, &m_image));

    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(m_deviceVk.vkDevice(), m_image, &requirements);
    VkMemoryPropertyFlags got = 0;
    FACET_TRY(m_deviceVk.allocateMemory(requirements, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, what, m_memory, got));
    FACET_VK_TRY(what, vkBindImageMemory(m_deviceVk.vkDevice(), m_image, m_memory, 0));

    const bool cube = m_desc.type == TextureType::TextureCube;
    const VkImageViewType wholeType = cube ? VK_IMAGE_VIEW_TYPE_CUBE : VK_IMAGE_VIEW_TYPE_2D;
    if (sampled) FACET_TRY(createView(wholeType, 0, m_desc.mipLevels, 0, layerCount(), m_sampledView));
    if (storage) {
        m_storageViews.assign(m_desc.mipLevels, VK_NULL_HANDLE);
        for (uint32_t mip = 0; mip < m_desc.mipLevels; ++mip)
            FACET_TRY(createView(wholeType, mip, 1, 0, layerCount(), m_storageViews[mip]));
    }
    if (target) {
        m_attachmentViews.assign(size_t(m_desc.mipLevels) * layerCount(), VK_NULL_HANDLE);
        for (uint32_t mip = 0; mip < m_desc.mipLevels; ++mip)
            for (uint32_t layer = 0; layer < layerCount(); ++layer)
                FACET_TRY(createView(VK_IMAGE_VIEW_TYPE_2D, mip, 1, layer, 1,
                                     m_attachmentViews[mip * layerCount() + layer]));
    }

    if (storage) m_restingLayout = VK_IMAGE_LAYOUT_GENERAL;
    else if (sampled) m_restingLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    else if (target) m_restingLayout = attachmentLayout();
    else if (hasFlag(m_desc.usage, TextureUsage::CopySource)) m_restingLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    else m_restingLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;

    Result<VkCommandBuffer> cmd = m_deviceVk.beginOneShot(what);
    if (!cmd.ok()) return cmd.error();
    VkImageMemoryBarrier2 toResting = barrier(~0u, ~0u, VK_IMAGE_LAYOUT_UNDEFINED, m_restingLayout);
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &toResting;
    vkCmdPipelineBarrier2(cmd.value(), &dep);
    return m_deviceVk.endOneShot(cmd.value(), what);
}

VkImageMemoryBarrier2 TextureVk::barrier(uint32_t mip, uint32_t layer, VkImageLayout from, VkImageLayout to) const {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    b.srcAccessMask = from == VK_IMAGE_LAYOUT_UNDEFINED ? 0 : VK_ACCESS_2_MEMORY_WRITE_BIT;
    b.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    b.dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = m_image;
    b.subresourceRange.aspectMask = m_aspect;
    b.subresourceRange.baseMipLevel = mip == ~0u ? 0 : mip;
    b.subresourceRange.levelCount = mip == ~0u ? m_desc.mipLevels : 1;
    b.subresourceRange.baseArrayLayer = layer == ~0u ? 0 : layer;
    b.subresourceRange.layerCount = layer == ~0u ? layerCount() : 1;
    return b;
}

VkImageMemoryBarrier2 TextureVk::attachmentBarrier(uint32_t mip, uint32_t layer, VkImageLayout from,
                                                   bool leaving) const {
    const bool depth = isDepthFormat(m_desc.format);
    const VkPipelineStageFlags2 stages = depth ? VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                                                     VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT
                                               : VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    const VkAccessFlags2 write =
        depth ? VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT : VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    const VkAccessFlags2 read =
        depth ? VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT : VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT;
    VkImageMemoryBarrier2 b = barrier(mip, layer, from, leaving ? m_restingLayout : attachmentLayout());
    if (leaving) {
        b.srcStageMask = stages;
        b.srcAccessMask = write;
    } else {
        b.dstStageMask = stages;
        b.dstAccessMask = read | write;
    }
    return b;
}

SamplerVk::SamplerVk(DeviceVk& device, const SamplerDesc& desc) : Sampler(device, desc), m_deviceVk(device) {}

SamplerVk::~SamplerVk() {
    if (m_sampler) vkDestroySampler(m_deviceVk.vkDevice(), m_sampler, nullptr);
}

Status SamplerVk::init() {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = toVkFilter(m_desc.magFilter);
    info.minFilter = toVkFilter(m_desc.minFilter);
    info.mipmapMode = toVkMipmapMode(m_desc.mipFilter);
    info.addressModeU = toVkAddressMode(m_desc.addressU);
    info.addressModeV = toVkAddressMode(m_desc.addressV);
    info.addressModeW = toVkAddressMode(m_desc.addressW);
    // Anisotropy is a request, not a requirement: without the feature the sampler silently filters without it.
    if (m_deviceVk.anisotropyEnabled() && m_desc.maxAnisotropy > 1.0f) {
        info.anisotropyEnable = VK_TRUE;
        info.maxAnisotropy = std::min(m_desc.maxAnisotropy, m_deviceVk.properties().limits.maxSamplerAnisotropy);
    } else {
        info.maxAnisotropy = 1.0f;
    }
    info.compareEnable = m_desc.compareEnable ? VK_TRUE : VK_FALSE;
    info.compareOp = toVkCompareOp(m_desc.compareOp);
    info.minLod = m_desc.minLod;
    info.maxLod = m_desc.maxLod;
    info.borderColor = toVkBorderColor(m_desc.borderColor);
    FACET_VK_TRY("createSampler '" + m_desc.label + "'",
                 vkCreateSampler(m_deviceVk.vkDevice(), &info, nullptr, &m_sampler));
    return {};
}

}  // namespace facet::rhi::vk
