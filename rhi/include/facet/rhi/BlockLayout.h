#pragma once
// The binding model of a parameter block: its uniform-data size and its resource slots, with the binding each
// slot takes on each API (docs/parameter-blocks.md). Layouts are immutable and deduplicated by content: two
// equal descriptions give the same BlockLayout object, so "same layout" is a pointer comparison.
#include <cstdint>
#include <string>
#include <vector>

#include "facet/common/Result.h"
#include "facet/rhi/DeviceChild.h"
#include "facet/rhi/Types.h"

namespace facet::rhi {

/// What a slot holds. On GL, SampledTexture and Sampler slots take no binding of their own: the texture units
/// come from CombinedPair entries (GLSL has only combined samplers).
enum class SlotKind : uint8_t {
    SampledTexture,          // Texture2D / TextureCube
    Sampler,                 // SamplerState / SamplerComparisonState
    CombinedTextureSampler,  // sampler2D: texture and sampler written together
    UniformBuffer,           // nested ConstantBuffer<T>
    StorageBuffer,           // StructuredBuffer / RWStructuredBuffer / ByteAddressBuffer
    StorageImage,            // RWTexture2D
    UniformTexelBuffer,      // Buffer<T>: a buffer read as texels of a format (GLSL samplerBuffer)
    StorageTexelBuffer,      // RWBuffer<T>: a buffer read and written as texels (GLSL imageBuffer)
};
std::string_view slotKindName(SlotKind kind);

/// The GL binding spaces. A block owns a contiguous range in each; the uniform data UBO (when present) is
/// the first entry of its UniformBuffer range.
enum class GlBindingClass : uint8_t { UniformBuffer, TextureUnit, StorageBuffer, ImageUnit, Count };

struct SlotDesc {
    std::string name;         // field name, used in messages ("slot 'albedoMap'")
    SlotKind kind = SlotKind::SampledTexture;
    uint32_t count = 1;       // array size (Texture2D maps[3] has count 3)
    TextureType textureType = TextureType::Texture2D;  // for texture and image slots
    bool writable = false;    // storage buffer/image written by the shader (RW*)
    bool comparison = false;  // sampler slots: SamplerComparisonState
    ShaderStageFlags stages = ShaderStageFlags::All;
    /// Vulkan: binding number in the block's descriptor set.
    uint32_t vkBinding = 0;
    /// GL: first index of this slot inside the block's range of its binding class. Unused for
    /// SampledTexture and Sampler slots (see CombinedPair).
    uint32_t glIndex = 0;
};

/// GL only: one texture unit that samples texture slot element with sampler slot element (a combined
/// sampler2D the shader compiler made from a (Texture2D, SamplerState) pair it saw used together).
/// samplerSlot == kNoSampler means the texture is only fetched (texelFetch) and needs no sampler object.
struct CombinedPair {
    static constexpr uint32_t kNoSampler = ~0u;
    uint32_t textureSlot = 0;
    uint32_t textureElement = 0;
    uint32_t samplerSlot = kNoSampler;
    uint32_t samplerElement = 0;
    uint32_t glUnit = 0;  // index inside the block's TextureUnit range
};

struct BlockLayoutDesc {
    std::string name;          // the block's type name, for messages
    uint32_t uniformSize = 0;  // bytes of plain data (std140); 0 = no uniform buffer
    /// Vulkan binding of the uniform data buffer (0 by the mapping rule).
    uint32_t uniformVkBinding = 0;
    std::vector<SlotDesc> slots;
    std::vector<CombinedPair> combinedPairs;  // GL only
};

/// An immutable, deduplicated block layout. Create through Device::createBlockLayout.
class BlockLayout : public DeviceChild {
public:
    virtual ~BlockLayout() = default;
    const BlockLayoutDesc& desc() const { return m_desc; }
    const std::string& name() const { return m_desc.name; }
    uint32_t uniformSize() const { return m_desc.uniformSize; }
    uint32_t slotCount() const { return uint32_t(m_desc.slots.size()); }
    const SlotDesc& slot(uint32_t index) const { return m_desc.slots[index]; }
    /// Finds a slot by name; returns false when there is none.
    bool findSlot(std::string_view name, uint32_t& index) const;
    /// How many GL bindings of a class the block occupies (its range length).
    uint32_t glRangeSize(GlBindingClass bindingClass) const { return m_glRange[size_t(bindingClass)]; }
    /// Total descriptor elements of a slot kind (Vulkan pool sizing).
    uint32_t elementCount(SlotKind kind) const;

protected:
    BlockLayout(Device& device, BlockLayoutDesc desc);
    BlockLayoutDesc m_desc;
    uint32_t m_glRange[size_t(GlBindingClass::Count)] = {};
};

/// Checks a description for internal consistency (duplicate bindings, pairs naming missing slots, ...).
Status validateBlockLayoutDesc(const BlockLayoutDesc& desc);

/// Value equality of descriptions: the deduplication key.
bool operator==(const SlotDesc& a, const SlotDesc& b);
bool operator==(const CombinedPair& a, const CombinedPair& b);
bool operator==(const BlockLayoutDesc& a, const BlockLayoutDesc& b);
size_t hashBlockLayoutDesc(const BlockLayoutDesc& desc);

/// Builds a BlockLayoutDesc by the default mapping rule of docs/parameter-blocks.md, so hand-written
/// layouts (tests, samples) and the compiler's reflection agree:
///   Vulkan: uniform data at binding 0, then each slot at the next binding in declaration order.
///   GL: uniform data first in the block's UBO range; each UBO, SSBO and image slot at the next index of its
///       class; each combined slot, and each pair added with pair(), at the next texture unit.
class BlockLayoutBuilder {
public:
    explicit BlockLayoutBuilder(std::string name, uint32_t uniformSize = 0);
    BlockLayoutBuilder& texture(std::string name, TextureType type = TextureType::Texture2D, uint32_t count = 1);
    BlockLayoutBuilder& sampler(std::string name, bool comparison = false, uint32_t count = 1);
    BlockLayoutBuilder& combined(std::string name, TextureType type = TextureType::Texture2D, uint32_t count = 1);
    BlockLayoutBuilder& uniformBuffer(std::string name, uint32_t count = 1);
    BlockLayoutBuilder& storageBuffer(std::string name, bool writable = true, uint32_t count = 1);
    BlockLayoutBuilder& storageImage(std::string name, TextureType type = TextureType::Texture2D);
    /// A typed buffer (Buffer<T>: samplerBuffer), or with `writable` a read-write one (RWBuffer<T>: imageBuffer).
    BlockLayoutBuilder& texelBuffer(std::string name, bool writable = false, uint32_t count = 1);
    /// GL: a texture unit sampling texture slot `textureName` with sampler slot `samplerName` ("" = none).
    BlockLayoutBuilder& pair(std::string_view textureName, std::string_view samplerName);
    BlockLayoutBuilder& stages(ShaderStageFlags stages);  // applies to the slots added after it
    BlockLayoutDesc build() const { return m_desc; }

private:
    BlockLayoutBuilder& add(std::string name, SlotKind kind, uint32_t count, TextureType type, bool writable,
                            bool comparison);
    BlockLayoutDesc m_desc;
    uint32_t m_nextVkBinding = 0;
    uint32_t m_nextGl[size_t(GlBindingClass::Count)] = {};
    ShaderStageFlags m_stages = ShaderStageFlags::All;
};

}  // namespace facet::rhi
