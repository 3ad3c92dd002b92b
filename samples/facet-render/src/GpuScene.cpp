#include "facet/render/GpuScene.h"

namespace facet::render {

using namespace rhi;

namespace {

Result<Ref<Texture>> uploadTexture(Device& device, uint32_t width, uint32_t height, const uint8_t* rgba8, bool srgb,
                                   std::string label) {
    TextureDesc desc;
    desc.width = width;
    desc.height = height;
    desc.format = srgb ? Format::RGBA8Srgb : Format::RGBA8Unorm;
    desc.usage = TextureUsage::Sampled | TextureUsage::CopyDestination;
    desc.label = std::move(label);
    auto texture = device.createTexture(desc);
    if (!texture.ok()) return texture;
    FACET_TRY(device.writeTexture(texture.value(), 0, 0, rgba8, uint64_t(width) * height * 4));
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
        auto texture = uploadTexture(device, image.width, image.height, image.rgba8.data(), image.srgb, image.name);
        if (!texture.ok()) return makeError("image '" + image.name + "': " + texture.message());
        gpu.m_textures.push_back(texture.value());
        gpu.m_textureBytes += image.rgba8.size();
    }
    const uint8_t white[4] = {255, 255, 255, 255};
    const uint8_t flatNormal[4] = {128, 128, 255, 255};
    auto whiteTexture = uploadTexture(device, 1, 1, white, false, "default white");
    if (!whiteTexture.ok()) return whiteTexture.error();
    auto normalTexture = uploadTexture(device, 1, 1, flatNormal, false, "default flat normal");
    if (!normalTexture.ok()) return normalTexture.error();
    gpu.m_defaults[size_t(DefaultTexture::White)] = whiteTexture.value();
    gpu.m_defaults[size_t(DefaultTexture::FlatNormal)] = normalTexture.value();
    for (size_t i = 0; i < gpu.m_samplers.size(); ++i) {
        SamplerDesc desc;
        desc.minFilter = desc.magFilter = (i & 1) ? Filter::Linear : Filter::Nearest;
        desc.mipFilter = Filter::Nearest;  // textures have one level
        desc.addressU = desc.addressV = desc.addressW = (i & 2) ? AddressMode::Repeat : AddressMode::ClampToEdge;
        desc.label = std::string("material sampler ") + ((i & 1) ? "linear" : "nearest") + ((i & 2) ? " repeat" : " clamp");
        auto sampler = device.createSampler(desc);
        if (!sampler.ok()) return sampler.error();
        gpu.m_samplers[i] = sampler.value();
    }
    return gpu;
}

}  // namespace facet::render
