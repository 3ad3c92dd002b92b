#pragma once
// A Scene's data on the device: one vertex and one index buffer per primitive, one texture per image (with its
// full mip chain, made on the CPU: MipChain.h), the default textures materials without a map bind instead, and
// one sampler per distinct SamplerSettings. Shared by every design, so they differ only in how they bind
// parameters.
#include <array>
#include <vector>

#include "facet/render/Scene.h"
#include "facet/rhi/Device.h"

namespace facet::render {

/// What a material slot holds when the material has no texture for it.
enum class DefaultTexture : uint8_t { White, FlatNormal, Count };

struct GpuPrimitive {
    rhi::Ref<rhi::Buffer> vertices;
    rhi::Ref<rhi::Buffer> indices;
    uint32_t indexCount = 0;
};

class GpuScene {
public:
    /// Uploads everything (synchronous transfers; load time only).
    static Result<GpuScene> upload(rhi::Device& device, const Scene& scene);

    const std::vector<GpuPrimitive>& primitives() const { return m_primitives; }
    /// The scene image `index`, or the default when index is -1.
    const rhi::Ref<rhi::Texture>& texture(int32_t index, DefaultTexture fallback) const {
        return index >= 0 ? m_textures[size_t(index)] : m_defaults[size_t(fallback)];
    }
    /// The sampler for a material's settings.
    const rhi::Ref<rhi::Sampler>& sampler(const SamplerSettings& settings) const {
        return m_samplers[samplerIndex(settings)];
    }
    size_t textureBytes() const { return m_textureBytes; }
    size_t geometryBytes() const { return m_geometryBytes; }

private:
    static constexpr size_t kLinearBit = 1, kRepeatBit = 2, kMipmapsBit = 4;
    static size_t samplerIndex(const SamplerSettings& s) {
        return (s.linear ? kLinearBit : 0) | (s.repeat ? kRepeatBit : 0) | (s.mipmaps ? kMipmapsBit : 0);
    }
    std::vector<GpuPrimitive> m_primitives;
    std::vector<rhi::Ref<rhi::Texture>> m_textures;
    std::array<rhi::Ref<rhi::Texture>, size_t(DefaultTexture::Count)> m_defaults;
    std::array<rhi::Ref<rhi::Sampler>, 8> m_samplers;
    size_t m_textureBytes = 0;
    size_t m_geometryBytes = 0;
};

}  // namespace facet::render
