#include "facet/rhi/BlockLayout.h"

#include <functional>
#include <set>
#include <utility>

namespace facet::rhi {

std::string_view slotKindName(SlotKind kind) {
    switch (kind) {
        case SlotKind::SampledTexture: return "texture";
        case SlotKind::Sampler: return "sampler";
        case SlotKind::CombinedTextureSampler: return "combined texture-sampler";
        case SlotKind::UniformBuffer: return "uniform buffer";
        case SlotKind::StorageBuffer: return "storage buffer";
        case SlotKind::StorageImage: return "storage image";
        case SlotKind::UniformTexelBuffer: return "uniform texel buffer";
        case SlotKind::StorageTexelBuffer: return "storage texel buffer";
    }
    return "unknown";
}

/// The GL binding class a slot occupies, or Count when it takes no GL binding of its own.
static GlBindingClass glClassOf(SlotKind kind) {
    switch (kind) {
        case SlotKind::CombinedTextureSampler: return GlBindingClass::TextureUnit;
        case SlotKind::UniformBuffer: return GlBindingClass::UniformBuffer;
        case SlotKind::StorageBuffer: return GlBindingClass::StorageBuffer;
        case SlotKind::StorageImage: return GlBindingClass::ImageUnit;
        case SlotKind::UniformTexelBuffer: return GlBindingClass::TextureUnit;  // a buffer texture
        case SlotKind::StorageTexelBuffer: return GlBindingClass::ImageUnit;    // a buffer texture as an image
        case SlotKind::SampledTexture:
        case SlotKind::Sampler: return GlBindingClass::Count;
    }
    return GlBindingClass::Count;
}

BlockLayout::BlockLayout(Device& device, BlockLayoutDesc desc) : DeviceChild(device), m_desc(std::move(desc)) {
    auto grow = [&](GlBindingClass c, uint32_t end) {
        uint32_t& range = m_glRange[size_t(c)];
        if (end > range) range = end;
    };
    if (m_desc.uniformSize > 0) grow(GlBindingClass::UniformBuffer, 1);
    for (const SlotDesc& slot : m_desc.slots) {
        GlBindingClass c = glClassOf(slot.kind);
        if (c != GlBindingClass::Count) grow(c, slot.glIndex + slot.count);
    }
    for (const CombinedPair& pair : m_desc.combinedPairs) grow(GlBindingClass::TextureUnit, pair.glUnit + 1);
}

bool BlockLayout::findSlot(std::string_view name, uint32_t& index) const {
    for (uint32_t i = 0; i < m_desc.slots.size(); ++i) {
        if (m_desc.slots[i].name == name) {
            index = i;
            return true;
        }
    }
    return false;
}

uint32_t BlockLayout::elementCount(SlotKind kind) const {
    uint32_t total = 0;
    for (const SlotDesc& slot : m_desc.slots)
        if (slot.kind == kind) total += slot.count;
    return total;
}

Status validateBlockLayoutDesc(const BlockLayoutDesc& desc) {
    const std::string where = "block layout '" + desc.name + "': ";
    std::set<uint32_t> vkBindings;
    if (desc.uniformSize > 0) vkBindings.insert(desc.uniformVkBinding);
    if (desc.uniformSize % 16 != 0)
        return makeError(where + "uniform size " + std::to_string(desc.uniformSize) +
                         " is not a multiple of 16 (std140 rounds a block up to 16 bytes)");
    std::set<std::pair<int, uint32_t>> glIndices;
    if (desc.uniformSize > 0) glIndices.insert({int(GlBindingClass::UniformBuffer), 0});
    std::set<std::string> names;
    for (const SlotDesc& slot : desc.slots) {
        if (slot.count == 0) return makeError(where + "slot '" + slot.name + "' has count 0");
        if (!names.insert(slot.name).second) return makeError(where + "two slots are named '" + slot.name + "'");
        if (!vkBindings.insert(slot.vkBinding).second)
            return makeError(where + "slot '" + slot.name + "' reuses Vulkan binding " +
                             std::to_string(slot.vkBinding));
        GlBindingClass c = glClassOf(slot.kind);
        if (c == GlBindingClass::Count) continue;
        for (uint32_t e = 0; e < slot.count; ++e)
            if (!glIndices.insert({int(c), slot.glIndex + e}).second)
                return makeError(where + "slot '" + slot.name + "' overlaps another slot's GL binding " +
                                 std::to_string(slot.glIndex + e));
        if (slot.kind == SlotKind::StorageImage && slot.count != 1)
            return makeError(where + "storage image slot '" + slot.name + "' must have count 1");
    }
    for (const CombinedPair& pair : desc.combinedPairs) {
        if (pair.textureSlot >= desc.slots.size() ||
            desc.slots[pair.textureSlot].kind != SlotKind::SampledTexture)
            return makeError(where + "a combined pair names slot " + std::to_string(pair.textureSlot) +
                             ", which is not a texture slot");
        if (pair.textureElement >= desc.slots[pair.textureSlot].count)
            return makeError(where + "a combined pair names element " + std::to_string(pair.textureElement) +
                             " of texture slot '" + desc.slots[pair.textureSlot].name + "', which has only " +
                             std::to_string(desc.slots[pair.textureSlot].count));
        if (pair.samplerSlot != CombinedPair::kNoSampler) {
            if (pair.samplerSlot >= desc.slots.size() || desc.slots[pair.samplerSlot].kind != SlotKind::Sampler)
                return makeError(where + "a combined pair names slot " + std::to_string(pair.samplerSlot) +
                                 ", which is not a sampler slot");
            if (pair.samplerElement >= desc.slots[pair.samplerSlot].count)
                return makeError(where + "a combined pair names a sampler element out of range");
        }
        if (!glIndices.insert({int(GlBindingClass::TextureUnit), pair.glUnit}).second)
            return makeError(where + "two combined texture units share index " + std::to_string(pair.glUnit));
    }
    return {};
}

bool operator==(const SlotDesc& a, const SlotDesc& b) {
    return a.name == b.name && a.kind == b.kind && a.count == b.count && a.textureType == b.textureType &&
           a.writable == b.writable && a.comparison == b.comparison && a.stages == b.stages &&
           a.vkBinding == b.vkBinding && a.glIndex == b.glIndex;
}

bool operator==(const CombinedPair& a, const CombinedPair& b) {
    return a.textureSlot == b.textureSlot && a.textureElement == b.textureElement &&
           a.samplerSlot == b.samplerSlot && a.samplerElement == b.samplerElement && a.glUnit == b.glUnit;
}

bool operator==(const BlockLayoutDesc& a, const BlockLayoutDesc& b) {
    return a.name == b.name && a.uniformSize == b.uniformSize && a.uniformVkBinding == b.uniformVkBinding &&
           a.slots == b.slots && a.combinedPairs == b.combinedPairs;
}

size_t hashBlockLayoutDesc(const BlockLayoutDesc& desc) {
    size_t h = std::hash<std::string>()(desc.name);
    auto mix = [&h](uint64_t v) { h ^= std::hash<uint64_t>()(v) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
    mix(desc.uniformSize);
    mix(desc.uniformVkBinding);
    for (const SlotDesc& s : desc.slots) {
        mix(std::hash<std::string>()(s.name));
        mix((uint64_t(s.kind) << 48) | (uint64_t(s.count) << 16) | (uint64_t(s.textureType) << 8) |
            (uint64_t(s.writable) << 1) | uint64_t(s.comparison));
        mix((uint64_t(s.vkBinding) << 32) | s.glIndex);
        mix(uint64_t(s.stages));
    }
    for (const CombinedPair& p : desc.combinedPairs) {
        mix((uint64_t(p.textureSlot) << 32) | p.textureElement);
        mix((uint64_t(p.samplerSlot) << 32) | p.samplerElement);
        mix(p.glUnit);
    }
    return h;
}

BlockLayoutBuilder::BlockLayoutBuilder(std::string name, uint32_t uniformSize) {
    m_desc.name = std::move(name);
    m_desc.uniformSize = uniformSize;
    // Vulkan binding 0 stays reserved for the uniform data even when a block has none, so a type that gains
    // plain data keeps its resource bindings. GL ranges are packed: the UBO index is taken only when used.
    m_desc.uniformVkBinding = 0;
    m_nextVkBinding = 1;
    m_nextGl[size_t(GlBindingClass::UniformBuffer)] = uniformSize > 0 ? 1 : 0;
}

BlockLayoutBuilder& BlockLayoutBuilder::add(std::string name, SlotKind kind, uint32_t count, TextureType type,
                                            bool writable, bool comparison) {
    SlotDesc slot;
    slot.name = std::move(name);
    slot.kind = kind;
    slot.count = count;
    slot.textureType = type;
    slot.writable = writable;
    slot.comparison = comparison;
    slot.stages = m_stages;
    slot.vkBinding = m_nextVkBinding++;
    GlBindingClass c = glClassOf(kind);
    if (c != GlBindingClass::Count) {
        slot.glIndex = m_nextGl[size_t(c)];
        m_nextGl[size_t(c)] += count;
    }
    m_desc.slots.push_back(std::move(slot));
    return *this;
}

BlockLayoutBuilder& BlockLayoutBuilder::texture(std::string name, TextureType type, uint32_t count) {
    return add(std::move(name), SlotKind::SampledTexture, count, type, false, false);
}
BlockLayoutBuilder& BlockLayoutBuilder::sampler(std::string name, bool comparison, uint32_t count) {
    return add(std::move(name), SlotKind::Sampler, count, TextureType::Texture2D, false, comparison);
}
BlockLayoutBuilder& BlockLayoutBuilder::combined(std::string name, TextureType type, uint32_t count) {
    return add(std::move(name), SlotKind::CombinedTextureSampler, count, type, false, false);
}
BlockLayoutBuilder& BlockLayoutBuilder::uniformBuffer(std::string name, uint32_t count) {
    return add(std::move(name), SlotKind::UniformBuffer, count, TextureType::Texture2D, false, false);
}
BlockLayoutBuilder& BlockLayoutBuilder::storageBuffer(std::string name, bool writable, uint32_t count) {
    return add(std::move(name), SlotKind::StorageBuffer, count, TextureType::Texture2D, writable, false);
}
BlockLayoutBuilder& BlockLayoutBuilder::storageImage(std::string name, TextureType type) {
    return add(std::move(name), SlotKind::StorageImage, 1, type, true, false);
}
BlockLayoutBuilder& BlockLayoutBuilder::texelBuffer(std::string name, bool writable, uint32_t count) {
    return add(std::move(name), writable ? SlotKind::StorageTexelBuffer : SlotKind::UniformTexelBuffer, count,
               TextureType::Texture2D, writable, false);
}
BlockLayoutBuilder& BlockLayoutBuilder::stages(ShaderStageFlags stages) {
    m_stages = stages;
    return *this;
}

BlockLayoutBuilder& BlockLayoutBuilder::pair(std::string_view textureName, std::string_view samplerName) {
    CombinedPair pair;
    // Unknown names are kept as out-of-range indices so validateBlockLayoutDesc reports them.
    pair.textureSlot = uint32_t(m_desc.slots.size());
    for (uint32_t i = 0; i < m_desc.slots.size(); ++i)
        if (m_desc.slots[i].name == textureName) pair.textureSlot = i;
    if (!samplerName.empty()) {
        pair.samplerSlot = uint32_t(m_desc.slots.size());
        for (uint32_t i = 0; i < m_desc.slots.size(); ++i)
            if (m_desc.slots[i].name == samplerName) pair.samplerSlot = i;
    }
    pair.glUnit = m_nextGl[size_t(GlBindingClass::TextureUnit)]++;
    m_desc.combinedPairs.push_back(pair);
    return *this;
}

}  // namespace facet::rhi
