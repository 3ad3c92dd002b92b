#include "facet/rhi/CommandEncoder.h"

#include <atomic>

#include "facet/rhi/Device.h"

namespace facet::rhi {

// Encoders of different devices may live on different threads: the id counter is shared, so atomic.
static uint64_t nextEncoderId() {
    static std::atomic<uint64_t> counter{0};
    return ++counter;
}

CommandEncoder::CommandEncoder(Device& device) : m_device(device), m_encoderId(nextEncoderId()) {}

void CommandEncoder::fail(const char* call, std::string message) {
    if (!m_error) m_error = Error{std::string(call) + ": " + std::move(message)};
}

void CommandEncoder::beginRenderPass(const RenderPassDesc& desc) {
    if (failed()) return;
    if (m_inRenderPass) return fail("beginRenderPass", "a render pass is already open");
    if (desc.colors.empty() && !desc.depth) return fail("beginRenderPass", "no attachments");
    if (desc.colors.size() > kMaxColorAttachments)
        return fail("beginRenderPass", "more than " + std::to_string(kMaxColorAttachments) + " color attachments");
    uint32_t width = 0, height = 0;
    auto checkSize = [&](const Texture& t, uint32_t mip, const char* what) {
        uint32_t w = t.mipWidth(mip), h = t.mipHeight(mip);
        if (width == 0) width = w, height = h;
        if (w != width || h != height) {
            fail("beginRenderPass", std::string(what) + " '" + t.desc().label + "' is " + std::to_string(w) + "x" +
                                        std::to_string(h) + ", other attachments are " + std::to_string(width) +
                                        "x" + std::to_string(height));
            return false;
        }
        return true;
    };
    for (const ColorAttachment& color : desc.colors) {
        if (!color.texture) return fail("beginRenderPass", "color attachment texture is null");
        const TextureDesc& t = color.texture->desc();
        if (!hasFlag(t.usage, TextureUsage::RenderTarget) || isDepthFormat(t.format))
            return fail("beginRenderPass", "texture '" + t.label + "' is not a color render target");
        if (color.mipLevel >= t.mipLevels || color.layer >= color.texture->layerCount())
            return fail("beginRenderPass", "attachment mip or layer out of range for '" + t.label + "'");
        if (!checkSize(*color.texture, color.mipLevel, "color attachment")) return;
        keepAlive(color.texture);
    }
    if (desc.depth) {
        if (!desc.depth->texture) return fail("beginRenderPass", "depth attachment texture is null");
        const TextureDesc& t = desc.depth->texture->desc();
        if (!hasFlag(t.usage, TextureUsage::RenderTarget) || !isDepthFormat(t.format))
            return fail("beginRenderPass", "texture '" + t.label + "' is not a depth render target");
        if (!checkSize(*desc.depth->texture, 0, "depth attachment")) return;
        keepAlive(desc.depth->texture);
    }
    m_inRenderPass = true;
    m_pass = desc;
    m_passWidth = width;
    m_passHeight = height;
    beginRenderPassImpl(desc, width, height);
}

void CommandEncoder::endRenderPass() {
    if (failed()) return;
    if (!m_inRenderPass) return fail("endRenderPass", "no render pass is open");
    m_inRenderPass = false;
    m_pass = RenderPassDesc{};
    endRenderPassImpl();
}

void CommandEncoder::setViewport(const Viewport& viewport) {
    if (failed()) return;
    if (!m_inRenderPass) return fail("setViewport", "called outside a render pass");
    if (viewport.width <= 0 || viewport.height <= 0) return fail("setViewport", "empty viewport");
    setViewportImpl(viewport);
}

void CommandEncoder::setScissor(int32_t x, int32_t y, uint32_t width, uint32_t height) {
    if (failed()) return;
    if (!m_inRenderPass) return fail("setScissor", "called outside a render pass");
    if (x < 0 || y < 0) return fail("setScissor", "negative scissor origin");
    setScissorImpl(x, y, width, height);
}

void CommandEncoder::setPipeline(const Ref<Pipeline>& pipeline) {
    if (failed()) return;
    if (!pipeline) return fail("setPipeline", "pipeline is null");
    if (&pipeline->device() != &m_device) return fail("setPipeline", "pipeline belongs to another device");
    if (pipeline.get() == m_pipeline) return;
    m_pipeline = pipeline.get();
    m_blocksNeedCheck = true;
    keepAlive(pipeline);
    setPipelineImpl(*pipeline);
}

void CommandEncoder::setBlock(uint32_t index, const Ref<ParameterBlock>& block) {
    if (failed()) return;
    if (index >= kMaxBlocks)
        return fail("setBlock", "block index " + std::to_string(index) + " is beyond the maximum " +
                                    std::to_string(kMaxBlocks - 1));
    if (!block) return fail("setBlock", "block is null");
    if (!block->committed())
        return fail("setBlock", "block '" + block->layout()->name() + "' has uncommitted changes; call commit()");
    if (&block->device() != &m_device) return fail("setBlock", "block belongs to another device");
    ParameterBlock* raw = block.get();
    if (m_blocks[index] == raw) return;
    m_blocks[index] = raw;
    m_boundBlockMask |= 1u << index;
    m_blocksNeedCheck = true;
    // A block is kept alive once per recording: its lastUse tag tells whether this encoder already holds it.
    if (raw->m_recordingEncoderId != m_encoderId) {
        raw->m_recordingEncoderId = m_encoderId;
        m_usedBlocks.push_back(block);
        m_usedGenerations.push_back(raw->resourceGeneration());
    }
    setBlockImpl(index, *raw);
}

void CommandEncoder::setVertexBuffer(uint32_t slot, const Ref<Buffer>& buffer, uint64_t offset) {
    if (failed()) return;
    if (slot >= kMaxVertexBuffers) return fail("setVertexBuffer", "slot " + std::to_string(slot) + " out of range");
    if (!buffer) return fail("setVertexBuffer", "buffer is null");
    if (!hasFlag(buffer->desc().usage, BufferUsage::Vertex))
        return fail("setVertexBuffer", "buffer '" + buffer->desc().label + "' was not created with Vertex usage");
    if (offset >= buffer->size()) return fail("setVertexBuffer", "offset beyond the end of the buffer");
    m_boundVertexBufferMask |= 1u << slot;
    keepAlive(buffer);
    setVertexBufferImpl(slot, *buffer, offset);
}

void CommandEncoder::setIndexBuffer(const Ref<Buffer>& buffer, IndexFormat format, uint64_t offset) {
    if (failed()) return;
    if (!buffer) return fail("setIndexBuffer", "buffer is null");
    if (!hasFlag(buffer->desc().usage, BufferUsage::Index))
        return fail("setIndexBuffer", "buffer '" + buffer->desc().label + "' was not created with Index usage");
    uint32_t indexSize = format == IndexFormat::Uint16 ? 2 : 4;
    if (offset % indexSize) return fail("setIndexBuffer", "offset is not a multiple of the index size");
    m_indexBufferSet = true;
    keepAlive(buffer);
    setIndexBufferImpl(*buffer, format, offset);
}

bool CommandEncoder::checkBlocksForPipeline(const char* call) {
    const ShaderProgram& program = *m_pipeline->program();
    for (uint32_t i = 0; i < program.blockCount(); ++i) {
        if (!(m_boundBlockMask & (1u << i))) {
            fail(call, "program '" + program.desc().label + "' needs a block at index " + std::to_string(i) +
                           " (layout '" + program.blockLayout(i)->name() + "'), none is bound");
            return false;
        }
        // Layouts are deduplicated, so equal content means the same object.
        if (m_blocks[i]->layout() != program.blockLayout(i)) {
            fail(call, "block at index " + std::to_string(i) + " has layout '" + m_blocks[i]->layout()->name() +
                           "', but program '" + program.desc().label + "' expects layout '" +
                           program.blockLayout(i)->name() + "'");
            return false;
        }
        if (!m_blocks[i]->committed()) {
            fail(call, "block '" + m_blocks[i]->layout()->name() + "' was changed after being bound; commit it");
            return false;
        }
    }
    m_blocksNeedCheck = false;
    return true;
}

bool CommandEncoder::checkDrawState(const char* call) {
    if (failed()) return false;
    if (!m_inRenderPass) return fail(call, "called outside a render pass"), false;
    if (!m_pipeline) return fail(call, "no pipeline is set"), false;
    if (m_pipeline->isCompute()) return fail(call, "the current pipeline is a compute pipeline"), false;
    if (m_blocksNeedCheck) {
        if (!checkBlocksForPipeline(call)) return false;
        const GraphicsPipelineDesc& g = m_pipeline->graphicsDesc();
        bool formatsMatch = g.colorFormats.size() == m_pass.colors.size();
        for (size_t i = 0; formatsMatch && i < g.colorFormats.size(); ++i)
            formatsMatch = g.colorFormats[i] == m_pass.colors[i].texture->desc().format;
        Format passDepth = m_pass.depth ? m_pass.depth->texture->desc().format : Format::Undefined;
        if (!formatsMatch || g.depthFormat != passDepth)
            return fail(call, "pipeline '" + g.label + "' attachment formats do not match the render pass"), false;
        uint32_t needed = 0;
        for (const VertexAttributeDesc& a : g.attributes) needed |= 1u << a.bufferIndex;
        if ((needed & m_boundVertexBufferMask) != needed)
            return fail(call, "pipeline '" + g.label + "' reads a vertex buffer slot that is not bound"), false;
    }
    return true;
}

void CommandEncoder::draw(uint32_t vertexCount, uint32_t instanceCount, uint32_t firstVertex,
                          uint32_t firstInstance) {
    if (!checkDrawState("draw")) return;
    drawImpl(vertexCount, instanceCount, firstVertex, firstInstance);
}

void CommandEncoder::drawIndexed(uint32_t indexCount, uint32_t instanceCount, uint32_t firstIndex,
                                 int32_t vertexOffset, uint32_t firstInstance) {
    if (!checkDrawState("drawIndexed")) return;
    if (!m_indexBufferSet) return fail("drawIndexed", "no index buffer is set");
    drawIndexedImpl(indexCount, instanceCount, firstIndex, vertexOffset, firstInstance);
}

void CommandEncoder::dispatch(uint32_t groupsX, uint32_t groupsY, uint32_t groupsZ) {
    if (failed()) return;
    if (m_inRenderPass) return fail("dispatch", "called inside a render pass");
    if (!m_pipeline) return fail("dispatch", "no pipeline is set");
    if (!m_pipeline->isCompute()) return fail("dispatch", "the current pipeline is a graphics pipeline");
    if (m_blocksNeedCheck && !checkBlocksForPipeline("dispatch")) return;
    if (groupsX == 0 || groupsY == 0 || groupsZ == 0) return;
    dispatchImpl(groupsX, groupsY, groupsZ);
}

void CommandEncoder::copyBuffer(const Ref<Buffer>& source, uint64_t sourceOffset, const Ref<Buffer>& destination,
                                uint64_t destinationOffset, uint64_t size) {
    if (failed()) return;
    if (m_inRenderPass) return fail("copyBuffer", "called inside a render pass");
    if (!source || !destination) return fail("copyBuffer", "buffer is null");
    if (!hasFlag(source->desc().usage, BufferUsage::CopySource))
        return fail("copyBuffer", "source '" + source->desc().label + "' lacks CopySource usage");
    if (!hasFlag(destination->desc().usage, BufferUsage::CopyDestination))
        return fail("copyBuffer", "destination '" + destination->desc().label + "' lacks CopyDestination usage");
    if (sourceOffset + size > source->size() || destinationOffset + size > destination->size())
        return fail("copyBuffer", "range out of bounds");
    if (size == 0) return;
    keepAlive(source);
    keepAlive(destination);
    copyBufferImpl(*source, sourceOffset, *destination, destinationOffset, size);
}

void CommandEncoder::copyTextureToBuffer(const Ref<Texture>& source, uint32_t mipLevel, uint32_t layer,
                                         const Ref<Buffer>& destination, uint64_t destinationOffset) {
    if (failed()) return;
    if (m_inRenderPass) return fail("copyTextureToBuffer", "called inside a render pass");
    if (!source || !destination) return fail("copyTextureToBuffer", "null argument");
    const TextureDesc& t = source->desc();
    if (!hasFlag(t.usage, TextureUsage::CopySource))
        return fail("copyTextureToBuffer", "texture '" + t.label + "' lacks CopySource usage");
    if (!hasFlag(destination->desc().usage, BufferUsage::CopyDestination))
        return fail("copyTextureToBuffer", "buffer '" + destination->desc().label + "' lacks CopyDestination usage");
    if (mipLevel >= t.mipLevels || layer >= source->layerCount())
        return fail("copyTextureToBuffer", "mip level or layer out of range");
    uint64_t bytes = uint64_t(source->mipWidth(mipLevel)) * source->mipHeight(mipLevel) * formatTexelSize(t.format);
    if (destinationOffset + bytes > destination->size() || destinationOffset % 4)
        return fail("copyTextureToBuffer", "destination range out of bounds or misaligned");
    keepAlive(source);
    keepAlive(destination);
    copyTextureToBufferImpl(*source, mipLevel, layer, *destination, destinationOffset);
}

void CommandEncoder::writeTimestamp(const Ref<QueryPool>& pool, uint32_t index) {
    if (failed()) return;
    if (!pool) return fail("writeTimestamp", "query pool is null");
    if (index >= pool->count())
        return fail("writeTimestamp", "index " + std::to_string(index) + " out of range (pool has " +
                                          std::to_string(pool->count()) + ")");
    if (!m_device.info().limits.timestamps) return fail("writeTimestamp", "the device has no timestamps");
    keepAlive(pool);
    writeTimestampImpl(*pool, index);
}

Status CommandList::checkBlocksUnchanged() const {
    for (size_t i = 0; i < m_blocks.size(); ++i) {
        if (!m_blocks[i]->committed())
            return makeError("submit: block '" + m_blocks[i]->layout()->name() +
                             "' was changed after recording and not committed again");
        if (m_blocks[i]->resourceGeneration() != m_blockGenerations[i])
            return makeError("submit: block '" + m_blocks[i]->layout()->name() +
                             "' had a resource replaced after this command list recorded it; record the list "
                             "again (changing only uniform values and committing keeps recorded lists valid)");
    }
    return {};
}

Result<Ref<CommandList>> CommandEncoder::finish() {
    if (m_finished) return makeError("finish: the encoder was already finished");
    m_finished = true;
    if (!m_error && m_inRenderPass) fail("finish", "a render pass is still open");
    // Release the recording tags so the blocks can join the next recording.
    for (const Ref<ParameterBlock>& block : m_usedBlocks) block->m_recordingEncoderId = 0;
    if (m_error) return *m_error;
    Result<Ref<CommandList>> list = finishImpl();
    if (!list.ok()) return list;
    list.value()->m_blocks = std::move(m_usedBlocks);
    list.value()->m_blockGenerations = std::move(m_usedGenerations);
    list.value()->m_keepAlive = std::move(m_keepAlive);
    return list;
}

}  // namespace facet::rhi
