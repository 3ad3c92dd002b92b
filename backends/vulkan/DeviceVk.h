#pragma once
// DeviceVk: the Vulkan implementation of rhi::Device. Owns the instance, the logical device and its one
// queue, the timeline semaphore that carries submission serials, the command-buffer pool, and the shared
// sub-allocators (uniform arena, descriptor pools, pipeline-layout cache) the other Vk objects draw from.
#include <vulkan/vulkan.h>

#include <map>
#include <memory>
#include <vector>

#include "BufferVk.h"
#include "VkCommon.h"
#include "facet/rhi/Device.h"

namespace facet::rhi::vk {

class UniformArenaVk;
class DescriptorAllocatorVk;
class PipelineLayoutVk;
class SwapchainVk;

class DeviceVk final : public Device {
public:
    static Result<std::unique_ptr<Device>> create(const DeviceDesc& desc);
    ~DeviceVk() override;

    VkInstance instance() const { return m_instance; }
    VkPhysicalDevice physicalDevice() const { return m_physicalDevice; }
    VkDevice vkDevice() const { return m_device; }
    VkQueue queue() const { return m_queue; }
    uint32_t queueFamily() const { return m_queueFamily; }
    const VkPhysicalDeviceProperties& properties() const { return m_properties; }
    bool anisotropyEnabled() const { return m_anisotropy; }
    bool independentBlendEnabled() const { return m_independentBlend; }
    bool validationEnabled() const { return m_desc.validation; }
    /// FACET_VK_FORCE_STAGING=1 sends every DeviceLocal transfer through a staging buffer even when the
    /// memory is host visible (as on lavapipe), so the path that real GPUs take can be exercised here.
    bool forceStaging() const { return m_forceStaging; }
    VkFormatFeatureFlags formatFeatures(VkFormat format) const;

    /// Allocates memory of the first type having required|preferred, else the first having required.
    Status allocateMemory(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags required,
                          VkMemoryPropertyFlags preferred, const std::string& what, VkDeviceMemory& memory,
                          VkMemoryPropertyFlags& gotFlags);

    /// Command buffers for encoders come from one pool and are reused: a CommandListVk hands its buffer back
    /// when it dies, which the base Device guarantees is after its last submission completed.
    Result<VkCommandBuffer> acquireCommandBuffer();
    void recycleCommandBuffer(VkCommandBuffer cmd);

    /// Internal synchronous work (uploads, readbacks, layout set-up): record into the returned buffer, then
    /// endOneShot submits it and waits for it.
    Result<VkCommandBuffer> beginOneShot(const std::string& what);
    Status endOneShot(VkCommandBuffer cmd, const std::string& what);

    UniformArenaVk& uniformArena() { return *m_uniformArena; }
    DescriptorAllocatorVk& descriptorAllocator() { return *m_descriptorAllocator; }
    /// Pipeline layouts are shared by every program with the same sequence of block layouts.
    Result<std::shared_ptr<PipelineLayoutVk>> pipelineLayout(const std::vector<Ref<BlockLayout>>& blocks,
                                                            const std::string& what);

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
    explicit DeviceVk(const DeviceDesc& desc);
    Status init();
    Status createInstance();
    Status choosePhysicalDevice();
    Status createLogicalDevice();
    Status createQueueObjects();
    void fillInfo();
    /// A host-visible buffer of at least `size` bytes for transfers, reused between calls.
    Result<RawBufferVk*> stagingBuffer(uint64_t size);
    Status waitSerial(uint64_t serial);
    static VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                        VkDebugUtilsMessageTypeFlagsEXT types,
                                                        const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                        void* user);

    VkInstance m_instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT m_messenger = VK_NULL_HANDLE;
    VkSurfaceKHR m_surface = VK_NULL_HANDLE;
    VkPhysicalDevice m_physicalDevice = VK_NULL_HANDLE;
    VkDevice m_device = VK_NULL_HANDLE;
    VkQueue m_queue = VK_NULL_HANDLE;
    uint32_t m_queueFamily = 0;
    VkPhysicalDeviceProperties m_properties{};
    VkPhysicalDeviceMemoryProperties m_memoryProperties{};
    bool m_anisotropy = false;
    bool m_independentBlend = false;
    bool m_forceStaging = false;

    VkSemaphore m_timeline = VK_NULL_HANDLE;  // value = highest completed submission serial
    VkFence m_oneShotFence = VK_NULL_HANDLE;
    VkCommandPool m_commandPool = VK_NULL_HANDLE;
    std::vector<VkCommandBuffer> m_freeCommandBuffers;
    RawBufferVk m_staging;

    std::unique_ptr<UniformArenaVk> m_uniformArena;
    std::unique_ptr<DescriptorAllocatorVk> m_descriptorAllocator;
    std::map<std::vector<const BlockLayout*>, std::weak_ptr<PipelineLayoutVk>> m_pipelineLayouts;
    std::unique_ptr<SwapchainVk> m_swapchain;
};

}  // namespace facet::rhi::vk
