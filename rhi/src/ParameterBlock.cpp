#include "facet/rhi/ParameterBlock.h"

#include "facet/rhi/Device.h"

namespace facet::rhi {

ParameterBlock::ParameterBlock(Device& device, Ref<BlockLayout> layout)
    : DeviceChild(device), m_layout(std::move(layout)) {
    m_uniformData.assign(m_layout->uniformSize(), 0);
    uint32_t total = 0;
    for (uint32_t i = 0; i < m_layout->slotCount(); ++i) {
        m_slotStart.push_back(total);
        total += m_layout->slot(i).count;
    }
    m_bindings.resize(total);
}

std::string ParameterBlock::where(uint32_t slot) const {
    std::string s = "block '" + m_layout->name() + "'";
    if (slot < m_layout->slotCount()) s += " slot '" + m_layout->slot(slot).name + "'";
    return s;
}

Status ParameterBlock::checkSlot(uint32_t slot, uint32_t element, SlotKind expected, const char* call) const {
    if (slot >= m_layout->slotCount())
        return makeError(std::string(call) + ": block '" + m_layout->name() + "' has no slot " +
                         std::to_string(slot) + " (it has " + std::to_string(m_layout->slotCount()) + ")");
    const SlotDesc& desc = m_layout->slot(slot);
    if (desc.kind != expected)
        return makeError(std::string(call) + ": " + where(slot) + " holds a " + std::string(slotKindName(desc.kind)) +
                         ", not a " + std::string(slotKindName(expected)));
    if (element >= desc.count)
        return makeError(std::string(call) + ": " + where(slot) + " element " + std::to_string(element) +
                         " is out of range (count " + std::to_string(desc.count) + ")");
    return {};
}

Status ParameterBlock::setUniformBytes(uint32_t offset, const void* data, size_t size) {
    if (uint64_t(offset) + size > m_uniformData.size())
        return makeError("setUniformBytes: writing " + std::to_string(size) + " bytes at offset " +
                         std::to_string(offset) + " overruns the " + std::to_string(m_uniformData.size()) +
                         "-byte uniform data of block '" + m_layout->name() + "'");
    if (size) std::memcpy(m_uniformData.data() + offset, data, size);
    m_committed = false;
    return {};
}

static Status checkTexture(const char* call, const std::string& where, const Ref<Texture>& texture,
                           TextureType type, TextureUsage usage, const char* usageName) {
    if (!texture) return makeError(std::string(call) + ": " + where + ": texture is null");
    if (texture->desc().type != type)
        return makeError(std::string(call) + ": " + where + " expects a " +
                         (type == TextureType::TextureCube ? "cube map" : "2D texture") + ", texture '" +
                         texture->desc().label + "' is not one");
    if (!hasFlag(texture->desc().usage, usage))
        return makeError(std::string(call) + ": " + where + ": texture '" + texture->desc().label +
                         "' was not created with " + usageName + " usage");
    return {};
}

Status ParameterBlock::setTexture(uint32_t slot, Ref<Texture> texture, uint32_t element) {
    FACET_TRY(checkSlot(slot, element, SlotKind::SampledTexture, "setTexture"));
    FACET_TRY(checkTexture("setTexture", where(slot), texture, m_layout->slot(slot).textureType,
                           TextureUsage::Sampled, "Sampled"));
    m_bindings[m_slotStart[slot] + element] = SlotBinding{std::move(texture), {}, {}, 0, 0, 0};
    m_committed = false;
    return {};
}

Status ParameterBlock::setSampler(uint32_t slot, Ref<Sampler> sampler, uint32_t element) {
    FACET_TRY(checkSlot(slot, element, SlotKind::Sampler, "setSampler"));
    if (!sampler) return makeError("setSampler: " + where(slot) + ": sampler is null");
    if (sampler->desc().compareEnable != m_layout->slot(slot).comparison)
        return makeError("setSampler: " + where(slot) + " expects a " +
                         (m_layout->slot(slot).comparison ? "comparison" : "non-comparison") + " sampler");
    m_bindings[m_slotStart[slot] + element] = SlotBinding{{}, std::move(sampler), {}, 0, 0, 0};
    m_committed = false;
    return {};
}

Status ParameterBlock::setCombined(uint32_t slot, Ref<Texture> texture, Ref<Sampler> sampler, uint32_t element) {
    FACET_TRY(checkSlot(slot, element, SlotKind::CombinedTextureSampler, "setCombined"));
    FACET_TRY(checkTexture("setCombined", where(slot), texture, m_layout->slot(slot).textureType,
                           TextureUsage::Sampled, "Sampled"));
    if (!sampler) return makeError("setCombined: " + where(slot) + ": sampler is null");
    m_bindings[m_slotStart[slot] + element] = SlotBinding{std::move(texture), std::move(sampler), {}, 0, 0, 0};
    m_committed = false;
    return {};
}

Status ParameterBlock::checkBufferRange(const char* call, uint32_t slot, const Ref<Buffer>& buffer,
                                        uint64_t offset, uint64_t size, BufferUsage needed) const {
    if (!buffer) return makeError(std::string(call) + ": " + where(slot) + ": buffer is null");
    if (!hasFlag(buffer->desc().usage, needed))
        return makeError(std::string(call) + ": " + where(slot) + ": buffer '" + buffer->desc().label +
                         "' was not created with " + (needed == BufferUsage::Uniform ? "Uniform" : "Storage") +
                         " usage");
    uint64_t end = offset + (size ? size : buffer->size() - std::min(offset, buffer->size()));
    if (offset >= buffer->size() || end > buffer->size())
        return makeError(std::string(call) + ": " + where(slot) + ": range [" + std::to_string(offset) + ", " +
                         std::to_string(end) + ") is outside buffer '" + buffer->desc().label + "' of " +
                         std::to_string(buffer->size()) + " bytes");
    const DeviceLimits& limits = device().info().limits;
    uint32_t alignment = needed == BufferUsage::Uniform ? limits.uniformBufferOffsetAlignment
                                                        : limits.storageBufferOffsetAlignment;
    if (alignment && offset % alignment != 0)
        return makeError(std::string(call) + ": " + where(slot) + ": offset " + std::to_string(offset) +
                         " is not a multiple of the device's alignment " + std::to_string(alignment));
    return {};
}

Status ParameterBlock::setUniformBuffer(uint32_t slot, Ref<Buffer> buffer, uint64_t offset, uint64_t size,
                                        uint32_t element) {
    FACET_TRY(checkSlot(slot, element, SlotKind::UniformBuffer, "setUniformBuffer"));
    FACET_TRY(checkBufferRange("setUniformBuffer", slot, buffer, offset, size, BufferUsage::Uniform));
    m_bindings[m_slotStart[slot] + element] = SlotBinding{{}, {}, std::move(buffer), offset, size, 0};
    m_committed = false;
    return {};
}

Status ParameterBlock::setStorageBuffer(uint32_t slot, Ref<Buffer> buffer, uint64_t offset, uint64_t size,
                                        uint32_t element) {
    FACET_TRY(checkSlot(slot, element, SlotKind::StorageBuffer, "setStorageBuffer"));
    FACET_TRY(checkBufferRange("setStorageBuffer", slot, buffer, offset, size, BufferUsage::Storage));
    m_bindings[m_slotStart[slot] + element] = SlotBinding{{}, {}, std::move(buffer), offset, size, 0};
    m_committed = false;
    return {};
}

Status ParameterBlock::setTexelBuffer(uint32_t slot, Ref<Buffer> buffer, Format format, uint64_t offset,
                                      uint64_t size, uint32_t element) {
    const bool storage = slot < m_layout->slotCount() && m_layout->slot(slot).kind == SlotKind::StorageTexelBuffer;
    FACET_TRY(checkSlot(slot, element, storage ? SlotKind::StorageTexelBuffer : SlotKind::UniformTexelBuffer,
                        "setTexelBuffer"));
    FACET_TRY(checkBufferRange("setTexelBuffer", slot, buffer, offset, size, BufferUsage::Storage));
    if (formatTexelSize(format) == 0 || isDepthFormat(format) || format == Format::RGBA8Srgb)
        return makeError("setTexelBuffer: " + where(slot) + ": format " + std::string(formatName(format)) +
                         " is not a texel buffer format");
    const uint64_t bytes = size ? size : buffer->size() - offset;
    if (bytes % formatTexelSize(format) != 0)
        return makeError("setTexelBuffer: " + where(slot) + ": " + std::to_string(bytes) +
                         " bytes are not a whole number of " + std::string(formatName(format)) + " texels");
    SlotBinding b{{}, {}, std::move(buffer), offset, size, 0};
    b.format = format;
    m_bindings[m_slotStart[slot] + element] = std::move(b);
    m_committed = false;
    return {};
}

Status ParameterBlock::setStorageImage(uint32_t slot, Ref<Texture> texture, uint32_t mipLevel) {
    FACET_TRY(checkSlot(slot, 0, SlotKind::StorageImage, "setStorageImage"));
    FACET_TRY(checkTexture("setStorageImage", where(slot), texture, m_layout->slot(slot).textureType,
                           TextureUsage::Storage, "Storage"));
    if (mipLevel >= texture->desc().mipLevels)
        return makeError("setStorageImage: " + where(slot) + ": mip level " + std::to_string(mipLevel) +
                         " does not exist");
    if (texture->desc().format == Format::RGBA8Srgb || isDepthFormat(texture->desc().format))
        return makeError("setStorageImage: " + where(slot) + ": format " +
                         std::string(formatName(texture->desc().format)) + " cannot be a storage image");
    m_bindings[m_slotStart[slot]] = SlotBinding{std::move(texture), {}, {}, 0, 0, mipLevel};
    m_committed = false;
    return {};
}

Status ParameterBlock::slotByName(std::string_view name, uint32_t& index) const {
    if (!m_layout->findSlot(name, index))
        return makeError("block '" + m_layout->name() + "' has no slot named '" + std::string(name) + "'");
    return {};
}

Status ParameterBlock::setTexture(std::string_view slot, Ref<Texture> texture, uint32_t element) {
    uint32_t index = 0;
    FACET_TRY(slotByName(slot, index));
    return setTexture(index, std::move(texture), element);
}

Status ParameterBlock::setSampler(std::string_view slot, Ref<Sampler> sampler, uint32_t element) {
    uint32_t index = 0;
    FACET_TRY(slotByName(slot, index));
    return setSampler(index, std::move(sampler), element);
}

Status ParameterBlock::setStorageBuffer(std::string_view slot, Ref<Buffer> buffer, uint64_t offset,
                                        uint64_t size) {
    uint32_t index = 0;
    FACET_TRY(slotByName(slot, index));
    return setStorageBuffer(index, std::move(buffer), offset, size);
}

Status ParameterBlock::commit() {
    for (uint32_t slot = 0; slot < m_layout->slotCount(); ++slot)
        for (uint32_t e = 0; e < m_layout->slot(slot).count; ++e)
            if (!m_bindings[m_slotStart[slot] + e].isSet())
                return makeError("commit: " + where(slot) + (m_layout->slot(slot).count > 1
                                                                 ? " element " + std::to_string(e)
                                                                 : std::string()) +
                                 " is not set");
    if (m_lastUseSerial > device().completedSerial())
        return makeError("commit: block '" + m_layout->name() + "' is used by submission " +
                         std::to_string(m_lastUseSerial) + ", which has not finished; wait for it first");
    m_resourcesChanged = m_resourceGeneration == 0 || m_bindings != m_committedBindings;
    FACET_TRY(commitImpl());
    if (m_resourcesChanged) {
        m_committedBindings = m_bindings;
        ++m_resourceGeneration;
    }
    m_committed = true;
    return {};
}

}  // namespace facet::rhi
