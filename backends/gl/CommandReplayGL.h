#pragma once
// Executes a CommandListGL on the device's context. Keeps shadows of the GL bindings it set (program, VAO,
// fixed-function state, every UBO/SSBO binding, texture unit, sampler and image unit) so redundant binds are
// skipped; the shadows are forgotten at the start of every replay because objects deleted between submits
// release their bindings and GL reuses names.
#include <vector>

#include "CommandListGL.h"
#include "DeviceGL.h"
#include "ParameterBlockGL.h"
#include "PipelineGL.h"

namespace facet::rhi::gl {

class CommandReplayGL {
public:
    explicit CommandReplayGL(DeviceGL& device);
    Status execute(const CommandListGL& list);

private:
    /// Buffer bindings of one indexed target (GL_UNIFORM_BUFFER or GL_SHADER_STORAGE_BUFFER).
    struct BufferShadow {
        std::vector<GLuint> names;
        std::vector<GLintptr> offsets;
        std::vector<GLsizeiptr> sizes;
    };
    struct VertexBinding {
        GLuint buffer = 0;
        uint64_t offset = 0;
    };

    void reset();
    Status beginPass(const PassGL& pass);
    void endPass();
    void setScissor(const CmdScissor& scissor);
    void setPipeline(const PipelineGL& pipeline);
    /// Everything a draw depends on that is applied lazily: program, VAO, fixed-function state, blocks,
    /// vertex and index buffers.
    void flushDraw();
    void applyPipeline(const PipelineGL& pipeline);
    void flushBlocks();
    void bindBlock(const ParameterBlockGL& block, const uint32_t* bases);
    void bindBuffers(GLenum target, BufferShadow& shadow, uint32_t base, const ParameterBlockGL::BufferRanges& ranges);
    void flushVertexInput();
    void useProgram(GLuint program);

    DeviceGL& m_device;
    const GlFunctions& m_gl;

    // What the commands asked for.
    const PipelineGL* m_pipeline = nullptr;
    bool m_pipelineDirty = false;
    const ParameterBlockGL* m_blocks[kMaxBlocks] = {};
    uint32_t m_dirtyBlocks = 0;
    VertexBinding m_vertex[kMaxVertexBuffers];
    uint32_t m_vertexDirty = 0;
    CmdIndexBuffer m_index{};
    bool m_indexDirty = false;
    bool m_passWritesStorage = false;

    // What GL currently has (valid within one replay; kUnknown where not yet set).
    static constexpr GLuint kUnknown = ~0u;
    GLuint m_program = kUnknown, m_vao = kUnknown, m_framebuffer = kUnknown;
    const ProgramGL* m_blockProgram = nullptr;  // the program whose bases the bound blocks used
    int m_cullEnable = -1, m_depthTest = -1, m_depthWrite = -1, m_scissorTest = -1;
    int m_clipDistances = -1;  // how many GL_CLIP_DISTANCEi are enabled (-1: not known)
    uint32_t m_passWidth = 0, m_passHeight = 0;
    GLenum m_cullFace = kUnknown, m_frontFace = kUnknown, m_depthFunc = kUnknown;
    BlendStateGL m_blend[kMaxColorAttachments];
    bool m_blendKnown[kMaxColorAttachments] = {};
    VertexBinding m_vaoVertex[kMaxVertexBuffers];  // what m_vao holds (buffer kUnknown: not known)
    GLuint m_vaoIndex = kUnknown;
    BufferShadow m_uniformBuffers, m_storageBuffers;
    std::vector<GLuint> m_textures, m_samplers;
    std::vector<ParameterBlockGL::ImageBinding> m_images;
};

}  // namespace facet::rhi::gl
