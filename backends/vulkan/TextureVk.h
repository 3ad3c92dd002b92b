#pragma once
// TextureVk (2D and cube images with their views) and SamplerVk.
//
// Every texture has a resting layout chosen from its usage, entered once at creation. Anything that needs
// another layout (render passes, copies, uploads) transitions the touched subresources there and back inside
// the same command buffer, so command lists never depend on what ran before them and descriptors can name
// the resting layout.
#include <vulkan/vulkan.h>

#include <vector>

#include "facet/common/Result.h"
#include "facet/rhi/Resources.h"

namespace facet::rhi::vk {

class DeviceVk;

class TextureVk final : public Texture {
public:
    TextureVk(DeviceVk& device, const TextureDesc& desc);
    ~TextureVk() override;
    Status init();

    VkImage image() const { return m_image; }
    VkFormat vkFormat() const { return m_format; }
    VkImageAspectFlags aspect() const { return m_aspect; }
    /// Storage -> GENERAL, else Sampled -> SHADER_READ_ONLY_OPTIMAL, else the attachment or transfer layout.
    VkImageLayout restingLayout() const { return m_restingLayout; }
    VkImageLayout attachmentLayout() const;
    /// All mips and layers; CUBE for cube maps. Null unless the texture is Sampled.
    VkImageView sampledView() const { return m_sampledView; }
    /// One mip level, all layers. Null unless the texture has Storage usage.
    VkImageView storageView(uint32_t mip) const { return m_storageViews[mip]; }
    /// One mip level of one layer, as a 2D view. Null unless the texture is a RenderTarget.
    VkImageView attachmentView(uint32_t mip, uint32_t layer) const {
        return m_attachmentViews[mip * layerCount() + layer];
    }

    /// A barrier for one subresource (layer ~0u = all layers, mip ~0u = all mips) from `from` to `to`, with
    /// conservative access masks: everything before is made visible to everything after.
    VkImageMemoryBarrier2 barrier(uint32_t mip, uint32_t layer, VkImageLayout from, VkImageLayout to) const;
    /// Render-pass edges: into the attachment layout (waiting for any earlier work, blocking only the
    /// attachment stages) or, with `leaving`, from it back to the resting layout (for any later work).
    VkImageMemoryBarrier2 attachmentBarrier(uint32_t mip, uint32_t layer, VkImageLayout from, bool leaving) const;

private:
    Status createView(VkImageViewType type, uint32_t baseMip, uint32_t mipCount, uint32_t baseLayer,
                      uint32_t layers, VkImageView& out);

    DeviceVk& m_deviceVk;
    VkImage m_image = VK_NULL_HANDLE;
    VkDeviceMemory m_memory = VK_NULL_HANDLE;
    VkFormat m_format = VK_FORMAT_UNDEFINED;
    VkImageAspectFlags m_aspect = 0;
    VkImageLayout m_restingLayout = VK_IMAGE_LAYOUT_GENERAL;
    VkImageView m_sampledView = VK_NULL_HANDLE;
    std::vector<VkImageView> m_storageViews;
    std::vector<VkImageView> m_attachmentViews;
};

class SamplerVk final : public Sampler {
public:
    SamplerVk(DeviceVk& device, const SamplerDesc& desc);
    ~SamplerVk() override;
    Status init();
    VkSampler handle() const { return m_sampler; }

private:
    DeviceVk& m_deviceVk;
    VkSampler m_sampler = VK_NULL_HANDLE;
};

}  // namespace facet::rhi::vk
