// DeviceVk creation and destruction: instance, debug messenger, physical-device choice, logical device,
// queue objects and the DeviceInfo/limits the neutral layer validates against.
#include "DeviceVk.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "BlockLayoutVk.h"
#include "DescriptorAllocatorVk.h"
#include "ProgramVk.h"
#include "SwapchainVk.h"
#include "UniformArenaVk.h"
#include "VkDeviceFactory.h"

namespace facet::rhi::vk {

namespace {
constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::string versionString(uint32_t version) {
    return std::to_string(VK_API_VERSION_MAJOR(version)) + "." + std::to_string(VK_API_VERSION_MINOR(version)) + "." +
           std::to_string(VK_API_VERSION_PATCH(version));
}

bool hasExtension(const std::vector<VkExtensionProperties>& list, const char* name) {
    return std::any_of(list.begin(), list.end(),
                       [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

std::vector<VkExtensionProperties> instanceExtensions(const char* layer) {
    uint32_t count = 0;
    vkEnumerateInstanceExtensionProperties(layer, &count, nullptr);
    std::vector<VkExtensionProperties> list(count);
    vkEnumerateInstanceExtensionProperties(layer, &count, list.data());
    list.resize(count);
    return list;
}
}  // namespace

Result<std::unique_ptr<Device>> createVulkanDevice(const DeviceDesc& desc) { return DeviceVk::create(desc); }

Result<std::unique_ptr<Device>> DeviceVk::create(const DeviceDesc& desc) {
    std::unique_ptr<DeviceVk> device(new DeviceVk(desc));
    Status status = device->init();
    if (!status.ok()) return status.error();
    return std::unique_ptr<Device>(std::move(device));
}

DeviceVk::DeviceVk(const DeviceDesc& desc) : Device(desc) {
    const char* force = std::getenv("FACET_VK_FORCE_STAGING");
    m_forceStaging = force && force[0] == '1';
}

Status DeviceVk::init() {
    FACET_TRY(createInstance());
    if (m_desc.window) {
        Result<VkSurfaceKHR> surface = createWindowSurface(m_instance, m_desc.window);
        if (!surface.ok()) return surface.error();
        m_surface = surface.value();
    }
    FACET_TRY(choosePhysicalDevice());
    FACET_TRY(createLogicalDevice());
    FACET_TRY(createQueueObjects());
    fillInfo();
    if (m_desc.window) {
        Result<std::unique_ptr<SwapchainVk>> swapchain = SwapchainVk::create(*this, m_surface, m_desc.window);
        if (!swapchain.ok()) return swapchain.error();
        m_swapchain = std::move(swapchain.value());
    }
    return {};
}

VKAPI_ATTR VkBool32 VKAPI_CALL DeviceVk::debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                       VkDebugUtilsMessageTypeFlagsEXT,
                                                       const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                       void* user) {
    auto* device = static_cast<DeviceVk*>(user);
    MessageSeverity s = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? MessageSeverity::Error
                                                                                   : MessageSeverity::Warning;
    device->reportMessage(s, data && data->pMessage ? data->pMessage : "(no message)");
    return VK_FALSE;
}

Status DeviceVk::createInstance() {
    uint32_t loaderVersion = VK_API_VERSION_1_0;
    if (vkEnumerateInstanceVersion(&loaderVersion) != VK_SUCCESS || loaderVersion < VK_API_VERSION_1_3)
        return makeError("vulkan: the Vulkan loader supports only version " + versionString(loaderVersion) +
                         "; Facet needs 1.3 (install a newer libvulkan1)");

    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    if (m_desc.validation) {
        uint32_t count = 0;
        vkEnumerateInstanceLayerProperties(&count, nullptr);
        std::vector<VkLayerProperties> available(count);
        vkEnumerateInstanceLayerProperties(&count, available.data());
        bool found = std::any_of(available.begin(), available.begin() + count, [](const VkLayerProperties& l) {
            return std::strcmp(l.layerName, kValidationLayer) == 0;
        });
        if (!found)
            return makeError("vulkan: validation was requested but the layer VK_LAYER_KHRONOS_validation is not "
                             "installed (Debian: apt-get install vulkan-validationlayers)");
        layers.push_back(kValidationLayer);
        if (!hasExtension(instanceExtensions(nullptr), VK_EXT_DEBUG_UTILS_EXTENSION_NAME) &&
            !hasExtension(instanceExtensions(kValidationLayer), VK_EXT_DEBUG_UTILS_EXTENSION_NAME))
            return makeError("vulkan: validation was requested but VK_EXT_debug_utils is not available");
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    if (m_desc.window) {
        Result<std::vector<const char*>> needed = surfaceInstanceExtensions();
        if (!needed.ok()) return needed.error();
        std::vector<VkExtensionProperties> available = instanceExtensions(nullptr);
        for (const char* name : needed.value()) {
            if (!hasExtension(available, name))
                return makeError(std::string("vulkan: the window needs instance extension ") + name +
                                 ", which the loader does not offer");
            extensions.push_back(name);
        }
    }

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "facet";
    app.pEngineName = "facet";
    app.apiVersion = VK_API_VERSION_1_3;
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    // Warnings and errors only: INFO and VERBOSE are the loader's chatter, not problems in the program.
    messengerInfo.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = &DeviceVk::debugCallback;
    messengerInfo.pUserData = this;

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pNext = m_desc.validation ? &messengerInfo : nullptr;  // also reports on instance creation itself
    info.pApplicationInfo = &app;
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VkResult result = vkCreateInstance(&info, nullptr, &m_instance);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
        return makeError("vulkan: no Vulkan driver was found (install mesa-vulkan-drivers for lavapipe, or check "
                         "VK_DRIVER_FILES)");
    if (result != VK_SUCCESS) return vkError("instance", "vkCreateInstance", result);

    if (m_desc.validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(m_instance, "vkCreateDebugUtilsMessengerEXT"));
        if (!create) return makeError("vulkan: vkCreateDebugUtilsMessengerEXT is missing");
        FACET_VK_TRY("debug messenger", create(m_instance, &messengerInfo, nullptr, &m_messenger));
    }
    return {};
}

Status DeviceVk::choosePhysicalDevice() {
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(m_instance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(m_instance, &count, devices.data());
    if (count == 0)
        return makeError("vulkan: no Vulkan device was found (install mesa-vulkan-drivers for lavapipe, or check "
                         "VK_DRIVER_FILES)");
    std::string rejected;
    for (VkPhysicalDevice candidate : devices) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(candidate, &props);
        if (props.apiVersion < VK_API_VERSION_1_3) {
            rejected += std::string(props.deviceName) + " (Vulkan " + versionString(props.apiVersion) + "); ";
            continue;
        }
        uint32_t familyCount = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(candidate, &familyCount, nullptr);
        std::vector<VkQueueFamilyProperties> families(familyCount);
        vkGetPhysicalDeviceQueueFamilyProperties(candidate, &familyCount, families.data());
        for (uint32_t i = 0; i < familyCount; ++i) {
            const VkQueueFlags needed = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
            if ((families[i].queueFlags & needed) != needed) continue;
            if (m_surface) {
                VkBool32 present = VK_FALSE;
                vkGetPhysicalDeviceSurfaceSupportKHR(candidate, i, m_surface, &present);
                if (!present) continue;
            }
            m_physicalDevice = candidate;
            m_queueFamily = i;
            m_properties = props;
            vkGetPhysicalDeviceMemoryProperties(candidate, &m_memoryProperties);
            return {};
        }
        rejected += std::string(props.deviceName) +
                    (m_surface ? " (no graphics+compute queue that can present); " : " (no graphics+compute queue); ");
    }
    return makeError("vulkan: no suitable device: " + rejected + "Facet needs Vulkan 1.3 with a graphics+compute queue");
}

Status DeviceVk::createLogicalDevice() {
    VkPhysicalDeviceVulkan11Features have11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
    VkPhysicalDeviceVulkan12Features have12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceVulkan13Features have13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 have{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    have.pNext = &have11;
    have11.pNext = &have12;
    have12.pNext = &have13;
    vkGetPhysicalDeviceFeatures2(m_physicalDevice, &have);

    std::string missing;
    if (!have13.dynamicRendering) missing += " dynamicRendering";
    if (!have13.synchronization2) missing += " synchronization2";
    if (!have12.timelineSemaphore) missing += " timelineSemaphore";
    if (!have12.hostQueryReset) missing += " hostQueryReset";
    if (!missing.empty())
        return makeError(std::string("vulkan: device ") + m_properties.deviceName + " lacks required features:" + missing);

    VkPhysicalDeviceVulkan11Features use11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
    VkPhysicalDeviceVulkan12Features use12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceVulkan13Features use13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 use{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    use.pNext = &use11;
    use11.pNext = &use12;
    use12.pNext = &use13;
    use13.dynamicRendering = VK_TRUE;
    use13.synchronization2 = VK_TRUE;
    use12.timelineSemaphore = VK_TRUE;
    use12.hostQueryReset = VK_TRUE;
    // Optional features that generated shaders may rely on; none of them costs anything when unused.
    use11.shaderDrawParameters = have11.shaderDrawParameters;
    use11.multiview = have11.multiview;  // SV_ViewID (gl_ViewIndex) needs the MultiView capability
    use12.scalarBlockLayout = have12.scalarBlockLayout;
    use12.uniformBufferStandardLayout = have12.uniformBufferStandardLayout;
    use.features.samplerAnisotropy = have.features.samplerAnisotropy;
    use.features.independentBlend = have.features.independentBlend;
    use.features.fragmentStoresAndAtomics = have.features.fragmentStoresAndAtomics;
    use.features.vertexPipelineStoresAndAtomics = have.features.vertexPipelineStoresAndAtomics;
    use.features.shaderStorageImageReadWithoutFormat = have.features.shaderStorageImageReadWithoutFormat;
    use.features.shaderStorageImageWriteWithoutFormat = have.features.shaderStorageImageWriteWithoutFormat;
    use.features.imageCubeArray = have.features.imageCubeArray;
    // System values: SV_SampleIndex (SampleRateShading), SV_PrimitiveID in a fragment shader (its SPIR-V needs
    // the Geometry capability), SV_ClipDistance / SV_CullDistance.
    use.features.sampleRateShading = have.features.sampleRateShading;
    use.features.geometryShader = have.features.geometryShader;
    use.features.shaderClipDistance = have.features.shaderClipDistance;
    use.features.shaderCullDistance = have.features.shaderCullDistance;
    // Scalar types of every width (half, int16_t, int64_t, double, int8_t): the SPIR-V capabilities the
    // compiler's GLSL asks for through GL_EXT_shader_explicit_arithmetic_types and the 8/16-bit storage
    // extensions, in arithmetic, in buffers and in subgroup operations.
    use.features.shaderInt64 = have.features.shaderInt64;
    use.features.shaderInt16 = have.features.shaderInt16;
    use.features.shaderFloat64 = have.features.shaderFloat64;
    use12.shaderFloat16 = have12.shaderFloat16;
    use12.shaderInt8 = have12.shaderInt8;
    use11.storageBuffer16BitAccess = have11.storageBuffer16BitAccess;
    use11.uniformAndStorageBuffer16BitAccess = have11.uniformAndStorageBuffer16BitAccess;
    use11.storagePushConstant16 = have11.storagePushConstant16;
    use12.storageBuffer8BitAccess = have12.storageBuffer8BitAccess;
    use12.uniformAndStorageBuffer8BitAccess = have12.uniformAndStorageBuffer8BitAccess;
    use12.storagePushConstant8 = have12.storagePushConstant8;
    use12.shaderSubgroupExtendedTypes = have12.shaderSubgroupExtendedTypes;
    // 64-bit buffer and groupshared atomics (InterlockedAdd on uint64_t): GL_EXT_shader_atomic_int64.
    use12.shaderBufferInt64Atomics = have12.shaderBufferInt64Atomics;
    use12.shaderSharedInt64Atomics = have12.shaderSharedInt64Atomics;
    m_anisotropy = have.features.samplerAnisotropy;
    m_independentBlend = have.features.independentBlend;

    std::vector<const char*> extensions;
    if (m_surface) {
        uint32_t count = 0;
        vkEnumerateDeviceExtensionProperties(m_physicalDevice, nullptr, &count, nullptr);
        std::vector<VkExtensionProperties> available(count);
        vkEnumerateDeviceExtensionProperties(m_physicalDevice, nullptr, &count, available.data());
        if (!hasExtension(available, VK_KHR_SWAPCHAIN_EXTENSION_NAME))
            return makeError("vulkan: the device cannot present (no VK_KHR_swapchain)");
        extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    }

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = m_queueFamily;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &use;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    FACET_VK_TRY("device", vkCreateDevice(m_physicalDevice, &info, nullptr, &m_device));
    vkGetDeviceQueue(m_device, m_queueFamily, 0, &m_queue);
    return {};
}

Status DeviceVk::createQueueObjects() {
    VkSemaphoreTypeCreateInfo timelineType{VK_STRUCTURE_TYPE_SEMAPHORE_TYPE_CREATE_INFO};
    timelineType.semaphoreType = VK_SEMAPHORE_TYPE_TIMELINE;
    timelineType.initialValue = 0;
    VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    semaphoreInfo.pNext = &timelineType;
    FACET_VK_TRY("device", vkCreateSemaphore(m_device, &semaphoreInfo, nullptr, &m_timeline));
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    FACET_VK_TRY("device", vkCreateFence(m_device, &fenceInfo, nullptr, &m_oneShotFence));
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = m_queueFamily;
    FACET_VK_TRY("device", vkCreateCommandPool(m_device, &poolInfo, nullptr, &m_commandPool));
    m_uniformArena = std::make_unique<UniformArenaVk>(*this);
    m_descriptorAllocator = std::make_unique<DescriptorAllocatorVk>(*this);
    return {};
}

void DeviceVk::fillInfo() {
    VkPhysicalDeviceVulkan12Properties props12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_PROPERTIES};
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &props12;
    vkGetPhysicalDeviceProperties2(m_physicalDevice, &props);
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(m_physicalDevice, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(m_physicalDevice, &familyCount, families.data());

    const VkPhysicalDeviceLimits& l = m_properties.limits;
    m_info.deviceName = m_properties.deviceName;
    m_info.apiVersion = "Vulkan " + versionString(m_properties.apiVersion);
    m_info.driverInfo = std::string(props12.driverName) + " " + props12.driverInfo;
    DeviceLimits& out = m_info.limits;
    out.maxTextureSize2D = l.maxImageDimension2D;
    out.maxTextureSizeCube = l.maxImageDimensionCube;
    out.maxUniformBufferRange = l.maxUniformBufferRange;
    out.maxStorageBufferRange = l.maxStorageBufferRange;
    out.uniformBufferOffsetAlignment = uint32_t(l.minUniformBufferOffsetAlignment);
    out.storageBufferOffsetAlignment = uint32_t(l.minStorageBufferOffsetAlignment);
    out.maxBoundBlocks = std::min(l.maxBoundDescriptorSets, kMaxBlocks);
    out.maxUniformBufferBindings = l.maxPerStageDescriptorUniformBuffers;
    out.maxTextureUnits = l.maxPerStageDescriptorSampledImages;
    out.maxStorageBufferBindings = l.maxPerStageDescriptorStorageBuffers;
    out.maxImageUnits = l.maxPerStageDescriptorStorageImages;
    for (int i = 0; i < 3; ++i) out.maxComputeWorkGroupSize[i] = l.maxComputeWorkGroupSize[i];
    out.maxComputeWorkGroupInvocations = l.maxComputeWorkGroupInvocations;
    out.maxSamplerAnisotropy = m_anisotropy ? l.maxSamplerAnisotropy : 1.0f;
    out.timestamps = l.timestampComputeAndGraphics && families[m_queueFamily].timestampValidBits > 0;
}

DeviceVk::~DeviceVk() {
    if (m_device) {
        (void)waitIdle();
        vkDeviceWaitIdle(m_device);
        m_completedSerial = m_lastSubmittedSerial;
        releaseFinishedWork();
    }
    m_swapchain.reset();
    if (liveObjectCount() != 0) {
        // Objects still alive will call into these on destruction: leak them (the base reports the error).
        (void)m_uniformArena.release();
        (void)m_descriptorAllocator.release();
        if (m_messenger) {
            auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(m_instance, "vkDestroyDebugUtilsMessengerEXT"));
            if (destroy) destroy(m_instance, m_messenger, nullptr);
        }
        return;
    }
    m_pipelineLayouts.clear();
    m_uniformArena.reset();
    m_descriptorAllocator.reset();
    if (m_device) {
        destroyRawBuffer(m_device, m_staging);
        if (m_commandPool) vkDestroyCommandPool(m_device, m_commandPool, nullptr);  // frees its buffers
        if (m_oneShotFence) vkDestroyFence(m_device, m_oneShotFence, nullptr);
        if (m_timeline) vkDestroySemaphore(m_device, m_timeline, nullptr);
        vkDestroyDevice(m_device, nullptr);
    }
    if (m_surface) vkDestroySurfaceKHR(m_instance, m_surface, nullptr);
    if (m_messenger) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(m_instance, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(m_instance, m_messenger, nullptr);
    }
    if (m_instance) vkDestroyInstance(m_instance, nullptr);
}

VkFormatFeatureFlags DeviceVk::formatFeatures(VkFormat format) const {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(m_physicalDevice, format, &props);
    return props.optimalTilingFeatures;
}

Status DeviceVk::allocateMemory(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags required,
                                VkMemoryPropertyFlags preferred, const std::string& what, VkDeviceMemory& memory,
                                VkMemoryPropertyFlags& gotFlags) {
    auto find = [&](VkMemoryPropertyFlags flags) -> int {
        for (uint32_t i = 0; i < m_memoryProperties.memoryTypeCount; ++i)
            if ((requirements.memoryTypeBits & (1u << i)) &&
                (m_memoryProperties.memoryTypes[i].propertyFlags & flags) == flags)
                return int(i);
        return -1;
    };
    int type = find(required | preferred);
    if (type < 0) type = find(required);
    if (type < 0) return makeError("vulkan: " + what + ": no memory type has the required properties");
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = requirements.size;
    info.memoryTypeIndex = uint32_t(type);
    FACET_VK_TRY(what, vkAllocateMemory(m_device, &info, nullptr, &memory));
    gotFlags = m_memoryProperties.memoryTypes[type].propertyFlags;
    return {};
}

Result<std::shared_ptr<PipelineLayoutVk>> DeviceVk::pipelineLayout(const std::vector<Ref<BlockLayout>>& blocks,
                                                                  const std::string& what) {
    std::vector<const BlockLayout*> key;
    for (const Ref<BlockLayout>& block : blocks) key.push_back(block.get());
    auto it = m_pipelineLayouts.find(key);
    if (it != m_pipelineLayouts.end()) {
        if (std::shared_ptr<PipelineLayoutVk> existing = it->second.lock()) return existing;
    }
    std::vector<VkDescriptorSetLayout> setLayouts;
    for (const Ref<BlockLayout>& block : blocks)
        setLayouts.push_back(static_cast<const BlockLayoutVk&>(*block).handle());
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = uint32_t(setLayouts.size());
    info.pSetLayouts = setLayouts.data();
    VkPipelineLayout layout = VK_NULL_HANDLE;
    FACET_VK_TRY(what, vkCreatePipelineLayout(m_device, &info, nullptr, &layout));
    auto created = std::make_shared<PipelineLayoutVk>(m_device, layout, blocks);
    // Drop entries whose layouts died, so the cache does not grow with programs created and destroyed.
    std::erase_if(m_pipelineLayouts, [](const auto& entry) { return entry.second.expired(); });
    m_pipelineLayouts[key] = created;
    return created;
}

}  // namespace facet::rhi::vk
