#include "PipelineGL.h"

namespace facet::rhi::gl {

GLenum glCompareFunc(CompareOp op) {
    switch (op) {
        case CompareOp::Never:
            return GL_NEVER;
        case CompareOp::Less:
            return GL_LESS;
        case CompareOp::Equal:
            return GL_EQUAL;
        case CompareOp::LessEqual:
            return GL_LEQUAL;
        case CompareOp::Greater:
            return GL_GREATER;
        case CompareOp::NotEqual:
            return GL_NOTEQUAL;
        case CompareOp::GreaterEqual:
            return GL_GEQUAL;
        case CompareOp::Always:
            return GL_ALWAYS;
    }
    return GL_ALWAYS;
}

namespace {

GLenum glTopology(PrimitiveTopology topology) {
    switch (topology) {
        case PrimitiveTopology::TriangleList:
            return GL_TRIANGLES;
        case PrimitiveTopology::TriangleStrip:
            return GL_TRIANGLE_STRIP;
        case PrimitiveTopology::LineList:
            return GL_LINES;
        case PrimitiveTopology::LineStrip:
            return GL_LINE_STRIP;
        case PrimitiveTopology::PointList:
            return GL_POINTS;
    }
    return GL_TRIANGLES;
}

GLenum glBlendFactor(BlendFactor factor) {
    switch (factor) {
        case BlendFactor::Zero:
            return GL_ZERO;
        case BlendFactor::One:
            return GL_ONE;
        case BlendFactor::SrcColor:
            return GL_SRC_COLOR;
        case BlendFactor::OneMinusSrcColor:
            return GL_ONE_MINUS_SRC_COLOR;
        case BlendFactor::SrcAlpha:
            return GL_SRC_ALPHA;
        case BlendFactor::OneMinusSrcAlpha:
            return GL_ONE_MINUS_SRC_ALPHA;
        case BlendFactor::DstColor:
            return GL_DST_COLOR;
        case BlendFactor::OneMinusDstColor:
            return GL_ONE_MINUS_DST_COLOR;
        case BlendFactor::DstAlpha:
            return GL_DST_ALPHA;
        case BlendFactor::OneMinusDstAlpha:
            return GL_ONE_MINUS_DST_ALPHA;
    }
    return GL_ONE;
}

GLenum glBlendOp(BlendOp op) {
    switch (op) {
        case BlendOp::Add:
            return GL_FUNC_ADD;
        case BlendOp::Subtract:
            return GL_FUNC_SUBTRACT;
        case BlendOp::ReverseSubtract:
            return GL_FUNC_REVERSE_SUBTRACT;
        case BlendOp::Min:
            return GL_MIN;
        case BlendOp::Max:
            return GL_MAX;
    }
    return GL_FUNC_ADD;
}

/// Component count, type, normalization and integer-ness of a vertex format.
struct VertexFormatGL {
    GLint size;
    GLenum type;
    GLboolean normalized;
    bool integer;
};

VertexFormatGL glVertexFormat(VertexFormat format) {
    switch (format) {
        case VertexFormat::Float:
            return {1, GL_FLOAT, GL_FALSE, false};
        case VertexFormat::Float2:
            return {2, GL_FLOAT, GL_FALSE, false};
        case VertexFormat::Float3:
            return {3, GL_FLOAT, GL_FALSE, false};
        case VertexFormat::Float4:
            return {4, GL_FLOAT, GL_FALSE, false};
        case VertexFormat::UByte4Norm:
            return {4, GL_UNSIGNED_BYTE, GL_TRUE, false};
        case VertexFormat::Uint:
            return {1, GL_UNSIGNED_INT, GL_FALSE, true};
        case VertexFormat::Uint2:
            return {2, GL_UNSIGNED_INT, GL_FALSE, true};
        case VertexFormat::Uint4:
            return {4, GL_UNSIGNED_INT, GL_FALSE, true};
    }
    return {4, GL_FLOAT, GL_FALSE, false};
}

}  // namespace

PipelineGL::PipelineGL(DeviceGL& device, const GraphicsPipelineDesc& desc) : Pipeline(device, desc) {
    const GlFunctions& gl = device.gl();
    m_mode = glTopology(desc.topology);
    m_cullEnable = desc.raster.cull != CullMode::None;
    m_cullFace = desc.raster.cull == CullMode::Front ? GL_FRONT : GL_BACK;
    // Facing is inverted on purpose. With glClipControl(GL_LOWER_LEFT) a vertex lands on the same memory row as
    // in Vulkan (window y = framebuffer y = row), but the two specs sign the polygon area oppositely: GL uses
    // a = +1/2 sum(x_i y_i+1 - x_i+1 y_i), Vulkan a = -1/2 sum(...), each "counter-clockwise" meaning a
    // positive a. So Vulkan's CounterClockwise is GL's GL_CW for identical coordinates. (Checked on lavapipe:
    // NDC (-1,-1),(1,-1),(-1,1) is back-facing under VK_FRONT_FACE_COUNTER_CLOCKWISE, front-facing under
    // GL_CCW.) gl_FrontFacing follows the same rule, so it matches Vulkan too.
    m_frontFace = desc.raster.frontFace == FrontFace::CounterClockwise ? GL_CW : GL_CCW;
    m_depthTest = desc.depth.testEnable;
    m_depthWrite = desc.depth.writeEnable;
    m_depthFunc = glCompareFunc(desc.depth.compare);
    m_colorCount = uint32_t(desc.colorFormats.size());
    for (uint32_t i = 0; i < m_colorCount && i < desc.blend.size(); ++i) {
        const BlendDesc& b = desc.blend[i];
        if (!b.enable) continue;
        m_blend[i] = BlendStateGL{true,
                                  glBlendFactor(b.srcColor),
                                  glBlendFactor(b.dstColor),
                                  glBlendOp(b.colorOp),
                                  glBlendFactor(b.srcAlpha),
                                  glBlendFactor(b.dstAlpha),
                                  glBlendOp(b.alphaOp)};
    }
    m_vertexBufferCount = uint32_t(desc.vertexBuffers.size());
    gl.CreateVertexArrays(1, &m_vao);
    for (uint32_t slot = 0; slot < m_vertexBufferCount; ++slot) {
        m_strides[slot] = GLsizei(desc.vertexBuffers[slot].stride);
        // Per-instance data advances once per instance; Vulkan's firstInstance offsets it the same way.
        gl.VertexArrayBindingDivisor(m_vao, slot, desc.vertexBuffers[slot].perInstance ? 1 : 0);
    }
    for (const VertexAttributeDesc& a : desc.attributes) {
        VertexFormatGL f = glVertexFormat(a.format);
        gl.EnableVertexArrayAttrib(m_vao, a.location);
        if (f.integer)
            gl.VertexArrayAttribIFormat(m_vao, a.location, f.size, f.type, a.offset);
        else
            gl.VertexArrayAttribFormat(m_vao, a.location, f.size, f.type, f.normalized, a.offset);
        gl.VertexArrayAttribBinding(m_vao, a.location, a.bufferIndex);
    }
}

PipelineGL::PipelineGL(DeviceGL& device, const ComputePipelineDesc& desc) : Pipeline(device, desc) {}

Result<Ref<Pipeline>> PipelineGL::createGraphics(DeviceGL& device, const GraphicsPipelineDesc& desc) {
    return Ref<Pipeline>(std::make_shared<PipelineGL>(device, desc));
}

Result<Ref<Pipeline>> PipelineGL::createCompute(DeviceGL& device, const ComputePipelineDesc& desc) {
    return Ref<Pipeline>(std::make_shared<PipelineGL>(device, desc));
}

PipelineGL::~PipelineGL() {
    if (!m_vao) return;
    auto& device = static_cast<DeviceGL&>(this->device());
    device.makeCurrent();
    device.gl().DeleteVertexArrays(1, &m_vao);
}

}  // namespace facet::rhi::gl
