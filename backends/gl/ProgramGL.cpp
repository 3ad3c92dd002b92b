#include "ProgramGL.h"

#include <cstdlib>
#include <string>

namespace facet::rhi::gl {

namespace {

GLenum glShaderType(ShaderStage stage) {
    switch (stage) {
        case ShaderStage::Vertex:
            return GL_VERTEX_SHADER;
        case ShaderStage::Fragment:
            return GL_FRAGMENT_SHADER;
        case ShaderStage::Compute:
            return GL_COMPUTE_SHADER;
    }
    return GL_NONE;
}

std::string shaderLog(const GlFunctions& gl, GLuint shader) {
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(length > 0 ? length : 0), '\0');
    if (length > 0) gl.GetShaderInfoLog(shader, length, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return log.empty() ? "(the driver gave no log)" : log;
}

std::string programLog(const GlFunctions& gl, GLuint program) {
    GLint length = 0;
    gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(length > 0 ? length : 0), '\0');
    if (length > 0) gl.GetProgramInfoLog(program, length, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return log.empty() ? "(the driver gave no log)" : log;
}

/// The flattened binding ranges must fit the device's binding points, or the shader's bindings would alias.
Status checkRanges(const DeviceGL& device, const ProgramDesc& desc, const std::string& what) {
    uint32_t total[size_t(GlBindingClass::Count)] = {};
    for (const Ref<BlockLayout>& block : desc.blocks)
        for (size_t c = 0; c < size_t(GlBindingClass::Count); ++c) total[c] += block->glRangeSize(GlBindingClass(c));
    const DeviceLimits& limits = device.info().limits;
    const struct {
        GlBindingClass bindingClass;
        uint32_t limit;
        const char* name;
    } checks[] = {{GlBindingClass::UniformBuffer, limits.maxUniformBufferBindings, "uniform buffer bindings"},
                  {GlBindingClass::TextureUnit, limits.maxTextureUnits, "texture units"},
                  {GlBindingClass::StorageBuffer, limits.maxStorageBufferBindings, "storage buffer bindings"},
                  {GlBindingClass::ImageUnit, limits.maxImageUnits, "image units"}};
    for (const auto& check : checks)
        if (total[size_t(check.bindingClass)] > check.limit)
            return makeError(what + "its blocks need " + std::to_string(total[size_t(check.bindingClass)]) + " " +
                             check.name + ", the device has " + std::to_string(check.limit));
    return {};
}

}  // namespace

ProgramGL::ProgramGL(DeviceGL& device, const ProgramDesc& desc, GLuint name)
    : ShaderProgram(device, desc), m_name(name) {
    for (uint32_t i = 0; i < blockCount(); ++i)
        for (size_t c = 0; c < size_t(GlBindingClass::Count); ++c) m_bases[i][c] = glBase(i, GlBindingClass(c));
    for (const Ref<BlockLayout>& block : desc.blocks)
        for (const SlotDesc& slot : block->desc().slots)
            m_writesStorage |=
                (slot.kind == SlotKind::StorageBuffer && slot.writable) || slot.kind == SlotKind::StorageImage;
    for (const ShaderStageDesc& stage : desc.stages) {
        if (stage.stage != ShaderStage::Vertex) continue;
        const std::string marker = "out float gl_ClipDistance[";
        const size_t at = stage.glsl.find(marker);
        if (at != std::string::npos) m_clipDistances = uint32_t(std::strtoul(stage.glsl.c_str() + at + marker.size(), nullptr, 10));
    }
}

Result<Ref<ShaderProgram>> ProgramGL::create(DeviceGL& device, const ProgramDesc& desc) {
    const std::string what = "createProgram '" + desc.label + "': ";
    FACET_TRY(checkRanges(device, desc, what));
    const GlFunctions& gl = device.gl();
    GLuint program = gl.CreateProgram();
    std::vector<GLuint> shaders;
    auto cleanup = [&] {
        for (GLuint shader : shaders) {
            gl.DetachShader(program, shader);
            gl.DeleteShader(shader);
        }
    };
    // The entry point is always main() in GLSL; ShaderStageDesc::entryPoint only matters for SPIR-V.
    for (const ShaderStageDesc& stage : desc.stages) {
        GLuint shader = gl.CreateShader(glShaderType(stage.stage));
        const GLchar* source = stage.glsl.c_str();
        GLint length = GLint(stage.glsl.size());
        gl.ShaderSource(shader, 1, &source, &length);
        gl.CompileShader(shader);
        GLint compiled = GL_FALSE;
        gl.GetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
        if (!compiled) {
            std::string log = shaderLog(gl, shader);
            gl.DeleteShader(shader);
            cleanup();
            gl.DeleteProgram(program);
            return makeError(what + std::string(shaderStageName(stage.stage)) + " shader failed to compile:\n" + log);
        }
        gl.AttachShader(program, shader);
        shaders.push_back(shader);
    }
    gl.LinkProgram(program);
    GLint linked = GL_FALSE;
    gl.GetProgramiv(program, GL_LINK_STATUS, &linked);
    cleanup();  // a linked program keeps its code without the shader objects
    if (!linked) {
        std::string log = programLog(gl, program);
        gl.DeleteProgram(program);
        return makeError(what + "link failed:\n" + log);
    }
    return Ref<ShaderProgram>(std::make_shared<ProgramGL>(device, desc, program));
}

ProgramGL::~ProgramGL() {
    auto& device = static_cast<DeviceGL&>(this->device());
    device.makeCurrent();
    device.gl().DeleteProgram(m_name);
}

}  // namespace facet::rhi::gl
