#pragma once
// A graphics or compute pipeline on GL: the shared program, a VAO built from the vertex layout (one per
// graphics pipeline; core GL needs a VAO bound even without attributes), and every fixed-function setting
// already translated to GL enums so setting the pipeline during replay is a few compares and calls.
#include "DeviceGL.h"
#include "ProgramGL.h"
#include "facet/rhi/CommandEncoder.h"
#include "facet/rhi/Program.h"

namespace facet::rhi::gl {

GLenum glCompareFunc(CompareOp op);

/// Blend settings of one color attachment, GL enums.
struct BlendStateGL {
    bool enable = false;
    GLenum srcColor = GL_ONE, dstColor = GL_ZERO, colorOp = GL_FUNC_ADD;
    GLenum srcAlpha = GL_ONE, dstAlpha = GL_ZERO, alphaOp = GL_FUNC_ADD;
    bool operator==(const BlendStateGL&) const = default;
};

class PipelineGL final : public Pipeline {
public:
    static Result<Ref<Pipeline>> createGraphics(DeviceGL& device, const GraphicsPipelineDesc& desc);
    static Result<Ref<Pipeline>> createCompute(DeviceGL& device, const ComputePipelineDesc& desc);
    PipelineGL(DeviceGL& device, const GraphicsPipelineDesc& desc);
    PipelineGL(DeviceGL& device, const ComputePipelineDesc& desc);
    ~PipelineGL() override;

    const ProgramGL& programGL() const { return static_cast<const ProgramGL&>(*m_program); }
    GLuint programName() const { return programGL().name(); }
    GLuint vao() const { return m_vao; }
    GLenum mode() const { return m_mode; }
    bool cullEnable() const { return m_cullEnable; }
    GLenum cullFace() const { return m_cullFace; }
    GLenum frontFace() const { return m_frontFace; }
    bool depthTest() const { return m_depthTest; }
    bool depthWrite() const { return m_depthWrite; }
    GLenum depthFunc() const { return m_depthFunc; }
    uint32_t colorCount() const { return m_colorCount; }
    const BlendStateGL& blend(uint32_t attachment) const { return m_blend[attachment]; }
    /// Vertex buffer slots the pipeline declares, and their strides (GL binds buffer and stride together).
    uint32_t vertexBufferCount() const { return m_vertexBufferCount; }
    GLsizei stride(uint32_t slot) const { return m_strides[slot]; }

private:
    GLuint m_vao = 0;
    GLenum m_mode = GL_TRIANGLES;
    bool m_cullEnable = false;
    GLenum m_cullFace = GL_BACK;
    GLenum m_frontFace = GL_CCW;
    bool m_depthTest = false;
    bool m_depthWrite = false;
    GLenum m_depthFunc = GL_LESS;
    uint32_t m_colorCount = 0;
    BlendStateGL m_blend[kMaxColorAttachments];
    uint32_t m_vertexBufferCount = 0;
    GLsizei m_strides[kMaxVertexBuffers] = {};
};

}  // namespace facet::rhi::gl
