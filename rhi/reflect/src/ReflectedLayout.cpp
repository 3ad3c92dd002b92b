#include "facet/rhi/reflect/ReflectedLayout.h"

#include <string>

namespace facet::rhi::reflect {

namespace layout = compiler::layout;

namespace {

// The enums share their values by design (BlockBindingLayout.h); these checks keep it so.
static_assert(uint8_t(layout::SlotKind::SampledTexture) == uint8_t(SlotKind::SampledTexture));
static_assert(uint8_t(layout::SlotKind::Sampler) == uint8_t(SlotKind::Sampler));
static_assert(uint8_t(layout::SlotKind::CombinedTextureSampler) == uint8_t(SlotKind::CombinedTextureSampler));
static_assert(uint8_t(layout::SlotKind::UniformBuffer) == uint8_t(SlotKind::UniformBuffer));
static_assert(uint8_t(layout::SlotKind::StorageBuffer) == uint8_t(SlotKind::StorageBuffer));
static_assert(uint8_t(layout::SlotKind::StorageImage) == uint8_t(SlotKind::StorageImage));
static_assert(uint8_t(layout::SlotKind::UniformTexelBuffer) == uint8_t(SlotKind::UniformTexelBuffer));
static_assert(uint8_t(layout::SlotKind::StorageTexelBuffer) == uint8_t(SlotKind::StorageTexelBuffer));
static_assert(layout::CombinedPair::kNoSampler == CombinedPair::kNoSampler);

SlotKind slotKindOf(layout::SlotKind kind) {
    switch (kind) {
        case layout::SlotKind::SampledTexture:
            return SlotKind::SampledTexture;
        case layout::SlotKind::Sampler:
            return SlotKind::Sampler;
        case layout::SlotKind::CombinedTextureSampler:
            return SlotKind::CombinedTextureSampler;
        case layout::SlotKind::UniformBuffer:
            return SlotKind::UniformBuffer;
        case layout::SlotKind::StorageBuffer:
            return SlotKind::StorageBuffer;
        case layout::SlotKind::StorageImage:
            return SlotKind::StorageImage;
        case layout::SlotKind::UniformTexelBuffer:
            return SlotKind::UniformTexelBuffer;
        case layout::SlotKind::StorageTexelBuffer:
            return SlotKind::StorageTexelBuffer;
    }
    return SlotKind::StorageBuffer;
}

bool isTextureSlot(SlotKind kind) {
    return kind == SlotKind::SampledTexture || kind == SlotKind::CombinedTextureSampler ||
           kind == SlotKind::StorageImage;
}

/// Texture slots need an RHI texture type; other slots keep the default, which nothing reads.
Result<TextureType> textureTypeOf(const layout::SlotLayout& slot, SlotKind kind, const std::string& blockName) {
    if (!isTextureSlot(kind)) return TextureType::Texture2D;
    switch (slot.textureShape) {
        case layout::TextureShape::Texture2D:
            return TextureType::Texture2D;
        case layout::TextureShape::TextureCube:
            return TextureType::TextureCube;
        default:
            return makeError("block '" + blockName + "', slot '" + slot.name + "': a " +
                             layout::textureShapeName(slot.textureShape) +
                             " has no RHI texture type yet (2D textures and cube maps only)");
    }
}

}  // namespace

Result<BlockLayoutDesc> toBlockLayoutDesc(const layout::BlockBindingLayout& block) {
    BlockLayoutDesc desc;
    desc.name = block.name;
    desc.uniformSize = block.uniformSize;
    desc.uniformVkBinding = block.uniformVkBinding;
    for (const layout::SlotLayout& slot : block.slots) {
        SlotDesc out;
        out.name = slot.name;
        out.kind = slotKindOf(slot.kind);
        out.count = slot.count;
        Result<TextureType> type = textureTypeOf(slot, out.kind, block.name);
        if (!type.ok()) return type.error();
        out.textureType = type.value();
        out.writable = slot.writable;
        out.comparison = slot.comparison;
        out.vkBinding = slot.vkBinding;
        out.glIndex = slot.glIndex;
        desc.slots.push_back(std::move(out));
    }
    for (const layout::CombinedPair& pair : block.combinedPairs)
        desc.combinedPairs.push_back(
            {pair.textureSlot, pair.textureElement, pair.samplerSlot, pair.samplerElement, pair.glUnit});
    return desc;
}

Result<std::vector<BlockLayoutDesc>> toBlockLayoutDescs(const layout::ProgramBindingLayout& program) {
    std::vector<BlockLayoutDesc> descs;
    for (const layout::ProgramBlock& block : program.blocks) {
        Result<BlockLayoutDesc> desc = toBlockLayoutDesc(block.layout);
        if (!desc.ok()) return makeError("parameter '" + block.parameterName + "': " + desc.error().message);
        descs.push_back(std::move(desc.value()));
    }
    return descs;
}

}  // namespace facet::rhi::reflect
