#include "Scenes.h"

namespace facet::test::scene {

using namespace rhi;

Result<Ref<Texture>> colorTarget(Device& device, Format format) {
    TextureDesc desc;
    desc.format = format;
    desc.width = desc.height = kSize;
    desc.usage = TextureUsage::RenderTarget | TextureUsage::CopySource;
    desc.label = "color target";
    return device.createTexture(desc);
}

Result<Ref<Buffer>> vertexBuffer(Device& device, const void* data, size_t size, BufferUsage usage) {
    BufferDesc desc;
    desc.size = size;
    desc.usage = usage;
    desc.label = "vertices";
    return device.createBuffer(desc, data);
}

Result<Image> renderPass(Device& device, const Ref<Texture>& target,
                         const std::function<void(CommandEncoder&)>& body, const float clear[4],
                         const Ref<Texture>& depth) {
    std::unique_ptr<CommandEncoder> encoder = device.createCommandEncoder();
    RenderPassDesc pass;
    ColorAttachment color;
    color.texture = target;
    for (int i = 0; i < 4; ++i) color.clearColor[i] = clear[i];
    pass.colors.push_back(color);
    if (depth) pass.depth = DepthAttachment{depth, LoadOp::Clear, StoreOp::Store, 1.0f};
    encoder->beginRenderPass(pass);
    body(*encoder);
    encoder->endRenderPass();
    Result<Ref<CommandList>> list = encoder->finish();
    if (!list.ok()) return list.error();
    FACET_TRY(device.submit(list.value()));
    FACET_TRY(device.waitIdle());
    return readImage(device, target);
}

Result<Ref<Texture>> texture(Device& device, uint32_t width, uint32_t height, const std::vector<uint32_t>& texels,
                             const std::string& label) {
    TextureDesc desc;
    desc.width = width;
    desc.height = height;
    desc.usage = TextureUsage::Sampled | TextureUsage::CopyDestination;
    desc.label = label;
    Result<Ref<Texture>> tex = device.createTexture(desc);
    if (!tex.ok()) return tex;
    FACET_TRY(device.writeTexture(tex.value(), 0, 0, texels.data(), texels.size() * 4));
    return tex;
}

}  // namespace facet::test::scene
