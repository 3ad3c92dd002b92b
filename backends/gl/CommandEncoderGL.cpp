#include "CommandEncoderGL.h"

#include "BufferGL.h"
#include "ParameterBlockGL.h"
#include "PipelineGL.h"
#include "QueryPoolGL.h"
#include "TextureGL.h"

namespace facet::rhi::gl {

void CommandEncoderGL::beginRenderPassImpl(const RenderPassDesc& desc, uint32_t width, uint32_t height) {
    PassGL pass;
    pass.width = width;
    pass.height = height;
    pass.framebuffer.colorCount = uint32_t(desc.colors.size());
    for (uint32_t i = 0; i < desc.colors.size(); ++i) {
        const ColorAttachment& color = desc.colors[i];
        const auto& texture = static_cast<const TextureGL&>(*color.texture);
        pass.framebuffer.colors[i] = texture.name();
        pass.framebuffer.colorMips[i] = uint8_t(color.mipLevel);
        pass.framebuffer.colorLayers[i] = uint8_t(color.layer);
        pass.framebuffer.colorIsCube[i] = texture.desc().type == TextureType::TextureCube;
        pass.colorLoad[i] = color.load;
        pass.colorIsUint[i] = texture.desc().format == Format::R32Uint;
        for (int c = 0; c < 4; ++c) pass.clearColor[i][c] = color.clearColor[c];
    }
    if (desc.depth) {
        pass.framebuffer.depth = static_cast<const TextureGL&>(*desc.depth->texture).name();
        pass.depthLoad = desc.depth->load;
        pass.clearDepth = desc.depth->clearDepth;
    }
    push(CmdOp::BeginPass).pass = uint32_t(m_passes.size());
    m_passes.push_back(pass);
}

void CommandEncoderGL::endRenderPassImpl() { push(CmdOp::EndPass); }

void CommandEncoderGL::setViewportImpl(const Viewport& v) {
    push(CmdOp::SetViewport).viewport = {v.x, v.y, v.width, v.height, v.minDepth, v.maxDepth};
}

void CommandEncoderGL::setScissorImpl(int32_t x, int32_t y, uint32_t width, uint32_t height) {
    push(CmdOp::SetScissor).scissor = {x, y, width, height};
}

void CommandEncoderGL::setPipelineImpl(Pipeline& pipeline) {
    push(CmdOp::SetPipeline).pipeline = &static_cast<PipelineGL&>(pipeline);
}

void CommandEncoderGL::setBlockImpl(uint32_t index, ParameterBlock& block) {
    push(CmdOp::SetBlock).block = {index, &static_cast<ParameterBlockGL&>(block)};
}

void CommandEncoderGL::setVertexBufferImpl(uint32_t slot, Buffer& buffer, uint64_t offset) {
    push(CmdOp::SetVertexBuffer).vertexBuffer = {slot, static_cast<BufferGL&>(buffer).name(), offset};
}

void CommandEncoderGL::setIndexBufferImpl(Buffer& buffer, IndexFormat format, uint64_t offset) {
    bool u16 = format == IndexFormat::Uint16;
    push(CmdOp::SetIndexBuffer).indexBuffer = {static_cast<BufferGL&>(buffer).name(),
                                               GLenum(u16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT), u16 ? 2u : 4u,
                                               offset};
}

void CommandEncoderGL::drawImpl(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
                                uint32_t firstInstance) {
    push(CmdOp::Draw).draw = {vertexCount, instanceCount, firstVertex, firstInstance};
}

void CommandEncoderGL::drawIndexedImpl(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex,
                                       int32_t vertexOffset, uint32_t firstInstance) {
    push(CmdOp::DrawIndexed).drawIndexed = {indexCount, instanceCount, firstIndex, vertexOffset, firstInstance};
}

void CommandEncoderGL::dispatchImpl(uint32_t x, uint32_t y, uint32_t z) { push(CmdOp::Dispatch).dispatch = {x, y, z}; }

void CommandEncoderGL::copyBufferImpl(Buffer& source, uint64_t sourceOffset, Buffer& destination,
                                      uint64_t destinationOffset, uint64_t size) {
    push(CmdOp::CopyBuffer).copyBuffer = {static_cast<BufferGL&>(source).name(),
                                          static_cast<BufferGL&>(destination).name(), sourceOffset, destinationOffset,
                                          size};
}

void CommandEncoderGL::copyTextureToBufferImpl(Texture& source, uint32_t mipLevel, uint32_t layer, Buffer& destination,
                                               uint64_t destinationOffset) {
    push(CmdOp::CopyTextureToBuffer).copyTexture = {&static_cast<TextureGL&>(source),
                                                    static_cast<BufferGL&>(destination).name(), mipLevel, layer,
                                                    destinationOffset};
}

void CommandEncoderGL::writeTimestampImpl(QueryPool& pool, uint32_t index) {
    push(CmdOp::WriteTimestamp).timestamp = {&static_cast<QueryPoolGL&>(pool), index};
}

Result<Ref<CommandList>> CommandEncoderGL::finishImpl() {
    static_cast<DeviceGL&>(m_device).noteCommandCount(m_commands.size());
    return Ref<CommandList>(std::make_shared<CommandListGL>(m_device, std::move(m_commands), std::move(m_passes)));
}

}  // namespace facet::rhi::gl
