#include "CommandReplayGL.h"

#include <bit>
#include <cstring>

#include "FramebufferCacheGL.h"
#include "QueryPoolGL.h"
#include "TextureGL.h"

namespace facet::rhi::gl {

CommandReplayGL::CommandReplayGL(DeviceGL& device) : m_device(device), m_gl(device.gl()) {
    const DeviceLimits& limits = device.info().limits;
    // Programs are refused at creation when their blocks need more bindings than these, so every bind the
    // replay makes falls inside the shadows.
    auto size = [](BufferShadow& shadow, uint32_t count) {
        shadow.names.resize(count);
        shadow.offsets.resize(count);
        shadow.sizes.resize(count);
    };
    size(m_uniformBuffers, limits.maxUniformBufferBindings);
    size(m_storageBuffers, limits.maxStorageBufferBindings);
    m_textures.resize(limits.maxTextureUnits);
    m_samplers.resize(limits.maxTextureUnits);
    m_images.resize(limits.maxImageUnits);
}

void CommandReplayGL::reset() {
    m_pipeline = nullptr;
    m_pipelineDirty = false;
    std::memset(m_blocks, 0, sizeof(m_blocks));
    m_dirtyBlocks = 0;
    for (VertexBinding& v : m_vertex) v = {};
    m_vertexDirty = 0;
    m_index = {};
    m_indexDirty = false;
    m_passWritesStorage = false;
    m_program = m_vao = m_framebuffer = m_vaoIndex = kUnknown;
    for (VertexBinding& v : m_vaoVertex) v.buffer = kUnknown;
    m_blockProgram = nullptr;
    m_cullEnable = m_depthTest = m_depthWrite = m_scissorTest = -1;
    m_cullFace = m_frontFace = m_depthFunc = kUnknown;
    for (bool& known : m_blendKnown) known = false;
    std::fill(m_uniformBuffers.names.begin(), m_uniformBuffers.names.end(), kUnknown);
    std::fill(m_storageBuffers.names.begin(), m_storageBuffers.names.end(), kUnknown);
    std::fill(m_textures.begin(), m_textures.end(), kUnknown);
    std::fill(m_samplers.begin(), m_samplers.end(), kUnknown);
    std::fill(m_images.begin(), m_images.end(), ParameterBlockGL::ImageBinding{kUnknown, 0, GL_FALSE, GL_NONE});
}

Status CommandReplayGL::execute(const CommandListGL& list) {
    reset();
    const GlFunctions& gl = m_gl;
    const std::vector<PassGL>& passes = list.passes();
    for (const Cmd& cmd : list.commands()) {
        switch (cmd.op) {
            case CmdOp::BeginPass:
                FACET_TRY(beginPass(passes[cmd.pass]));
                break;
            case CmdOp::EndPass:
                endPass();
                break;
            case CmdOp::SetViewport: {
                const CmdViewport& v = cmd.viewport;
                // No y flip: GL window y (lower-left origin) and Vulkan framebuffer y both count memory rows.
                gl.ViewportIndexedf(0, v.x, v.y, v.width, v.height);
                gl.DepthRangeIndexed(0, v.minDepth, v.maxDepth);
                break;
            }
            case CmdOp::SetScissor:
                setScissor(cmd.scissor);
                break;
            case CmdOp::SetPipeline:
                setPipeline(*cmd.pipeline);
                break;
            case CmdOp::SetBlock:
                m_blocks[cmd.block.index] = cmd.block.block;
                m_dirtyBlocks |= 1u << cmd.block.index;
                break;
            case CmdOp::SetVertexBuffer:
                m_vertex[cmd.vertexBuffer.slot] = {cmd.vertexBuffer.buffer, cmd.vertexBuffer.offset};
                m_vertexDirty |= 1u << cmd.vertexBuffer.slot;
                break;
            case CmdOp::SetIndexBuffer:
                m_index = cmd.indexBuffer;
                m_indexDirty = true;
                break;
            case CmdOp::Draw: {
                flushDraw();
                const CmdDraw& d = cmd.draw;
                // firstInstance offsets instanced attributes only: GLSL 4.50 has no gl_BaseInstance, and
                // gl_InstanceID starts at 0 (Vulkan's gl_InstanceIndex includes firstInstance). Portable shaders
                // must not read the instance index when firstInstance != 0.
                gl.DrawArraysInstancedBaseInstance(m_pipeline->mode(), GLint(d.firstVertex), GLsizei(d.vertexCount),
                                                   GLsizei(d.instanceCount), d.firstInstance);
                break;
            }
            case CmdOp::DrawIndexed: {
                flushDraw();
                const CmdDrawIndexed& d = cmd.drawIndexed;
                auto offset = uintptr_t(m_index.offset + uint64_t(d.firstIndex) * m_index.indexSize);
                gl.DrawElementsInstancedBaseVertexBaseInstance(
                    m_pipeline->mode(), GLsizei(d.indexCount), m_index.type, reinterpret_cast<const void*>(offset),
                    GLsizei(d.instanceCount), d.vertexOffset, d.firstInstance);
                break;
            }
            case CmdOp::Dispatch:
                useProgram(m_pipeline->programName());
                flushBlocks();
                gl.DispatchCompute(cmd.dispatch.x, cmd.dispatch.y, cmd.dispatch.z);
                // Coarse visibility of the shader's writes to everything after it, as the Vulkan backend does.
                gl.MemoryBarrier(GL_ALL_BARRIER_BITS);
                break;
            case CmdOp::CopyBuffer: {
                const CmdCopyBuffer& c = cmd.copyBuffer;
                gl.CopyNamedBufferSubData(c.source, c.destination, GLintptr(c.sourceOffset),
                                          GLintptr(c.destinationOffset), GLsizeiptr(c.size));
                break;
            }
            case CmdOp::CopyTextureToBuffer: {
                const CmdCopyTexture& c = cmd.copyTexture;
                const TextureGL& t = *c.texture;
                uint32_t width = t.mipWidth(c.mipLevel), height = t.mipHeight(c.mipLevel);
                auto bytes = GLsizei(uint64_t(width) * height * formatTexelSize(t.desc().format));
                // With a pixel-pack buffer bound the "pixels" pointer is an offset into it.
                gl.BindBuffer(GL_PIXEL_PACK_BUFFER, c.buffer);
                gl.GetTextureSubImage(t.name(), GLint(c.mipLevel), 0, 0, GLint(c.layer), GLsizei(width),
                                      GLsizei(height), 1, t.format().format, t.format().type, bytes,
                                      reinterpret_cast<void*>(uintptr_t(c.offset)));
                gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
                break;
            }
            case CmdOp::WriteTimestamp:
                cmd.timestamp.pool->write(cmd.timestamp.index);
                break;
        }
    }
    return {};
}

Status CommandReplayGL::beginPass(const PassGL& pass) {
    std::string error;
    GLuint fbo = m_device.framebuffers().get(pass.framebuffer, error);
    if (!fbo) return makeError("beginRenderPass: " + error);
    const GlFunctions& gl = m_gl;
    if (fbo != m_framebuffer) {
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
        m_framebuffer = fbo;
    }
    gl.ViewportIndexedf(0, 0, 0, float(pass.width), float(pass.height));
    gl.DepthRangeIndexed(0, 0.0, 1.0);
    m_passWidth = pass.width;
    m_passHeight = pass.height;
    setScissor({0, 0, pass.width, pass.height});  // Vulkan's default: the whole render area
    // Clears obey the write masks: color masks are never changed from all-on, the depth mask may be off.
    for (uint32_t i = 0; i < pass.framebuffer.colorCount; ++i) {
        if (pass.colorLoad[i] != LoadOp::Clear) continue;
        if (pass.colorIsUint[i]) {
            GLuint value[4];
            for (int c = 0; c < 4; ++c) value[c] = GLuint(pass.clearColor[i][c]);
            gl.ClearNamedFramebufferuiv(fbo, GL_COLOR, GLint(i), value);
        } else {
            gl.ClearNamedFramebufferfv(fbo, GL_COLOR, GLint(i), pass.clearColor[i]);
        }
    }
    if (pass.framebuffer.depth && pass.depthLoad == LoadOp::Clear) {
        if (m_depthWrite != 1) {
            gl.DepthMask(GL_TRUE);
            m_depthWrite = 1;
        }
        gl.ClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &pass.clearDepth);
    }
    // LoadOp::DontCare keeps the contents (a valid "undefined"); StoreOp::DontCare likewise stores.
    m_pipelineDirty = m_pipeline != nullptr;  // the depth mask may differ from the pipeline's again
    m_passWritesStorage = false;
    return {};
}

void CommandReplayGL::setScissor(const CmdScissor& scissor) {
    // A scissor covering the whole target clips nothing (every attachment has the pass's size), so the test
    // is left off then: llvmpipe does extra per-triangle work with it on.
    bool full = scissor.x <= 0 && scissor.y <= 0 && int64_t(scissor.x) + scissor.width >= m_passWidth &&
                int64_t(scissor.y) + scissor.height >= m_passHeight;
    if (int(!full) != m_scissorTest) {
        !full ? m_gl.Enable(GL_SCISSOR_TEST) : m_gl.Disable(GL_SCISSOR_TEST);
        m_scissorTest = !full;
    }
    if (!full) m_gl.Scissor(scissor.x, scissor.y, GLsizei(scissor.width), GLsizei(scissor.height));
}

void CommandReplayGL::endPass() {
    // Fragment-shader storage writes become visible to what follows, like the compute path; skipped for
    // passes that cannot write storage because llvmpipe implements the barrier as a full finish.
    if (m_passWritesStorage) m_gl.MemoryBarrier(GL_ALL_BARRIER_BITS);
    m_passWritesStorage = false;
}

void CommandReplayGL::setPipeline(const PipelineGL& pipeline) {
    m_pipeline = &pipeline;
    m_pipelineDirty = true;
}

void CommandReplayGL::useProgram(GLuint program) {
    if (program != m_program) {
        m_gl.UseProgram(program);
        m_program = program;
    }
    const ProgramGL& programGL = m_pipeline->programGL();
    if (&programGL != m_blockProgram) {
        // Another program may place the blocks at other bases: bind them again (the shadows skip what
        // did not move).
        m_blockProgram = &programGL;
        for (uint32_t i = 0; i < kMaxBlocks; ++i)
            if (m_blocks[i]) m_dirtyBlocks |= 1u << i;
    }
}

void CommandReplayGL::flushDraw() {
    if (m_pipelineDirty) {
        applyPipeline(*m_pipeline);
        m_pipelineDirty = false;
    }
    if (m_dirtyBlocks) flushBlocks();
    if (m_vertexDirty || m_indexDirty) flushVertexInput();
}

void CommandReplayGL::applyPipeline(const PipelineGL& p) {
    const GlFunctions& gl = m_gl;
    useProgram(p.programName());
    m_passWritesStorage |= p.programGL().writesStorage();
    if (p.vao() != m_vao) {
        gl.BindVertexArray(p.vao());
        m_vao = p.vao();
        // The VAO holds the vertex and index buffer bindings, with this pipeline's strides: bind them again.
        for (uint32_t slot = 0; slot < kMaxVertexBuffers; ++slot) {
            m_vaoVertex[slot].buffer = kUnknown;
            if (m_vertex[slot].buffer) m_vertexDirty |= 1u << slot;
        }
        m_vaoIndex = kUnknown;
        m_indexDirty = m_index.buffer != 0;
    }
    if (const int clip = int(p.programGL().clipDistances()); clip != m_clipDistances) {
        for (int i = 0; i < 8; ++i) {
            const bool was = m_clipDistances < 0 ? i >= clip : i < m_clipDistances;  // unknown: force each
            if ((i < clip) != was || m_clipDistances < 0)
                i < clip ? gl.Enable(GL_CLIP_DISTANCE0 + GLenum(i)) : gl.Disable(GL_CLIP_DISTANCE0 + GLenum(i));
        }
        m_clipDistances = clip;
    }
    if (int(p.cullEnable()) != m_cullEnable) {
        p.cullEnable() ? gl.Enable(GL_CULL_FACE) : gl.Disable(GL_CULL_FACE);
        m_cullEnable = p.cullEnable();
    }
    if (p.cullEnable() && p.cullFace() != m_cullFace) {
        gl.CullFace(p.cullFace());
        m_cullFace = p.cullFace();
    }
    if (p.frontFace() != m_frontFace) {
        gl.FrontFace(p.frontFace());
        m_frontFace = p.frontFace();
    }
    if (int(p.depthTest()) != m_depthTest) {
        p.depthTest() ? gl.Enable(GL_DEPTH_TEST) : gl.Disable(GL_DEPTH_TEST);
        m_depthTest = p.depthTest();
    }
    if (int(p.depthWrite()) != m_depthWrite) {
        gl.DepthMask(p.depthWrite() ? GL_TRUE : GL_FALSE);
        m_depthWrite = p.depthWrite();
    }
    if (p.depthTest() && p.depthFunc() != m_depthFunc) {
        gl.DepthFunc(p.depthFunc());
        m_depthFunc = p.depthFunc();
    }
    for (uint32_t i = 0; i < p.colorCount(); ++i) {
        const BlendStateGL& b = p.blend(i);
        if (m_blendKnown[i] && m_blend[i] == b) continue;
        if (!m_blendKnown[i] || m_blend[i].enable != b.enable)
            b.enable ? gl.Enablei(GL_BLEND, i) : gl.Disablei(GL_BLEND, i);
        if (b.enable) {
            gl.BlendFuncSeparatei(i, b.srcColor, b.dstColor, b.srcAlpha, b.dstAlpha);
            gl.BlendEquationSeparatei(i, b.colorOp, b.alphaOp);
        }
        m_blend[i] = b;
        m_blendKnown[i] = true;
    }
}

void CommandReplayGL::flushBlocks() {
    const ProgramGL& program = m_pipeline->programGL();
    uint32_t used = m_dirtyBlocks & ((1u << program.blockCount()) - 1);
    m_dirtyBlocks &= ~used;
    while (used) {
        uint32_t index = uint32_t(std::countr_zero(used));
        used &= used - 1;
        bindBlock(*m_blocks[index], program.bases(index));
    }
}

void CommandReplayGL::bindBuffers(GLenum target, BufferShadow& shadow, uint32_t base,
                                  const ParameterBlockGL::BufferRanges& ranges) {
    const uint32_t count = ranges.count;
    GLuint* names = shadow.names.data() + base;
    GLintptr* offsets = shadow.offsets.data() + base;
    GLsizeiptr* sizes = shadow.sizes.data() + base;
    uint32_t same = 0;
    while (same < count && names[same] == ranges.names[same] && offsets[same] == ranges.offsets[same] &&
           sizes[same] == ranges.sizes[same])
        ++same;
    if (same == count) return;
    if (count == 1)
        m_gl.BindBufferRange(target, base, ranges.names[0], ranges.offsets[0], ranges.sizes[0]);
    else
        m_gl.BindBuffersRange(target, base, GLsizei(count), ranges.names, ranges.offsets, ranges.sizes);
    std::copy(ranges.names, ranges.names + count, names);
    std::copy(ranges.offsets, ranges.offsets + count, offsets);
    std::copy(ranges.sizes, ranges.sizes + count, sizes);
}

void CommandReplayGL::bindBlock(const ParameterBlockGL& block, const uint32_t* bases) {
    const GlFunctions& gl = m_gl;
    if (block.uniformBuffers().count)
        bindBuffers(GL_UNIFORM_BUFFER, m_uniformBuffers, bases[size_t(GlBindingClass::UniformBuffer)],
                    block.uniformBuffers());
    if (block.storageBuffers().count)
        bindBuffers(GL_SHADER_STORAGE_BUFFER, m_storageBuffers, bases[size_t(GlBindingClass::StorageBuffer)],
                    block.storageBuffers());
    if (const uint32_t count = block.textureUnitCount()) {
        const uint32_t base = bases[size_t(GlBindingClass::TextureUnit)];
        const GLuint* textures = block.textures();
        const GLuint* samplers = block.samplers();
        GLuint* boundTextures = m_textures.data() + base;
        GLuint* boundSamplers = m_samplers.data() + base;
        if (!std::equal(textures, textures + count, boundTextures)) {
            if (count == 1)
                gl.BindTextureUnit(base, textures[0]);
            else
                gl.BindTextures(base, GLsizei(count), textures);
            std::copy(textures, textures + count, boundTextures);
        }
        if (!std::equal(samplers, samplers + count, boundSamplers)) {
            if (count == 1)
                gl.BindSampler(base, samplers[0]);
            else
                gl.BindSamplers(base, GLsizei(count), samplers);
            std::copy(samplers, samplers + count, boundSamplers);
        }
    }
    const uint32_t imageBase = bases[size_t(GlBindingClass::ImageUnit)];
    for (uint32_t i = 0; i < block.imageCount(); ++i) {
        const ParameterBlockGL::ImageBinding& image = block.images()[i];
        if (m_images[imageBase + i] == image) continue;
        // READ_WRITE always: the shader's own readonly/writeonly qualifiers decide what it does.
        gl.BindImageTexture(GLuint(imageBase + i), image.texture, image.level, image.layered, 0, GL_READ_WRITE,
                            image.format);
        m_images[imageBase + i] = image;
    }
}

void CommandReplayGL::flushVertexInput() {
    const PipelineGL& p = *m_pipeline;
    // Only the slots the pipeline declares have a stride; others stay dirty for a later pipeline.
    uint32_t declared = (1u << p.vertexBufferCount()) - 1;
    uint32_t slots = m_vertexDirty & declared;
    m_vertexDirty &= ~slots;
    while (slots) {
        uint32_t slot = uint32_t(std::countr_zero(slots));
        slots &= slots - 1;
        const VertexBinding& v = m_vertex[slot];
        if (m_vaoVertex[slot].buffer == v.buffer && m_vaoVertex[slot].offset == v.offset) continue;
        m_gl.VertexArrayVertexBuffer(p.vao(), slot, v.buffer, GLintptr(v.offset), p.stride(slot));
        m_vaoVertex[slot] = v;
    }
    if (m_indexDirty) {
        if (m_vaoIndex != m_index.buffer) m_gl.VertexArrayElementBuffer(p.vao(), m_index.buffer);
        m_vaoIndex = m_index.buffer;
        m_indexDirty = false;
    }
}

}  // namespace facet::rhi::gl
