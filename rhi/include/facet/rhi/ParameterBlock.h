#pragma once
// A ParameterBlock: one filled instance of a BlockLayout. Written once (uniform bytes at offsets, resources at
// slots), committed once (uniform upload + descriptor writes), then bound by index on any number of draws
// and frames; binding never re-uploads. Every write is checked against the layout.
#include <cstdint>
#include <cstring>
#include <vector>

#include "facet/common/Result.h"
#include "facet/rhi/BlockLayout.h"
#include "facet/rhi/Resources.h"

namespace facet::rhi {

class Device;

/// What one slot element currently holds.
struct SlotBinding {
    Ref<Texture> texture;
    Ref<Sampler> sampler;
    Ref<Buffer> buffer;
    uint64_t offset = 0;  // buffer range start
    uint64_t size = 0;    // buffer range size (0 = to the end of the buffer)
    uint32_t mipLevel = 0;  // storage images
    Format format = Format::Undefined;  // texel buffers: the format their texels are read and written in
    bool isSet() const { return texture || sampler || buffer; }
    bool operator==(const SlotBinding&) const = default;
};

class ParameterBlock : public DeviceChild {
public:
    virtual ~ParameterBlock() = default;

    const Ref<BlockLayout>& layout() const { return m_layout; }

    /// Copies bytes into the block's uniform data (std140 offsets from reflection).
    Status setUniformBytes(uint32_t offset, const void* data, size_t size);
    template <class T>
    Status setUniform(uint32_t offset, const T& value) { return setUniformBytes(offset, &value, sizeof(T)); }
    const std::vector<uint8_t>& uniformBytes() const { return m_uniformData; }

    Status setTexture(uint32_t slot, Ref<Texture> texture, uint32_t element = 0);
    Status setSampler(uint32_t slot, Ref<Sampler> sampler, uint32_t element = 0);
    Status setCombined(uint32_t slot, Ref<Texture> texture, Ref<Sampler> sampler, uint32_t element = 0);
    /// size 0 binds from offset to the end of the buffer.
    Status setUniformBuffer(uint32_t slot, Ref<Buffer> buffer, uint64_t offset = 0, uint64_t size = 0,
                            uint32_t element = 0);
    Status setStorageBuffer(uint32_t slot, Ref<Buffer> buffer, uint64_t offset = 0, uint64_t size = 0,
                            uint32_t element = 0);
    Status setStorageImage(uint32_t slot, Ref<Texture> texture, uint32_t mipLevel = 0);
    /// A texel buffer slot (Buffer<T>, RWBuffer<T>): `buffer` (created with Storage usage) seen as texels of
    /// `format` (a color format, R32Float ... RGBA32Sint); size 0 binds from offset to the end.
    Status setTexelBuffer(uint32_t slot, Ref<Buffer> buffer, Format format, uint64_t offset = 0, uint64_t size = 0,
                          uint32_t element = 0);

    /// Slot lookups by name, for code without reflection (hand-written GLSL and layouts).
    Status setTexture(std::string_view slot, Ref<Texture> texture, uint32_t element = 0);
    Status setSampler(std::string_view slot, Ref<Sampler> sampler, uint32_t element = 0);
    Status setStorageBuffer(std::string_view slot, Ref<Buffer> buffer, uint64_t offset = 0, uint64_t size = 0);

    /// Uploads the uniform data and writes the descriptors. Fails when a slot is unset, or when work that
    /// uses this block has been submitted and has not finished (wait first: a commit never races the GPU).
    Status commit();
    bool committed() const { return m_committed; }

    /// Incremented by every commit that changed a resource (not only uniform bytes). A command list remembers
    /// the value it recorded, and submitting it after such a change is refused on every backend: a Vulkan
    /// command buffer refers to the descriptors it was recorded with. Changing uniform values keeps recorded
    /// lists valid (they see the new values).
    uint64_t resourceGeneration() const { return m_resourceGeneration; }

    /// The device submission serial of the last command list that bound this block (internal bookkeeping).
    uint64_t lastUseSerial() const { return m_lastUseSerial; }
    void markUsed(uint64_t serial) { m_lastUseSerial = serial; }

    const SlotBinding& binding(uint32_t slot, uint32_t element = 0) const {
        return m_bindings[m_slotStart[slot] + element];
    }

protected:
    ParameterBlock(Device& device, Ref<BlockLayout> layout);
    /// Backend hook: upload m_uniformData and, when resourcesChanged(), write every slot's descriptor.
    virtual Status commitImpl() = 0;
    /// During commitImpl: whether any slot holds something other than at the last commit (true the first time).
    bool resourcesChanged() const { return m_resourcesChanged; }

    Ref<BlockLayout> m_layout;
    std::vector<uint8_t> m_uniformData;
    std::vector<SlotBinding> m_bindings;  // all slot elements, slot by slot
    std::vector<uint32_t> m_slotStart;    // index into m_bindings of each slot's element 0
    bool m_committed = false;
    uint64_t m_lastUseSerial = 0;

private:
    friend class CommandEncoder;
    uint64_t m_recordingEncoderId = 0;  // the encoder that already keeps this block alive
    std::vector<SlotBinding> m_committedBindings;  // what the last commit wrote (keeps those objects alive)
    bool m_resourcesChanged = true;
    uint64_t m_resourceGeneration = 0;
    Status checkSlot(uint32_t slot, uint32_t element, SlotKind expected, const char* call) const;
    Status checkBufferRange(const char* call, uint32_t slot, const Ref<Buffer>& buffer, uint64_t offset,
                            uint64_t size, BufferUsage needed) const;
    Status slotByName(std::string_view name, uint32_t& index) const;
    std::string where(uint32_t slot) const;
};

}  // namespace facet::rhi
