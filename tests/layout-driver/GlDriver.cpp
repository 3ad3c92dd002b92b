#include "GlDriver.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "gl/GlContext.h"
#include "gl/GlFunctions.h"

namespace facet::layoutdriver {

using rhi::gl::GlFunctions;

namespace {

/// (columns, rows) of a GL matrix type; (0, 0) for anything else.
std::pair<int64_t, int64_t> matrixShape(GLenum type) {
    switch (type) {
        case GL_FLOAT_MAT2:
        case GL_DOUBLE_MAT2:
            return {2, 2};
        case GL_FLOAT_MAT3:
        case GL_DOUBLE_MAT3:
            return {3, 3};
        case GL_FLOAT_MAT4:
        case GL_DOUBLE_MAT4:
            return {4, 4};
        case GL_FLOAT_MAT2x3:
        case GL_DOUBLE_MAT2x3:
            return {2, 3};
        case GL_FLOAT_MAT2x4:
        case GL_DOUBLE_MAT2x4:
            return {2, 4};
        case GL_FLOAT_MAT3x2:
        case GL_DOUBLE_MAT3x2:
            return {3, 2};
        case GL_FLOAT_MAT3x4:
        case GL_DOUBLE_MAT3x4:
            return {3, 4};
        case GL_FLOAT_MAT4x2:
        case GL_DOUBLE_MAT4x2:
            return {4, 2};
        case GL_FLOAT_MAT4x3:
        case GL_DOUBLE_MAT4x3:
            return {4, 3};
        default:
            return {0, 0};
    }
}

class GlDriverImpl final : public GlDriver {
public:
    GlDriverImpl(std::unique_ptr<rhi::gl::GlContext> context, GlFunctions gl)
        : m_context(std::move(context)), m_gl(gl) {}

    const char* name() const override { return m_context->platformName(); }

    Result<GlBuffers> introspect(const std::string& computeSource) override {
        m_context->makeCurrent();
        Result<GLuint> program = build(computeSource);
        if (!program.ok()) return program.error();
        GlBuffers out;
        Status read = readBlocks(program.value(), GL_UNIFORM_BLOCK, GL_UNIFORM, BufferKind::Uniform, out);
        if (read.ok())
            read = readBlocks(program.value(), GL_SHADER_STORAGE_BLOCK, GL_BUFFER_VARIABLE, BufferKind::Storage, out);
        m_gl.DeleteProgram(program.value());
        if (!read.ok()) return read.error();
        if (GLenum error = m_gl.GetError(); error != GL_NO_ERROR)
            return makeError(std::string(name()) + ": GL error " + std::to_string(error) + " during introspection");
        return out;
    }

private:
    Result<GLuint> build(const std::string& source) {
        GLuint shader = m_gl.CreateShader(GL_COMPUTE_SHADER);
        const char* text = source.c_str();
        m_gl.ShaderSource(shader, 1, &text, nullptr);
        m_gl.CompileShader(shader);
        GLint ok = 0;
        m_gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            std::string log = infoLog(shader, m_gl.GetShaderiv, m_gl.GetShaderInfoLog);
            m_gl.DeleteShader(shader);
            return makeError(std::string(name()) + ": the driver rejects the GLSL:\n" + log);
        }
        GLuint program = m_gl.CreateProgram();
        m_gl.AttachShader(program, shader);
        m_gl.LinkProgram(program);
        m_gl.DeleteShader(shader);  // stays alive while attached
        m_gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
        if (!ok) {
            std::string log = infoLog(program, m_gl.GetProgramiv, m_gl.GetProgramInfoLog);
            m_gl.DeleteProgram(program);
            return makeError(std::string(name()) + ": the driver does not link the program:\n" + log);
        }
        return program;
    }

    template <typename GetIv, typename GetLog>
    static std::string infoLog(GLuint object, GetIv getIv, GetLog getLog) {
        GLint length = 0;
        getIv(object, GL_INFO_LOG_LENGTH, &length);
        std::string log(size_t(length > 0 ? length : 1), '\0');
        getLog(object, GLsizei(log.size()), nullptr, log.data());
        return log;
    }

    std::string resourceName(GLuint program, GLenum interface, GLuint index) {
        GLint length = 0;
        const GLenum property = GL_NAME_LENGTH;
        m_gl.GetProgramResourceiv(program, interface, index, 1, &property, 1, nullptr, &length);
        std::string name(size_t(length > 0 ? length : 1), '\0');
        m_gl.GetProgramResourceName(program, interface, index, GLsizei(name.size()), nullptr, name.data());
        name.resize(std::char_traits<char>::length(name.c_str()));
        return name;
    }

    Status readBlocks(GLuint program, GLenum blockInterface, GLenum memberInterface, BufferKind kind, GlBuffers& out) {
        GLint blockCount = 0;
        m_gl.GetProgramInterfaceiv(program, blockInterface, GL_ACTIVE_RESOURCES, &blockCount);
        for (GLint b = 0; b < blockCount; ++b) {
            const GLenum blockProps[] = {GL_BUFFER_BINDING, GL_BUFFER_DATA_SIZE, GL_NUM_ACTIVE_VARIABLES};
            GLint values[3] = {};
            m_gl.GetProgramResourceiv(program, blockInterface, GLuint(b), 3, blockProps, 3, nullptr, values);
            DriverBuffer buffer;
            buffer.name = resourceName(program, blockInterface, GLuint(b));
            if (kind == BufferKind::Uniform) buffer.dataSize = values[1];
            std::vector<GLint> members(size_t(values[2] > 0 ? values[2] : 0));
            const GLenum active = GL_ACTIVE_VARIABLES;
            if (!members.empty())
                m_gl.GetProgramResourceiv(program, blockInterface, GLuint(b), 1, &active, GLsizei(members.size()),
                                          nullptr, members.data());
            for (GLint index : members) {
                Result<DriverMember> member = readMember(program, memberInterface, GLuint(index), buffer);
                if (!member.ok()) return member.error();
                buffer.members.push_back(member.value());
            }
            out[{kind, GLuint(values[0])}] = std::move(buffer);
        }
        return Status::success();
    }

    Result<DriverMember> readMember(GLuint program, GLenum interface, GLuint index, DriverBuffer& buffer) {
        const bool storage = interface == GL_BUFFER_VARIABLE;
        const GLenum props[] = {GL_OFFSET,       GL_ARRAY_SIZE, GL_ARRAY_STRIDE,          GL_MATRIX_STRIDE,
                                GL_IS_ROW_MAJOR, GL_TYPE,       GL_TOP_LEVEL_ARRAY_STRIDE};
        GLint v[7] = {};
        m_gl.GetProgramResourceiv(program, interface, index, storage ? 7 : 6, props, 7, nullptr, v);
        DriverMember m;
        m.name = resourceName(program, interface, index);
        m.offset = v[0];
        m.arraySize = v[1];
        m.arrayStride = v[2];
        m.namedByFirstElement = v[2] > 0;  // GL reports an array of a basic type once, as "name[0]"
        m.matrixStride = v[3];
        if (v[3] > 0) {
            // GLSL matCxR holds C columns of R components; row_major storage keeps its R rows instead.
            const auto [columns, rows] = matrixShape(GLenum(v[5]));
            m.storedVectors = v[4] ? rows : columns;
            m.vectorSize = v[4] ? columns : rows;
        }
        if (storage && v[6] > 0) buffer.elementStride = v[6];
        // The name the driver gives must find the same resource again, as a renderer would look it up.
        if (GLuint byName = m_gl.GetProgramResourceIndex(program, interface, m.name.c_str()); byName != index)
            return makeError(std::string(name()) + ": glGetProgramResourceIndex('" + m.name + "') gives " +
                             std::to_string(byName) + ", enumeration " + std::to_string(index));
        if (!storage) FACET_TRY(crossCheckUniform(program, index, m));
        return m;
    }

    /// The older uniform queries (glGetUniformIndices by name, glGetActiveUniformsiv) must give the same
    /// index and numbers as the program interface: a renderer may use either.
    Status crossCheckUniform(GLuint program, GLuint index, const DriverMember& m) {
        const char* name = m.name.c_str();
        GLuint byName = GL_INVALID_INDEX;
        m_gl.GetUniformIndices(program, 1, &name, &byName);
        if (byName != index)
            return makeError(std::string(this->name()) + ": glGetUniformIndices('" + m.name + "') gives " +
                             std::to_string(byName) + ", the program interface " + std::to_string(index));
        const GLenum pnames[] = {GL_UNIFORM_OFFSET, GL_UNIFORM_ARRAY_STRIDE, GL_UNIFORM_MATRIX_STRIDE};
        const int64_t expected[] = {m.offset, m.arrayStride, m.matrixStride};
        for (int i = 0; i < 3; ++i) {
            GLint value = -1;
            m_gl.GetActiveUniformsiv(program, 1, &index, pnames[i], &value);
            if (value != expected[i])
                return makeError(std::string(this->name()) + ": glGetActiveUniformsiv(" + m.name + ", 0x" +
                                 [&] {
                                     std::ostringstream s;
                                     s << std::hex << pnames[i];
                                     return s.str();
                                 }() +
                                 ") gives " + std::to_string(value) + ", glGetProgramResourceiv " +
                                 std::to_string(expected[i]));
        }
        return Status::success();
    }

    std::unique_ptr<rhi::gl::GlContext> m_context;
    GlFunctions m_gl;
};

Result<std::unique_ptr<GlDriver>> createDriver(rhi::Backend backend) {
    Result<std::unique_ptr<rhi::gl::GlContext>> context =
        backend == rhi::Backend::GlEgl ? rhi::gl::createEglContext(false) : rhi::gl::createOsMesaContext(false);
    if (!context.ok()) return context.error();
    GlFunctions gl;
    FACET_TRY(gl.load(context.value()->procAddressLoader(), context.value()->platformName()));
    return std::unique_ptr<GlDriver>(new GlDriverImpl(std::move(context.value()), gl));
}

}  // namespace

Result<GlDriver*> GlDriver::forBackend(rhi::Backend backend) {
    // Contexts live until exit: creating one per test would cost a driver start each time.
    static std::map<rhi::Backend, Result<std::unique_ptr<GlDriver>>> drivers;
    auto it = drivers.find(backend);
    if (it == drivers.end()) it = drivers.emplace(backend, createDriver(backend)).first;
    if (!it->second.ok()) return it->second.error();
    return it->second.value().get();
}

bool backendRequested(rhi::Backend backend) {
    const char* env = std::getenv("FACET_BACKENDS");
    if (!env || !*env) return true;
    std::stringstream list(env);
    for (std::string name; std::getline(list, name, ',');) {
        rhi::Backend parsed;
        if (!rhi::parseBackend(name, parsed)) {
            std::fprintf(stderr, "FACET_BACKENDS names unknown backend '%s'\n", name.c_str());
            std::abort();
        }
        if (parsed == backend) return true;
    }
    return false;
}

}  // namespace facet::layoutdriver
