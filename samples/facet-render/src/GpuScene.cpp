#include "facet/render/GpuScene.h"

#include "facet/render/MipChain.h"

namespace facet::render {

using namespace rhi;

namespace {

/// A texture with level 0 from `rgba8` and the levels below it from `mips` (none for a 1x1 default).
Result<Ref<Texture>> uploadTexture(Device& device, uint32_t width, uint32_t height, const uint8_t* rgba8, bool srgb,
                                   const std::vector<MipLevel>& mips, std::string label) {
    TextureDesc desc;
    desc.width = width;
    desc.height = height;
    desc.mipLevels = 1 + uint32_t(mips.size());
    desc.format = srgb ? Format::RGBA8Srgb : Format::RGBA8Unorm;
    desc.usage = TextureUsage::Sampled | TextureUsage::CopyDestination;
    desc.label = std::move(label);
    auto texture = device.createTexture(desc);
    if (!texture.ok()) return texture;
    FACET_TRY(device.writeTexture(texture.value(), 0, 0, rgba8, uint64_t(width) * height * 4));
    for (size_t i = 0; i < mips.size(); ++i)
        FACET_TRY(device.writeTexture(texture.value(), uint32_t(i + 1), 0, mips[i].rgba8.data(), mips[i].rgba8.size()));
    return texture;
}

}  // namespace

Result<GpuScene> GpuScene::upload(Device& device, const Scene& scene) {
    GpuScene gpu;
    gpu.m_primitives.reserve(scene.primitives.size());
    for (size_t i = 0; i < scene.primitives.size(); ++i) {
        const Primitive& p = scene.primitives[i];
        GpuPrimitive out;
        BufferDesc vb;
        vb.size = p.vertices.size() * sizeof(Vertex);
        vb.usage = BufferUsage::Vertex | BufferUsage::CopyDestination;
        vb.label = "primitive " + std::to_string(i) + " vertices";
        auto vertices = device.createBuffer(vb, p.vertices.data());
        if (!vertices.ok()) return vertices.error();
        BufferDesc ib;
        ib.size = p.indices.size() * sizeof(uint32_t);
        ib.usage = BufferUsage::Index | BufferUsage::CopyDestination;
        ib.label = "primitive " + std::to_string(i) + " indices";
        auto indices = device.createBuffer(ib, p.indices.data());
        if (!indices.ok()) return indices.error();
        out.vertices = vertices.value();
        out.indices = indices.value();
        out.indexCount = uint32_t(p.indices.size());
        gpu.m_geometryBytes += vb.size + ib.size;
        gpu.m_primitives.push_back(std::move(out));
    }
    for (const ImageData& image : scene.images) {
        // Every image gets its full chain; a sampler without mipmapping reads level 0 only (maxLod 0).
        const std::vector<MipLevel> mips = buildMipChain(image);
        auto texture = uploadTexture(device, image.width, image.height, image.rgba8.data(), image.srgb, mips, image.name);
        if (!texture.ok()) return makeError("image '" + image.name + "': " + texture.message());
        gpu.m_textures.push_back(texture.value());
        gpu.m_textureBytes += image.rgba8.size();
        for (const MipLevel& level : mips) gpu.m_textureBytes += level.rgba8.size();
    }
    const uint8_t white[4] = {255, 255, 255, 255};
    const uint8_t flatNormal[4] = {128, 128, 255, 255};
    auto whiteTexture = uploadTexture(device, 1, 1, white, false, {}, "default white");
    if (!whiteTexture.ok()) return whiteTexture.error();
    auto normalTexture = uploadTexture(device, 1, 1, flatNormal, false, {}, "default flat normal");
    if (!normalTexture.ok()) return normalTexture.error();
    gpu.m_defaults[size_t(DefaultTexture::White)] = whiteTexture.value();
    gpu.m_defaults[size_t(DefaultTexture::FlatNormal)] = normalTexture.value();
    for (size_t i = 0; i < gpu.m_samplers.size(); ++i) {
        SamplerSettings settings;
        settings.linear = i & kLinearBit;
        settings.repeat = i & kRepeatBit;
        settings.mipmaps = i & kMipmapsBit;
        SamplerDesc desc;
        desc.minFilter = desc.magFilter = settings.linear ? Filter::Linear : Filter::Nearest;
        // Mipmapped: trilinear with linear filtering (glTF's LINEAR_MIPMAP_LINEAR), nearest level otherwise.
        // Not mipmapped: level 0 only, as glTF's LINEAR and NEAREST minification filters mean.
        desc.mipFilter = settings.mipmaps && settings.linear ? Filter::Linear : Filter::Nearest;
        desc.maxLod = settings.mipmaps ? 1000.0f : 0.0f;
        desc.addressU = desc.addressV = desc.addressW = settings.repeat ? AddressMode::Repeat : AddressMode::ClampToEdge;
        desc.label = std::string("material sampler ") + (settings.linear ? "linear" : "nearest") +
                     (settings.repeat ? " repeat" : " clamp") + (settings.mipmaps ? " mipmapped" : "");
        auto sampler = device.createSampler(desc);
        if (!sampler.ok()) return sampler.error();
        gpu.m_samplers[i] = sampler.value();
    }
    return gpu;
}

}  // namespace facet::render
