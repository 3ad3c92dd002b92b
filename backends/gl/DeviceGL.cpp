#include "DeviceGL.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "BufferGL.h"
#include "CommandEncoderGL.h"
#include "CommandReplayGL.h"
#include "FramebufferCacheGL.h"
#include "GlDeviceFactory.h"
#include "ParameterBlockGL.h"
#include "PipelineGL.h"
#include "ProgramGL.h"
#include "QueryPoolGL.h"
#include "TextureGL.h"
#include "UniformArenaGL.h"

namespace facet::rhi::gl {

Result<std::unique_ptr<Device>> createGlDevice(const DeviceDesc& desc) { return DeviceGL::create(desc); }

Result<std::unique_ptr<Device>> DeviceGL::create(const DeviceDesc& desc) {
    Result<std::unique_ptr<GlContext>> context = makeError("gl: not a GL backend");
    if (desc.backend == Backend::GlOsmesa) {
        if (desc.window) return makeError("gl-osmesa: renders off screen only and cannot present to a window");
        context = createOsMesaContext(desc.validation);
    } else if (desc.backend == Backend::GlEgl) {
        context = desc.window ? createGlfwContext(desc.window) : createEglContext(desc.validation);
    }
    if (!context.ok()) return context.error();
    std::unique_ptr<DeviceGL> device(new DeviceGL(desc, std::move(context.value())));
    FACET_TRY(device->initialize());
    return std::unique_ptr<Device>(std::move(device));
}

DeviceGL::DeviceGL(const DeviceDesc& desc, std::unique_ptr<GlContext> context)
    : Device(desc), m_context(std::move(context)) {}

Status DeviceGL::initialize() {
    const char* platform = m_context->platformName();
    FACET_TRY(m_gl.load(m_context->procAddressLoader(), platform));
    GLint major = 0, minor = 0, profile = 0;
    m_gl.GetIntegerv(GL_MAJOR_VERSION, &major);
    m_gl.GetIntegerv(GL_MINOR_VERSION, &minor);
    m_gl.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    const auto* version = reinterpret_cast<const char*>(m_gl.GetString(GL_VERSION));
    if (major * 10 + minor < 45 || !(profile & GL_CONTEXT_CORE_PROFILE_BIT))
        return makeError(std::string(platform) + ": OpenGL 4.5 core profile required, found \"" +
                         (version ? version : "no GL_VERSION") + "\"");
    queryInfo();
    if (m_desc.validation) {
        // Synchronous, so a message arrives inside the call that caused it.
        m_gl.Enable(GL_DEBUG_OUTPUT);
        m_gl.Enable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        m_gl.DebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
        m_gl.DebugMessageCallback(&DeviceGL::debugCallback, this);
    }
    setDefaultState();
    m_framebuffers = std::make_unique<FramebufferCacheGL>(m_gl);
    m_uniformArena = std::make_unique<UniformArenaGL>(m_gl, m_info.limits.uniformBufferOffsetAlignment);
    m_replay = std::make_unique<CommandReplayGL>(*this);
    return {};
}

void DeviceGL::queryInfo() {
    auto string = [&](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(m_gl.GetString(name));
        return std::string(s ? s : "");
    };
    m_info.deviceName = string(GL_RENDERER);
    m_info.apiVersion = "OpenGL " + string(GL_VERSION);
    m_info.driverInfo = string(GL_VENDOR);

    GLint extensionCount = 0;
    m_gl.GetIntegerv(GL_NUM_EXTENSIONS, &extensionCount);
    for (GLint i = 0; i < extensionCount; ++i) {
        const auto* name = reinterpret_cast<const char*>(m_gl.GetStringi(GL_EXTENSIONS, GLuint(i)));
        if (name && (!std::strcmp(name, "GL_ARB_texture_filter_anisotropic") ||
                     !std::strcmp(name, "GL_EXT_texture_filter_anisotropic")))
            m_hasAnisotropy = true;
    }

    auto integer = [&](GLenum name) {
        GLint value = 0;
        m_gl.GetIntegerv(name, &value);
        return uint32_t(std::max(value, 0));
    };
    DeviceLimits& l = m_info.limits;
    l.maxTextureSize2D = integer(GL_MAX_TEXTURE_SIZE);
    l.maxTextureSizeCube = integer(GL_MAX_CUBE_MAP_TEXTURE_SIZE);
    l.maxUniformBufferRange = integer(GL_MAX_UNIFORM_BLOCK_SIZE);
    GLint64 storageSize = 0;
    m_gl.GetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &storageSize);
    l.maxStorageBufferRange = uint32_t(std::clamp<GLint64>(storageSize, 0, INT32_MAX));
    l.uniformBufferOffsetAlignment = integer(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT);
    l.storageBufferOffsetAlignment = integer(GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT);
    l.maxBoundBlocks = kMaxBlocks;  // GL has no sets: blocks are ranges of the binding points
    l.maxUniformBufferBindings = integer(GL_MAX_UNIFORM_BUFFER_BINDINGS);
    l.maxTextureUnits = integer(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS);
    l.maxStorageBufferBindings = integer(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS);
    l.maxImageUnits = integer(GL_MAX_IMAGE_UNITS);
    for (GLuint i = 0; i < 3; ++i) {
        GLint size = 0;
        m_gl.GetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_SIZE, i, &size);
        l.maxComputeWorkGroupSize[i] = uint32_t(std::max(size, 0));
    }
    l.maxComputeWorkGroupInvocations = integer(GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS);
    l.maxSamplerAnisotropy = 1.0f;
    if (m_hasAnisotropy) m_gl.GetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &l.maxSamplerAnisotropy);
    GLint timestampBits = 0;
    m_gl.GetQueryiv(GL_TIMESTAMP, GL_QUERY_COUNTER_BITS, &timestampBits);
    l.timestamps = timestampBits > 0;
}

void DeviceGL::setDefaultState() {
    // Vulkan conventions: clip-space depth in [0, 1]; with the lower-left origin GL memory row 0 holds
    // NDC y = -1 as in Vulkan, so readbacks compare byte for byte without flipping.
    m_gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    m_gl.ProvokingVertex(GL_FIRST_VERTEX_CONVENTION);  // flat inputs come from the first vertex, as in Vulkan
    m_gl.Enable(GL_FRAMEBUFFER_SRGB);                  // sRGB targets encode on write, as in Vulkan
    m_gl.Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);         // Vulkan cube sampling is always seamless
    m_gl.Enable(GL_PROGRAM_POINT_SIZE);                // point size comes from gl_PointSize, as in Vulkan
    m_gl.Disable(GL_DITHER);
    m_gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);  // never changed: pipelines have no write masks
    m_gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);            // rows are tightly packed in every transfer
    m_gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
}

void APIENTRY DeviceGL::debugCallback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                      const GLchar* message, const void* user) {
    auto* device = static_cast<DeviceGL*>(const_cast<void*>(user));
    MessageSeverity level = MessageSeverity::Info;  // notifications, performance hints, markers
    // Compile and link failures already come back as the createProgram error, with the log; counting Mesa's
    // copy of them as a device error would fail tests that check bad shader code is refused.
    if (source == GL_DEBUG_SOURCE_SHADER_COMPILER)
        level = MessageSeverity::Info;
    else if (type == GL_DEBUG_TYPE_ERROR)
        level = MessageSeverity::Error;
    else if (type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR || type == GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR ||
             type == GL_DEBUG_TYPE_PORTABILITY)
        level = MessageSeverity::Warning;
    std::string text = "GL debug message " + std::to_string(id) + ": ";
    text.append(message, length >= 0 ? size_t(length) : std::strlen(message));
    device->reportMessage(level, text);
}

GLenum DeviceGL::takeError() {
    GLenum first = GL_NO_ERROR;
    for (int i = 0; i < 16; ++i) {  // GL keeps one flag per error kind; a bounded loop cannot spin
        GLenum error = m_gl.GetError();
        if (error == GL_NO_ERROR) break;
        if (first == GL_NO_ERROR) first = error;
    }
    return first;
}

DeviceGL::~DeviceGL() {
    makeCurrent();
    (void)waitIdle();
    releaseFinishedWork();  // the in-flight lists and what they hold are destroyed here, context current
    for (const Fence& fence : m_fences) m_gl.DeleteSync(fence.sync);
    m_fences.clear();
    m_replay.reset();
    if (m_framebuffers) m_framebuffers->clear();
    // The callback points at this device; a context that lives on (the window's, or a leaked one) must not
    // call it any more.
    if (m_desc.validation) m_gl.DebugMessageCallback(nullptr, nullptr);
    if (liveObjectCount() > 0) {
        // Objects outliving the device would call into a destroyed context from their destructors; keeping
        // the context (a deliberate leak) is the lesser evil. ~Device reports the error.
        (void)m_context.release();
        (void)m_framebuffers.release();
        (void)m_uniformArena.release();
        return;
    }
    m_framebuffers.reset();
    m_uniformArena.reset();
    m_context.reset();
}

// --- creation ------------------------------------------------------------------------------------------------

Result<Ref<Buffer>> DeviceGL::createBufferImpl(const BufferDesc& desc, const void* initialData) {
    makeCurrent();
    return BufferGL::create(*this, desc, initialData);
}

Result<Ref<Texture>> DeviceGL::createTextureImpl(const TextureDesc& desc) {
    makeCurrent();
    return TextureGL::create(*this, desc);
}

Result<Ref<Sampler>> DeviceGL::createSamplerImpl(const SamplerDesc& desc) {
    makeCurrent();
    return SamplerGL::create(*this, desc);
}

Result<Ref<QueryPool>> DeviceGL::createQueryPoolImpl(uint32_t count) {
    makeCurrent();
    return Ref<QueryPool>(std::make_shared<QueryPoolGL>(*this, count));
}

Result<Ref<BlockLayout>> DeviceGL::createBlockLayoutImpl(const BlockLayoutDesc& desc) {
    return Ref<BlockLayout>(std::make_shared<BlockLayoutGL>(*this, desc));
}

Result<Ref<ParameterBlock>> DeviceGL::createParameterBlockImpl(const Ref<BlockLayout>& layout) {
    makeCurrent();
    return ParameterBlockGL::create(*this, layout);
}

Result<Ref<ShaderProgram>> DeviceGL::createProgramImpl(const ProgramDesc& desc) {
    makeCurrent();
    return ProgramGL::create(*this, desc);
}

Result<Ref<Pipeline>> DeviceGL::createGraphicsPipelineImpl(const GraphicsPipelineDesc& desc) {
    if (&desc.program->device() != this)
        return makeError("createGraphicsPipeline '" + desc.label + "': program belongs to another device");
    makeCurrent();
    return PipelineGL::createGraphics(*this, desc);
}

Result<Ref<Pipeline>> DeviceGL::createComputePipelineImpl(const ComputePipelineDesc& desc) {
    if (&desc.program->device() != this)
        return makeError("createComputePipeline '" + desc.label + "': program belongs to another device");
    return PipelineGL::createCompute(*this, desc);
}

std::unique_ptr<CommandEncoder> DeviceGL::createCommandEncoderImpl() {
    return std::make_unique<CommandEncoderGL>(*this);
}

// --- transfers (the neutral layer waited for idle) -----------------------------------------------------------

Status DeviceGL::writeBufferImpl(Buffer& buffer, uint64_t offset, const void* data, uint64_t size) {
    makeCurrent();
    m_gl.NamedBufferSubData(static_cast<BufferGL&>(buffer).name(), GLintptr(offset), GLsizeiptr(size), data);
    return {};
}

Status DeviceGL::readBufferImpl(Buffer& buffer, uint64_t offset, uint64_t size, uint8_t* out) {
    makeCurrent();
    m_gl.GetNamedBufferSubData(static_cast<BufferGL&>(buffer).name(), GLintptr(offset), GLsizeiptr(size), out);
    return {};
}

Status DeviceGL::writeTextureImpl(Texture& texture, uint32_t mipLevel, uint32_t layer, const void* data) {
    makeCurrent();
    static_cast<TextureGL&>(texture).write(mipLevel, layer, data);
    return {};
}

Status DeviceGL::readTextureImpl(Texture& texture, uint32_t mipLevel, uint32_t layer, uint8_t* out) {
    makeCurrent();
    uint64_t size =
        uint64_t(texture.mipWidth(mipLevel)) * texture.mipHeight(mipLevel) * formatTexelSize(texture.desc().format);
    static_cast<TextureGL&>(texture).read(mipLevel, layer, out, size);
    return {};
}

Status DeviceGL::readTimestampsImpl(QueryPool& pool, uint32_t first, uint32_t count, uint64_t* out) {
    makeCurrent();
    return static_cast<QueryPoolGL&>(pool).read(first, count, out);
}

// --- submission ----------------------------------------------------------------------------------------------

Status DeviceGL::submitImpl(CommandList& list, uint64_t serial) {
    makeCurrent();
    FACET_TRY(m_replay->execute(static_cast<CommandListGL&>(list)));
    GLsync sync = m_gl.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    if (!sync) return makeError("submit: glFenceSync failed");
    m_fences.push_back({serial, sync});
    m_gl.Flush();  // start the work now; a later wait must not be the first to push it to the driver
    return {};
}

Status DeviceGL::waitImpl(uint64_t serial) {
    makeCurrent();
    while (!m_fences.empty() && m_fences.front().serial <= serial) {
        // Fences signal in order, so waiting for each older one in turn is waiting for `serial`.
        GLsync sync = m_fences.front().sync;
        for (;;) {
            GLenum result = m_gl.ClientWaitSync(sync, GL_SYNC_FLUSH_COMMANDS_BIT, 1'000'000'000ull);
            if (result == GL_ALREADY_SIGNALED || result == GL_CONDITION_SATISFIED) break;
            if (result == GL_WAIT_FAILED) return makeError("wait: glClientWaitSync failed");
        }
        m_fenceCompleted = m_fences.front().serial;
        m_gl.DeleteSync(sync);
        m_fences.pop_front();
    }
    m_fenceCompleted = std::max(m_fenceCompleted, serial);
    return {};
}

uint64_t DeviceGL::pollCompletedSerialImpl() {
    makeCurrent();
    while (!m_fences.empty()) {
        GLint status = GL_UNSIGNALED;
        m_gl.GetSynciv(m_fences.front().sync, GL_SYNC_STATUS, 1, nullptr, &status);
        if (status != GL_SIGNALED) break;
        m_fenceCompleted = m_fences.front().serial;
        m_gl.DeleteSync(m_fences.front().sync);
        m_fences.pop_front();
    }
    // Serials whose fences are all gone are complete.
    if (m_fences.empty()) m_fenceCompleted = std::max(m_fenceCompleted, m_lastSubmittedSerial);
    return m_fenceCompleted;
}

Status DeviceGL::presentImpl(Texture& texture) {
    if (!m_context->hasWindow()) return makeError("present: the device has no window");
    makeCurrent();
    auto& source = static_cast<TextureGL&>(texture);
    if (isDepthFormat(source.desc().format)) return makeError("present: a depth texture cannot be shown");
    FramebufferKey key;
    key.colorCount = 1;
    key.colors[0] = source.name();
    key.colorIsCube[0] = source.desc().type == TextureType::TextureCube;
    std::string error;
    GLuint fbo = m_framebuffers->get(key, error);
    if (!fbo) return makeError("present: " + error);
    int width = 0, height = 0;
    m_context->windowFramebufferSize(width, height);
    auto w = GLint(source.desc().width), h = GLint(source.desc().height);
    // Raw copy (no sRGB conversion, no scissor), flipped so texture row 0 is the top of the window, which is
    // where the Vulkan swapchain shows it. Replays start by assuming nothing about the scissor test.
    m_gl.Disable(GL_SCISSOR_TEST);
    m_gl.Disable(GL_FRAMEBUFFER_SRGB);
    m_gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    m_gl.BlitNamedFramebuffer(fbo, 0, 0, 0, w, h, 0, height, width, 0, GL_COLOR_BUFFER_BIT,
                              w == width && h == height ? GL_NEAREST : GL_LINEAR);
    m_gl.Enable(GL_FRAMEBUFFER_SRGB);
    m_context->swapBuffers();
    return {};
}

}  // namespace facet::rhi::gl
