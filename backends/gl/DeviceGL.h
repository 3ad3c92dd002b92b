#pragma once
// The OpenGL 4.5 core Device. GL is immediate, so recording fills a command stream (CommandListGL) and
// submit replays it on the device's context (CommandReplayGL), then inserts a fence for the serial.
// One thread: every entry point makes the device's context current first (cheap when it already is).
#include <algorithm>
#include <deque>
#include <memory>

#include "GlContext.h"
#include "GlFunctions.h"
#include "facet/rhi/Device.h"

namespace facet::rhi::gl {

class CommandReplayGL;
class FramebufferCacheGL;
class UniformArenaGL;

class DeviceGL final : public Device {
public:
    /// Creates the context for desc (EGL surfaceless, OSMesa or the GLFW window), loads the entry points,
    /// checks for GL 4.5 core and fills DeviceInfo. Fails with a message, never falls back.
    static Result<std::unique_ptr<Device>> create(const DeviceDesc& desc);
    ~DeviceGL() override;

    const GlFunctions& gl() const { return m_gl; }
    void makeCurrent() { m_context->makeCurrent(); }
    FramebufferCacheGL& framebuffers() { return *m_framebuffers; }
    UniformArenaGL& uniformArena() { return *m_uniformArena; }
    /// Commands in the largest recent list: new encoders reserve that much, so recording a big frame does
    /// not regrow (and copy) its command vector every time.
    size_t commandReserveHint() const { return m_commandReserveHint; }
    void noteCommandCount(size_t count) {
        m_commandReserveHint = std::max(count, m_commandReserveHint - m_commandReserveHint / 8);
    }
    /// GL_TEXTURE_MAX_ANISOTROPY exists (GL 4.6 or ARB/EXT_texture_filter_anisotropic).
    bool hasAnisotropy() const { return m_hasAnisotropy; }
    /// Clears GL's error flags and returns the first one (GL_NO_ERROR when none): creation paths use it to
    /// turn GL_OUT_OF_MEMORY into an Error.
    GLenum takeError();

protected:
    Result<Ref<Buffer>> createBufferImpl(const BufferDesc& desc, const void* initialData) override;
    Result<Ref<Texture>> createTextureImpl(const TextureDesc& desc) override;
    Result<Ref<Sampler>> createSamplerImpl(const SamplerDesc& desc) override;
    Result<Ref<QueryPool>> createQueryPoolImpl(uint32_t count) override;
    Result<Ref<BlockLayout>> createBlockLayoutImpl(const BlockLayoutDesc& desc) override;
    Result<Ref<ParameterBlock>> createParameterBlockImpl(const Ref<BlockLayout>& layout) override;
    Result<Ref<ShaderProgram>> createProgramImpl(const ProgramDesc& desc) override;
    Result<Ref<Pipeline>> createGraphicsPipelineImpl(const GraphicsPipelineDesc& desc) override;
    Result<Ref<Pipeline>> createComputePipelineImpl(const ComputePipelineDesc& desc) override;
    std::unique_ptr<CommandEncoder> createCommandEncoderImpl() override;
    Status writeBufferImpl(Buffer& buffer, uint64_t offset, const void* data, uint64_t size) override;
    Status readBufferImpl(Buffer& buffer, uint64_t offset, uint64_t size, uint8_t* out) override;
    Status writeTextureImpl(Texture& texture, uint32_t mipLevel, uint32_t layer, const void* data) override;
    Status readTextureImpl(Texture& texture, uint32_t mipLevel, uint32_t layer, uint8_t* out) override;
    Status readTimestampsImpl(QueryPool& pool, uint32_t first, uint32_t count, uint64_t* out) override;
    Status submitImpl(CommandList& list, uint64_t serial) override;
    Status waitImpl(uint64_t serial) override;
    uint64_t pollCompletedSerialImpl() override;
    Status presentImpl(Texture& texture) override;

private:
    DeviceGL(const DeviceDesc& desc, std::unique_ptr<GlContext> context);
    Status initialize();
    void queryInfo();
    void setDefaultState();
    static void APIENTRY debugCallback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                       const GLchar* message, const void* user);

    struct Fence {
        uint64_t serial;
        GLsync sync;
    };

    std::unique_ptr<GlContext> m_context;
    GlFunctions m_gl;
    std::unique_ptr<FramebufferCacheGL> m_framebuffers;
    std::unique_ptr<UniformArenaGL> m_uniformArena;
    size_t m_commandReserveHint = 64;
    std::unique_ptr<CommandReplayGL> m_replay;
    std::deque<Fence> m_fences;  // in serial order; the oldest unsignaled first
    uint64_t m_fenceCompleted = 0;
    bool m_hasAnisotropy = false;
};

}  // namespace facet::rhi::gl
