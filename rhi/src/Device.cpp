#include "facet/rhi/Device.h"

#include <algorithm>
#include <cstdio>

namespace facet::rhi {

DeviceChild::DeviceChild(Device& device) : m_device(&device) { ++device.m_liveObjects; }
DeviceChild::~DeviceChild() { --m_device->m_liveObjects; }

Device::Device(const DeviceDesc& desc) : m_desc(desc) { m_info.backend = desc.backend; }

Device::~Device() {
    // Backends wait for idle and call releaseFinishedWork() in their destructors; anything still alive now
    // is held by the application past the device's lifetime.
    if (m_liveObjects > 0) {
        std::string message = "device destroyed while " + std::to_string(m_liveObjects) +
                              " of its objects are still alive; destroy them first";
        reportMessage(MessageSeverity::Error, message);
    }
}

void Device::reportMessage(MessageSeverity severity, std::string_view message) {
    ++m_messageCounts[size_t(severity)];
    if (m_desc.onMessage) {
        m_desc.onMessage(severity, message);
    } else if (severity != MessageSeverity::Info) {
        std::fprintf(stderr, "[facet %s] %s: %.*s\n", std::string(backendName(m_info.backend)).c_str(),
                     severity == MessageSeverity::Error ? "error" : "warning", int(message.size()), message.data());
    }
}

void Device::releaseFinishedWork() {
    uint64_t done = m_completedSerial;
    std::erase_if(m_inFlight, [done](const InFlight& f) { return f.serial <= done; });
}

uint64_t Device::completedSerial() {
    if (m_completedSerial < m_lastSubmittedSerial) {
        m_completedSerial = std::max(m_completedSerial, pollCompletedSerialImpl());
        releaseFinishedWork();
    }
    return m_completedSerial;
}

Result<Ref<Buffer>> Device::createBuffer(const BufferDesc& desc, const void* initialData) {
    if (desc.size == 0) return makeError("createBuffer '" + desc.label + "': size 0 is not allowed");
    if (desc.usage == BufferUsage::None) return makeError("createBuffer '" + desc.label + "': no usage given");
    if (hasFlag(desc.usage, BufferUsage::Uniform) && desc.size > m_info.limits.maxUniformBufferRange &&
        !hasFlag(desc.usage, BufferUsage::Storage))
        return makeError("createBuffer '" + desc.label + "': uniform buffer of " + std::to_string(desc.size) +
                         " bytes exceeds the device limit of " + std::to_string(m_info.limits.maxUniformBufferRange));
    return createBufferImpl(desc, initialData);
}

Result<Ref<Texture>> Device::createTexture(const TextureDesc& desc) {
    const std::string what = "createTexture '" + desc.label + "': ";
    if (desc.format == Format::Undefined) return makeError(what + "format is Undefined");
    if (desc.width == 0 || desc.height == 0) return makeError(what + "zero size");
    uint32_t maxSize = desc.type == TextureType::TextureCube ? m_info.limits.maxTextureSizeCube
                                                             : m_info.limits.maxTextureSize2D;
    if (desc.width > maxSize || desc.height > maxSize)
        return makeError(what + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                         " exceeds the device limit of " + std::to_string(maxSize));
    if (desc.type == TextureType::TextureCube && desc.width != desc.height)
        return makeError(what + "cube map faces must be square");
    uint32_t maxMips = 1;
    while ((std::max(desc.width, desc.height) >> maxMips) > 0) ++maxMips;
    if (desc.mipLevels == 0 || desc.mipLevels > maxMips)
        return makeError(what + std::to_string(desc.mipLevels) + " mip levels requested, at most " +
                         std::to_string(maxMips) + " exist");
    if (desc.usage == TextureUsage::None) return makeError(what + "no usage given");
    if (hasFlag(desc.usage, TextureUsage::Storage) &&
        (isDepthFormat(desc.format) || desc.format == Format::RGBA8Srgb))
        return makeError(what + "format " + std::string(formatName(desc.format)) + " cannot be a storage image");
    return createTextureImpl(desc);
}

Result<Ref<Sampler>> Device::createSampler(const SamplerDesc& desc) {
    if (desc.maxAnisotropy < 1.0f) return makeError("createSampler '" + desc.label + "': maxAnisotropy below 1");
    if (desc.minLod > desc.maxLod) return makeError("createSampler '" + desc.label + "': minLod > maxLod");
    return createSamplerImpl(desc);
}

Result<Ref<QueryPool>> Device::createQueryPool(uint32_t count) {
    if (!m_info.limits.timestamps) return makeError("createQueryPool: the device has no timestamp support");
    if (count == 0) return makeError("createQueryPool: count 0");
    return createQueryPoolImpl(count);
}

Result<Ref<BlockLayout>> Device::createBlockLayout(const BlockLayoutDesc& desc) {
    FACET_TRY(validateBlockLayoutDesc(desc));
    if (desc.uniformSize > m_info.limits.maxUniformBufferRange)
        return makeError("block layout '" + desc.name + "': " + std::to_string(desc.uniformSize) +
                         " bytes of uniform data exceed the device limit of " +
                         std::to_string(m_info.limits.maxUniformBufferRange));
    size_t hash = hashBlockLayoutDesc(desc);
    auto [first, last] = m_layoutCache.equal_range(hash);
    for (auto it = first; it != last;) {
        if (Ref<BlockLayout> existing = it->second.lock()) {
            if (existing->desc() == desc) return existing;
            ++it;
        } else {
            it = m_layoutCache.erase(it);  // a layout nobody holds any more
        }
    }
    Result<Ref<BlockLayout>> created = createBlockLayoutImpl(desc);
    if (created.ok()) m_layoutCache.emplace(hash, created.value());
    return created;
}

Result<Ref<ParameterBlock>> Device::createParameterBlock(const Ref<BlockLayout>& layout) {
    if (!layout) return makeError("createParameterBlock: layout is null");
    if (&layout->device() != this) return makeError("createParameterBlock: layout belongs to another device");
    return createParameterBlockImpl(layout);
}

Result<Ref<ShaderProgram>> Device::createProgram(const ProgramDesc& desc) {
    const std::string what = "createProgram '" + desc.label + "': ";
    if (desc.stages.empty()) return makeError(what + "no shader stages");
    if (desc.blocks.size() > std::min(kMaxBlocks, m_info.limits.maxBoundBlocks))
        return makeError(what + std::to_string(desc.blocks.size()) + " blocks exceed the maximum of " +
                         std::to_string(std::min(kMaxBlocks, m_info.limits.maxBoundBlocks)));
    bool hasCompute = false, hasVertex = false;
    uint32_t seen = 0;
    for (const ShaderStageDesc& stage : desc.stages) {
        uint32_t bit = 1u << uint32_t(stage.stage);
        if (seen & bit) return makeError(what + "two " + std::string(shaderStageName(stage.stage)) + " stages");
        seen |= bit;
        hasCompute |= stage.stage == ShaderStage::Compute;
        hasVertex |= stage.stage == ShaderStage::Vertex;
        if (m_info.backend == Backend::Vulkan && stage.spirv.empty())
            return makeError(what + std::string(shaderStageName(stage.stage)) + " stage has no SPIR-V code");
        if (isGl(m_info.backend) && stage.glsl.empty())
            return makeError(what + std::string(shaderStageName(stage.stage)) + " stage has no GLSL code");
    }
    if (hasCompute && desc.stages.size() != 1) return makeError(what + "a compute stage must be alone");
    if (!hasCompute && !hasVertex) return makeError(what + "a graphics program needs a vertex stage");
    for (size_t i = 0; i < desc.blocks.size(); ++i)
        if (!desc.blocks[i] || &desc.blocks[i]->device() != this)
            return makeError(what + "block layout " + std::to_string(i) + " is null or from another device");
    return createProgramImpl(desc);
}

Result<Ref<Pipeline>> Device::createGraphicsPipeline(const GraphicsPipelineDesc& desc) {
    const std::string what = "createGraphicsPipeline '" + desc.label + "': ";
    if (!desc.program) return makeError(what + "program is null");
    if (desc.program->isCompute()) return makeError(what + "program is a compute program");
    if (desc.colorFormats.size() > kMaxColorAttachments) return makeError(what + "too many color targets");
    for (Format f : desc.colorFormats)
        if (f == Format::Undefined || isDepthFormat(f)) return makeError(what + "invalid color target format");
    if (desc.depthFormat != Format::Undefined && !isDepthFormat(desc.depthFormat))
        return makeError(what + "depth format is not a depth format");
    if ((desc.depth.testEnable || desc.depth.writeEnable) && desc.depthFormat == Format::Undefined)
        return makeError(what + "depth test or write enabled without a depth format");
    if (desc.vertexBuffers.size() > kMaxVertexBuffers) return makeError(what + "too many vertex buffers");
    for (const VertexAttributeDesc& a : desc.attributes) {
        if (a.bufferIndex >= desc.vertexBuffers.size())
            return makeError(what + "attribute at location " + std::to_string(a.location) +
                             " reads vertex buffer " + std::to_string(a.bufferIndex) + ", which is not declared");
        if (a.offset + vertexFormatSize(a.format) > desc.vertexBuffers[a.bufferIndex].stride &&
            desc.vertexBuffers[a.bufferIndex].stride != 0)
            return makeError(what + "attribute at location " + std::to_string(a.location) +
                             " extends past its buffer's stride");
    }
    return createGraphicsPipelineImpl(desc);
}

Result<Ref<Pipeline>> Device::createComputePipeline(const ComputePipelineDesc& desc) {
    if (!desc.program) return makeError("createComputePipeline '" + desc.label + "': program is null");
    if (!desc.program->isCompute())
        return makeError("createComputePipeline '" + desc.label + "': program is not a compute program");
    return createComputePipelineImpl(desc);
}

std::unique_ptr<CommandEncoder> Device::createCommandEncoder() { return createCommandEncoderImpl(); }

static Status checkRange(const char* call, const Ref<Buffer>& buffer, uint64_t offset, uint64_t size) {
    if (!buffer) return makeError(std::string(call) + ": buffer is null");
    if (offset + size > buffer->size() || offset + size < offset)
        return makeError(std::string(call) + ": range [" + std::to_string(offset) + ", " +
                         std::to_string(offset + size) + ") is outside buffer '" + buffer->desc().label + "' of " +
                         std::to_string(buffer->size()) + " bytes");
    return {};
}

Status Device::writeBuffer(const Ref<Buffer>& buffer, uint64_t offset, const void* data, uint64_t size) {
    FACET_TRY(checkRange("writeBuffer", buffer, offset, size));
    if (size == 0) return {};
    FACET_TRY(waitIdle());
    return writeBufferImpl(*buffer, offset, data, size);
}

Result<std::vector<uint8_t>> Device::readBuffer(const Ref<Buffer>& buffer, uint64_t offset, uint64_t size) {
    FACET_TRY(checkRange("readBuffer", buffer, offset, size));
    FACET_TRY(waitIdle());
    std::vector<uint8_t> out(size);
    if (size) FACET_TRY(readBufferImpl(*buffer, offset, size, out.data()));
    return out;
}

static Status checkTextureRegion(const char* call, const Ref<Texture>& texture, uint32_t mip, uint32_t layer) {
    if (!texture) return makeError(std::string(call) + ": texture is null");
    if (mip >= texture->desc().mipLevels || layer >= texture->layerCount())
        return makeError(std::string(call) + ": mip " + std::to_string(mip) + " layer " + std::to_string(layer) +
                         " does not exist in texture '" + texture->desc().label + "'");
    return {};
}

Status Device::writeTexture(const Ref<Texture>& texture, uint32_t mipLevel, uint32_t layer, const void* data,
                            uint64_t size) {
    FACET_TRY(checkTextureRegion("writeTexture", texture, mipLevel, layer));
    uint64_t expected = uint64_t(texture->mipWidth(mipLevel)) * texture->mipHeight(mipLevel) *
                        formatTexelSize(texture->desc().format);
    if (size != expected)
        return makeError("writeTexture: texture '" + texture->desc().label + "' mip " + std::to_string(mipLevel) +
                         " takes " + std::to_string(expected) + " bytes, " + std::to_string(size) + " given");
    if (!hasFlag(texture->desc().usage, TextureUsage::CopyDestination) &&
        !hasFlag(texture->desc().usage, TextureUsage::Sampled))
        return makeError("writeTexture: texture '" + texture->desc().label + "' cannot be written");
    FACET_TRY(waitIdle());
    return writeTextureImpl(*texture, mipLevel, layer, data);
}

Result<std::vector<uint8_t>> Device::readTexture(const Ref<Texture>& texture, uint32_t mipLevel, uint32_t layer) {
    FACET_TRY(checkTextureRegion("readTexture", texture, mipLevel, layer));
    FACET_TRY(waitIdle());
    std::vector<uint8_t> out(uint64_t(texture->mipWidth(mipLevel)) * texture->mipHeight(mipLevel) *
                             formatTexelSize(texture->desc().format));
    FACET_TRY(readTextureImpl(*texture, mipLevel, layer, out.data()));
    return out;
}

Result<std::vector<uint64_t>> Device::readTimestamps(const Ref<QueryPool>& pool, uint32_t first, uint32_t count) {
    if (!pool) return makeError("readTimestamps: pool is null");
    if (uint64_t(first) + count > pool->count()) return makeError("readTimestamps: range out of bounds");
    FACET_TRY(waitIdle());
    std::vector<uint64_t> out(count);
    if (count) FACET_TRY(readTimestampsImpl(*pool, first, count, out.data()));
    return out;
}

Result<uint64_t> Device::submit(const Ref<CommandList>& list) {
    if (!list) return makeError("submit: command list is null");
    if (&list->device() != this) return makeError("submit: command list belongs to another device");
    FACET_TRY(list->checkBlocksUnchanged());
    uint64_t serial = m_lastSubmittedSerial + 1;
    FACET_TRY(submitImpl(*list, serial));
    m_lastSubmittedSerial = serial;
    list->setLastSubmitSerial(serial);
    for (const Ref<ParameterBlock>& block : list->blocks()) block->markUsed(serial);
    m_inFlight.push_back({serial, list});
    // Keep the in-flight list short without waiting: drop what has finished.
    if (m_inFlight.size() > 64) completedSerial();
    return serial;
}

Status Device::wait(uint64_t serial) {
    if (serial > m_lastSubmittedSerial) return makeError("wait: serial " + std::to_string(serial) + " was never submitted");
    if (serial <= m_completedSerial) return {};
    FACET_TRY(waitImpl(serial));
    m_completedSerial = std::max(m_completedSerial, serial);
    releaseFinishedWork();
    return {};
}

Status Device::present(const Ref<Texture>& texture) {
    if (!m_desc.window) return makeError("present: the device was created without a window");
    if (!texture) return makeError("present: texture is null");
    return presentImpl(*texture);
}

}  // namespace facet::rhi
