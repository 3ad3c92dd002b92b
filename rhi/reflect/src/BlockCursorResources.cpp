// BlockCursor's resource writes: a resource node maps to the slot whose name is the path's field names joined
// with '.' (indices dropped: "items.tex"), at the flattened element the indices give (BlockBindingLayout.h).
#include <string>

#include "facet/compiler/sema/Type.h"
#include "facet/rhi/reflect/BlockCursor.h"

namespace facet::rhi::reflect {

namespace layout = compiler::layout;
using layout::LayoutKind;

namespace {

const char* slotNoun(layout::SlotKind kind) {
    switch (kind) {
        case layout::SlotKind::SampledTexture:
            return "a texture";
        case layout::SlotKind::Sampler:
            return "a sampler";
        case layout::SlotKind::CombinedTextureSampler:
            return "a combined texture and sampler";
        case layout::SlotKind::UniformBuffer:
            return "a uniform buffer";
        case layout::SlotKind::StorageBuffer:
            return "a storage buffer";
        case layout::SlotKind::StorageImage:
            return "a storage image";
        case layout::SlotKind::UniformTexelBuffer:
            return "a typed buffer";
        case layout::SlotKind::StorageTexelBuffer:
            return "a read-write typed buffer";
    }
    return "?";
}

/// The slot kind a resource node takes, or false when the node is no resource.
bool slotKindOf(const layout::TypeLayout& node, layout::SlotKind& kind) {
    if (node.kind == LayoutKind::ConstantBuffer) {
        kind = layout::SlotKind::UniformBuffer;
        return true;
    }
    if (node.kind != LayoutKind::Resource) return false;
    switch (node.resourceClass) {
        case layout::ResourceClass::SampledTexture:
            kind = layout::SlotKind::SampledTexture;
            return true;
        case layout::ResourceClass::Sampler:
            kind = layout::SlotKind::Sampler;
            return true;
        case layout::ResourceClass::StorageBuffer:
            kind = layout::SlotKind::StorageBuffer;
            return true;
        case layout::ResourceClass::StorageImage:
            kind = layout::SlotKind::StorageImage;
            return true;
        case layout::ResourceClass::CombinedTextureSampler:
            kind = layout::SlotKind::CombinedTextureSampler;
            return true;
        case layout::ResourceClass::TexelBuffer:
            kind = node.writable ? layout::SlotKind::StorageTexelBuffer : layout::SlotKind::UniformTexelBuffer;
            return true;
        case layout::ResourceClass::None:
            return false;
    }
    return false;
}

}  // namespace

Status BlockCursor::resourceSlot(int expectedSlotKind, const char* given, uint32_t& slot) const {
    FACET_TRY(status());
    const layout::SlotKind want = layout::SlotKind(expectedSlotKind);
    layout::SlotKind have;
    if (!slotKindOf(*m_node, have) || have != want) {
        std::string expected = m_node->type ? compiler::ast::typeName(m_node->type) : "?";
        if (slotKindOf(*m_node, have)) {
            expected += std::string(" (") + slotNoun(have) + ")";
        } else {
            expected = expectedName();
        }
        return typeError(expected, given);
    }
    // The slot named by the field steps: compare segment by segment, building no string.
    for (uint32_t s = 0; s < m_layout->slots.size(); ++s) {
        std::string_view name = m_layout->slots[s].name;
        bool match = true;
        bool first = true;
        for (uint32_t i = 0; i < m_depth && match; ++i) {
            if (m_steps[i].field == nullptr) continue;
            if (!first) {
                if (name.empty() || name.front() != '.') match = false;
                else name.remove_prefix(1);
            }
            first = false;
            const std::string& segment = m_steps[i].field->name;
            if (match && name.substr(0, segment.size()) == segment) {
                name.remove_prefix(segment.size());
            } else {
                match = false;
            }
        }
        if (match && name.empty()) {
            if (m_layout->slots[s].kind != want)
                return fail(std::string("the reflected slot holds ") + slotNoun(m_layout->slots[s].kind) + ", not " +
                            slotNoun(want));
            slot = s;
            return {};
        }
    }
    return fail("no resource slot of the block has this field's name (is it inside a nested block?)");
}

Status BlockCursor::setTexture(Ref<Texture> texture) const {
    uint32_t slot = 0;
    FACET_TRY(resourceSlot(int(layout::SlotKind::SampledTexture), "a texture", slot));
    Status s = m_block->setTexture(slot, std::move(texture), m_element);
    if (!s.ok()) return fail(s.message());
    return {};
}

Status BlockCursor::setSampler(Ref<Sampler> sampler) const {
    uint32_t slot = 0;
    FACET_TRY(resourceSlot(int(layout::SlotKind::Sampler), "a sampler", slot));
    Status s = m_block->setSampler(slot, std::move(sampler), m_element);
    if (!s.ok()) return fail(s.message());
    return {};
}

Status BlockCursor::setStorageBuffer(Ref<Buffer> buffer, uint64_t offset, uint64_t size) const {
    uint32_t slot = 0;
    FACET_TRY(resourceSlot(int(layout::SlotKind::StorageBuffer), "a storage buffer", slot));
    Status s = m_block->setStorageBuffer(slot, std::move(buffer), offset, size, m_element);
    if (!s.ok()) return fail(s.message());
    return {};
}

Status BlockCursor::setUniformBuffer(Ref<Buffer> buffer, uint64_t offset, uint64_t size) const {
    uint32_t slot = 0;
    FACET_TRY(resourceSlot(int(layout::SlotKind::UniformBuffer), "a uniform buffer", slot));
    Status s = m_block->setUniformBuffer(slot, std::move(buffer), offset, size, m_element);
    if (!s.ok()) return fail(s.message());
    return {};
}

Status BlockCursor::setStorageImage(Ref<Texture> texture, uint32_t mipLevel) const {
    uint32_t slot = 0;
    FACET_TRY(resourceSlot(int(layout::SlotKind::StorageImage), "a storage image", slot));
    if (m_element != 0)
        return fail("element " + std::to_string(m_element) + ": the RHI binds storage images at element 0 only");
    Status s = m_block->setStorageImage(slot, std::move(texture), mipLevel);
    if (!s.ok()) return fail(s.message());
    return {};
}

}  // namespace facet::rhi::reflect
