#pragma once
// The Device: one backend (Vulkan, GL through EGL, GL through OSMesa), chosen at run time. It creates every
// other object, submits command lists and waits for them. Not thread-safe: use a device from one thread.
// The device must outlive every object it created; destroying it earlier reports an error message.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "facet/common/Result.h"
#include "facet/rhi/BlockLayout.h"
#include "facet/rhi/CommandEncoder.h"
#include "facet/rhi/ParameterBlock.h"
#include "facet/rhi/Program.h"
#include "facet/rhi/Resources.h"

namespace facet::rhi {

/// Receives the backend's own diagnostics (Vulkan validation layer, GL debug output, driver messages).
using MessageCallback = std::function<void(MessageSeverity, std::string_view message)>;

struct DeviceDesc {
    Backend backend = Backend::Vulkan;
    /// Vulkan: enable VK_LAYER_KHRONOS_validation (creation fails when it is missing).
    /// GL: a debug context with synchronous debug output.
    bool validation = false;
    MessageCallback onMessage;  // optional; messages are counted either way
    /// Optional GLFWwindow* to present to (see rhi/Window.h); headless when null.
    void* window = nullptr;
};

struct DeviceLimits {
    uint32_t maxTextureSize2D = 0;
    uint32_t maxTextureSizeCube = 0;
    uint32_t maxUniformBufferRange = 0;
    uint32_t maxStorageBufferRange = 0;
    uint32_t uniformBufferOffsetAlignment = 0;
    uint32_t storageBufferOffsetAlignment = 0;
    uint32_t maxBoundBlocks = 0;  // descriptor sets (Vulkan) or kMaxBlocks (GL)
    uint32_t maxUniformBufferBindings = 0;  // per stage (Vulkan) / combined (GL)
    uint32_t maxTextureUnits = 0;
    uint32_t maxStorageBufferBindings = 0;
    uint32_t maxImageUnits = 0;
    uint32_t maxComputeWorkGroupSize[3] = {};
    uint32_t maxComputeWorkGroupInvocations = 0;
    float maxSamplerAnisotropy = 1.0f;
    bool timestamps = false;
};

struct DeviceInfo {
    Backend backend = Backend::Vulkan;
    std::string deviceName;   // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string apiVersion;   // e.g. "Vulkan 1.3.230" or "OpenGL 4.5 (Core Profile) Mesa 22.3.6"
    std::string driverInfo;
    DeviceLimits limits;
};

class Device {
public:
    virtual ~Device();

    const DeviceInfo& info() const { return m_info; }
    Backend backend() const { return m_info.backend; }

    /// initialData (optional) must hold desc.size bytes.
    Result<Ref<Buffer>> createBuffer(const BufferDesc& desc, const void* initialData = nullptr);
    Result<Ref<Texture>> createTexture(const TextureDesc& desc);
    Result<Ref<Sampler>> createSampler(const SamplerDesc& desc);
    Result<Ref<QueryPool>> createQueryPool(uint32_t count);
    /// Returns the existing layout when an equal one is alive (content deduplication).
    Result<Ref<BlockLayout>> createBlockLayout(const BlockLayoutDesc& desc);
    Result<Ref<ParameterBlock>> createParameterBlock(const Ref<BlockLayout>& layout);
    Result<Ref<ShaderProgram>> createProgram(const ProgramDesc& desc);
    Result<Ref<Pipeline>> createGraphicsPipeline(const GraphicsPipelineDesc& desc);
    Result<Ref<Pipeline>> createComputePipeline(const ComputePipelineDesc& desc);
    std::unique_ptr<CommandEncoder> createCommandEncoder();

    /// Synchronous transfers for set-up and tests: they wait for the device to be idle first.
    Status writeBuffer(const Ref<Buffer>& buffer, uint64_t offset, const void* data, uint64_t size);
    Result<std::vector<uint8_t>> readBuffer(const Ref<Buffer>& buffer, uint64_t offset, uint64_t size);
    /// Data is one mip level of one layer (cube face), rows tightly packed.
    Status writeTexture(const Ref<Texture>& texture, uint32_t mipLevel, uint32_t layer, const void* data,
                        uint64_t size);
    Result<std::vector<uint8_t>> readTexture(const Ref<Texture>& texture, uint32_t mipLevel = 0,
                                             uint32_t layer = 0);
    /// Waits for the slots' work, returns their times in nanoseconds and makes the slots writable again.
    Result<std::vector<uint64_t>> readTimestamps(const Ref<QueryPool>& pool, uint32_t first, uint32_t count);

    /// Executes a finished command list; returns its submission serial (increasing from 1).
    Result<uint64_t> submit(const Ref<CommandList>& list);
    Status wait(uint64_t serial);
    Status waitIdle() { return wait(m_lastSubmittedSerial); }
    uint64_t lastSubmittedSerial() const { return m_lastSubmittedSerial; }
    /// Highest serial known to be complete (polls the backend).
    uint64_t completedSerial();

    /// Shows a texture (RGBA8, same size as the window) in the device's window and swaps buffers.
    Status present(const Ref<Texture>& texture);

    uint32_t messageCount(MessageSeverity severity) const { return m_messageCounts[size_t(severity)]; }
    /// Objects created by this device and still alive (buffers, textures, blocks, ...): for leak tests.
    int64_t liveObjectCount() const { return m_liveObjects; }

    /// Backend entry: records a message and forwards it to the callback.
    void reportMessage(MessageSeverity severity, std::string_view message);

protected:
    explicit Device(const DeviceDesc& desc);

    virtual Result<Ref<Buffer>> createBufferImpl(const BufferDesc& desc, const void* initialData) = 0;
    virtual Result<Ref<Texture>> createTextureImpl(const TextureDesc& desc) = 0;
    virtual Result<Ref<Sampler>> createSamplerImpl(const SamplerDesc& desc) = 0;
    virtual Result<Ref<QueryPool>> createQueryPoolImpl(uint32_t count) = 0;
    virtual Result<Ref<BlockLayout>> createBlockLayoutImpl(const BlockLayoutDesc& desc) = 0;
    virtual Result<Ref<ParameterBlock>> createParameterBlockImpl(const Ref<BlockLayout>& layout) = 0;
    virtual Result<Ref<ShaderProgram>> createProgramImpl(const ProgramDesc& desc) = 0;
    virtual Result<Ref<Pipeline>> createGraphicsPipelineImpl(const GraphicsPipelineDesc& desc) = 0;
    virtual Result<Ref<Pipeline>> createComputePipelineImpl(const ComputePipelineDesc& desc) = 0;
    virtual std::unique_ptr<CommandEncoder> createCommandEncoderImpl() = 0;
    virtual Status writeBufferImpl(Buffer& buffer, uint64_t offset, const void* data, uint64_t size) = 0;
    virtual Status readBufferImpl(Buffer& buffer, uint64_t offset, uint64_t size, uint8_t* out) = 0;
    virtual Status writeTextureImpl(Texture& texture, uint32_t mipLevel, uint32_t layer, const void* data) = 0;
    virtual Status readTextureImpl(Texture& texture, uint32_t mipLevel, uint32_t layer, uint8_t* out) = 0;
    virtual Status readTimestampsImpl(QueryPool& pool, uint32_t first, uint32_t count, uint64_t* out) = 0;
    /// Executes the list; must signal completion of `serial` when the GPU is done with it.
    virtual Status submitImpl(CommandList& list, uint64_t serial) = 0;
    virtual Status waitImpl(uint64_t serial) = 0;
    virtual uint64_t pollCompletedSerialImpl() = 0;
    virtual Status presentImpl(Texture& texture) = 0;

    /// Backends call this at the end of their destructor's waitIdle, before destroying API objects.
    void releaseFinishedWork();

    DeviceInfo m_info;
    DeviceDesc m_desc;
    uint64_t m_lastSubmittedSerial = 0;
    uint64_t m_completedSerial = 0;

private:
    friend class DeviceChild;  // keeps m_liveObjects
    struct InFlight {
        uint64_t serial;
        Ref<CommandList> list;
    };
    std::vector<InFlight> m_inFlight;  // lists the GPU may still read; released when their serial completes
    std::unordered_multimap<size_t, std::weak_ptr<BlockLayout>> m_layoutCache;
    uint32_t m_messageCounts[3] = {};
    int64_t m_liveObjects = 0;
};

/// Creates a device for the requested backend. An unavailable backend is an error naming what is missing;
/// there is never a fallback to another backend. Defined by the facet_backends library.
Result<std::unique_ptr<Device>> createDevice(const DeviceDesc& desc);

}  // namespace facet::rhi
