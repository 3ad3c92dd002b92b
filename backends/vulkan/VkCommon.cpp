#include "VkCommon.h"

namespace facet::rhi::vk {

const char* vkResultName(VkResult result) {
    switch (result) {
#define FACET_CASE(x) \
    case x: return #x;
        FACET_CASE(VK_SUCCESS)
        FACET_CASE(VK_NOT_READY)
        FACET_CASE(VK_TIMEOUT)
        FACET_CASE(VK_INCOMPLETE)
        FACET_CASE(VK_SUBOPTIMAL_KHR)
        FACET_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        FACET_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        FACET_CASE(VK_ERROR_INITIALIZATION_FAILED)
        FACET_CASE(VK_ERROR_DEVICE_LOST)
        FACET_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        FACET_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        FACET_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        FACET_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        FACET_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        FACET_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        FACET_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        FACET_CASE(VK_ERROR_FRAGMENTED_POOL)
        FACET_CASE(VK_ERROR_UNKNOWN)
        FACET_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
        FACET_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        FACET_CASE(VK_ERROR_FRAGMENTATION)
        FACET_CASE(VK_ERROR_SURFACE_LOST_KHR)
        FACET_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        FACET_CASE(VK_ERROR_OUT_OF_DATE_KHR)
        FACET_CASE(VK_ERROR_INVALID_SHADER_NV)
#undef FACET_CASE
        default: return "VK_RESULT_UNKNOWN";
    }
}

Error vkError(const std::string& what, const char* call, VkResult result) {
    return makeError("vulkan: " + what + ": " + call + " failed with " + vkResultName(result) + " (" +
                     std::to_string(int(result)) + ")");
}

VkFormat toVkFormat(Format format) {
    switch (format) {
        case Format::Undefined: return VK_FORMAT_UNDEFINED;
        case Format::RGBA8Unorm: return VK_FORMAT_R8G8B8A8_UNORM;
        case Format::RGBA8Srgb: return VK_FORMAT_R8G8B8A8_SRGB;
        case Format::RGBA16Float: return VK_FORMAT_R16G16B16A16_SFLOAT;
        case Format::RGBA32Float: return VK_FORMAT_R32G32B32A32_SFLOAT;
        case Format::R32Float: return VK_FORMAT_R32_SFLOAT;
        case Format::R32Uint: return VK_FORMAT_R32_UINT;
        case Format::Depth32Float: return VK_FORMAT_D32_SFLOAT;
        case Format::R32Sint: return VK_FORMAT_R32_SINT;
        case Format::RGBA32Uint: return VK_FORMAT_R32G32B32A32_UINT;
        case Format::RGBA32Sint: return VK_FORMAT_R32G32B32A32_SINT;
    }
    return VK_FORMAT_UNDEFINED;
}

VkImageAspectFlags aspectOf(Format format) {
    return isDepthFormat(format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
}

VkFormat toVkVertexFormat(VertexFormat format) {
    switch (format) {
        case VertexFormat::Float: return VK_FORMAT_R32_SFLOAT;
        case VertexFormat::Float2: return VK_FORMAT_R32G32_SFLOAT;
        case VertexFormat::Float3: return VK_FORMAT_R32G32B32_SFLOAT;
        case VertexFormat::Float4: return VK_FORMAT_R32G32B32A32_SFLOAT;
        case VertexFormat::UByte4Norm: return VK_FORMAT_R8G8B8A8_UNORM;
        case VertexFormat::Uint: return VK_FORMAT_R32_UINT;
        case VertexFormat::Uint2: return VK_FORMAT_R32G32_UINT;
        case VertexFormat::Uint4: return VK_FORMAT_R32G32B32A32_UINT;
    }
    return VK_FORMAT_UNDEFINED;
}

VkFilter toVkFilter(Filter filter) { return filter == Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; }

VkSamplerMipmapMode toVkMipmapMode(Filter filter) {
    return filter == Filter::Nearest ? VK_SAMPLER_MIPMAP_MODE_NEAREST : VK_SAMPLER_MIPMAP_MODE_LINEAR;
}

VkSamplerAddressMode toVkAddressMode(AddressMode mode) {
    switch (mode) {
        case AddressMode::Repeat: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
        case AddressMode::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
        case AddressMode::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        case AddressMode::ClampToBorder: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    }
    return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

VkCompareOp toVkCompareOp(CompareOp op) {
    switch (op) {
        case CompareOp::Never: return VK_COMPARE_OP_NEVER;
        case CompareOp::Less: return VK_COMPARE_OP_LESS;
        case CompareOp::Equal: return VK_COMPARE_OP_EQUAL;
        case CompareOp::LessEqual: return VK_COMPARE_OP_LESS_OR_EQUAL;
        case CompareOp::Greater: return VK_COMPARE_OP_GREATER;
        case CompareOp::NotEqual: return VK_COMPARE_OP_NOT_EQUAL;
        case CompareOp::GreaterEqual: return VK_COMPARE_OP_GREATER_OR_EQUAL;
        case CompareOp::Always: return VK_COMPARE_OP_ALWAYS;
    }
    return VK_COMPARE_OP_ALWAYS;
}

VkBorderColor toVkBorderColor(const float rgba[4]) {
    // Core Vulkan has only three border colours; pick the nearest so GL (which takes any colour) and Vulkan
    // agree on the portable ones.
    if (rgba[3] < 0.5f) return VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    float luminance = (rgba[0] + rgba[1] + rgba[2]) / 3.0f;
    return luminance < 0.5f ? VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK : VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
}

VkPrimitiveTopology toVkTopology(PrimitiveTopology topology) {
    switch (topology) {
        case PrimitiveTopology::TriangleList: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
        case PrimitiveTopology::TriangleStrip: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
        case PrimitiveTopology::LineList: return VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
        case PrimitiveTopology::LineStrip: return VK_PRIMITIVE_TOPOLOGY_LINE_STRIP;
        case PrimitiveTopology::PointList: return VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
    }
    return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
}

VkCullModeFlags toVkCullMode(CullMode mode) {
    switch (mode) {
        case CullMode::None: return VK_CULL_MODE_NONE;
        case CullMode::Front: return VK_CULL_MODE_FRONT_BIT;
        case CullMode::Back: return VK_CULL_MODE_BACK_BIT;
    }
    return VK_CULL_MODE_NONE;
}

VkFrontFace toVkFrontFace(FrontFace face) {
    // The RHI's winding convention is Vulkan's (framebuffer coordinates, row 0 = NDC y -1); the GL backend
    // translates to it, so this is the identity.
    return face == FrontFace::CounterClockwise ? VK_FRONT_FACE_COUNTER_CLOCKWISE : VK_FRONT_FACE_CLOCKWISE;
}

VkBlendFactor toVkBlendFactor(BlendFactor factor) {
    switch (factor) {
        case BlendFactor::Zero: return VK_BLEND_FACTOR_ZERO;
        case BlendFactor::One: return VK_BLEND_FACTOR_ONE;
        case BlendFactor::SrcColor: return VK_BLEND_FACTOR_SRC_COLOR;
        case BlendFactor::OneMinusSrcColor: return VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR;
        case BlendFactor::SrcAlpha: return VK_BLEND_FACTOR_SRC_ALPHA;
        case BlendFactor::OneMinusSrcAlpha: return VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        case BlendFactor::DstColor: return VK_BLEND_FACTOR_DST_COLOR;
        case BlendFactor::OneMinusDstColor: return VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR;
        case BlendFactor::DstAlpha: return VK_BLEND_FACTOR_DST_ALPHA;
        case BlendFactor::OneMinusDstAlpha: return VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA;
    }
    return VK_BLEND_FACTOR_ONE;
}

VkBlendOp toVkBlendOp(BlendOp op) {
    switch (op) {
        case BlendOp::Add: return VK_BLEND_OP_ADD;
        case BlendOp::Subtract: return VK_BLEND_OP_SUBTRACT;
        case BlendOp::ReverseSubtract: return VK_BLEND_OP_REVERSE_SUBTRACT;
        case BlendOp::Min: return VK_BLEND_OP_MIN;
        case BlendOp::Max: return VK_BLEND_OP_MAX;
    }
    return VK_BLEND_OP_ADD;
}

VkIndexType toVkIndexType(IndexFormat format) {
    return format == IndexFormat::Uint16 ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32;
}

VkAttachmentLoadOp toVkLoadOp(LoadOp op) {
    switch (op) {
        case LoadOp::Load: return VK_ATTACHMENT_LOAD_OP_LOAD;
        case LoadOp::Clear: return VK_ATTACHMENT_LOAD_OP_CLEAR;
        case LoadOp::DontCare: return VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    }
    return VK_ATTACHMENT_LOAD_OP_LOAD;
}

VkAttachmentStoreOp toVkStoreOp(StoreOp op) {
    return op == StoreOp::Store ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
}

VkShaderStageFlagBits toVkShaderStage(ShaderStage stage) {
    switch (stage) {
        case ShaderStage::Vertex: return VK_SHADER_STAGE_VERTEX_BIT;
        case ShaderStage::Fragment: return VK_SHADER_STAGE_FRAGMENT_BIT;
        case ShaderStage::Compute: return VK_SHADER_STAGE_COMPUTE_BIT;
    }
    return VK_SHADER_STAGE_VERTEX_BIT;
}

VkShaderStageFlags toVkShaderStages(ShaderStageFlags stages) {
    VkShaderStageFlags flags = 0;
    if (hasFlag(stages, ShaderStageFlags::Vertex)) flags |= VK_SHADER_STAGE_VERTEX_BIT;
    if (hasFlag(stages, ShaderStageFlags::Fragment)) flags |= VK_SHADER_STAGE_FRAGMENT_BIT;
    if (hasFlag(stages, ShaderStageFlags::Compute)) flags |= VK_SHADER_STAGE_COMPUTE_BIT;
    return flags;
}

VkDescriptorType toVkDescriptorType(SlotKind kind) {
    switch (kind) {
        case SlotKind::SampledTexture: return VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE;
        case SlotKind::Sampler: return VK_DESCRIPTOR_TYPE_SAMPLER;
        case SlotKind::CombinedTextureSampler: return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        case SlotKind::UniformBuffer: return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        case SlotKind::StorageBuffer: return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        case SlotKind::StorageImage: return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
        case SlotKind::UniformTexelBuffer: return VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
        case SlotKind::StorageTexelBuffer: return VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
    }
    return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
}

VkMemoryBarrier2 fullMemoryBarrier() {
    VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    barrier.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
    return barrier;
}

void cmdFullBarrier(VkCommandBuffer cmd) {
    VkMemoryBarrier2 barrier = fullMemoryBarrier();
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace facet::rhi::vk
