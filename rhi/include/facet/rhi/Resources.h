#pragma once
// Buffers, textures, samplers and timestamp query pools: the objects a parameter block points at.
#include <cstdint>
#include <string>

#include "facet/rhi/DeviceChild.h"
#include "facet/rhi/Types.h"

namespace facet::rhi {

struct BufferDesc {
    uint64_t size = 0;
    BufferUsage usage = BufferUsage::None;
    MemoryLocation memory = MemoryLocation::DeviceLocal;
    std::string label;  // appears in error messages and debuggers
};

/// A linear GPU allocation. Created by Device::createBuffer; owned by whoever holds a Ref.
class Buffer : public DeviceChild {
public:
    virtual ~Buffer() = default;
    const BufferDesc& desc() const { return m_desc; }
    uint64_t size() const { return m_desc.size; }
    /// Persistent CPU pointer for HostUpload / HostReadback buffers; nullptr for DeviceLocal ones.
    /// The memory is coherent: no flush is needed, but the CPU must not write what in-flight work reads.
    void* mappedData() const { return m_mapped; }

protected:
    Buffer(Device& device, BufferDesc desc) : DeviceChild(device), m_desc(std::move(desc)) {}
    BufferDesc m_desc;
    void* m_mapped = nullptr;
};

struct TextureDesc {
    TextureType type = TextureType::Texture2D;
    Format format = Format::RGBA8Unorm;
    uint32_t width = 1;
    uint32_t height = 1;
    uint32_t mipLevels = 1;
    TextureUsage usage = TextureUsage::Sampled;
    std::string label;
};

/// A 2D texture or cube map (6 layers). Render targets are textures with TextureUsage::RenderTarget.
class Texture : public DeviceChild {
public:
    virtual ~Texture() = default;
    const TextureDesc& desc() const { return m_desc; }
    uint32_t layerCount() const { return m_desc.type == TextureType::TextureCube ? 6 : 1; }
    uint32_t mipWidth(uint32_t mip) const { return m_desc.width >> mip ? m_desc.width >> mip : 1; }
    uint32_t mipHeight(uint32_t mip) const { return m_desc.height >> mip ? m_desc.height >> mip : 1; }

protected:
    Texture(Device& device, TextureDesc desc) : DeviceChild(device), m_desc(std::move(desc)) {}
    TextureDesc m_desc;
};

struct SamplerDesc {
    Filter minFilter = Filter::Linear;
    Filter magFilter = Filter::Linear;
    Filter mipFilter = Filter::Linear;
    AddressMode addressU = AddressMode::Repeat;
    AddressMode addressV = AddressMode::Repeat;
    AddressMode addressW = AddressMode::Repeat;
    float maxAnisotropy = 1.0f;  // > 1 enables anisotropic filtering (clamped to the device limit)
    bool compareEnable = false;  // depth-comparison sampler (SamplerComparisonState)
    CompareOp compareOp = CompareOp::LessEqual;
    float minLod = 0.0f;
    float maxLod = 1000.0f;
    float borderColor[4] = {0, 0, 0, 0};  // only transparent black, opaque black, opaque white are portable
    std::string label;
};

class Sampler : public DeviceChild {
public:
    virtual ~Sampler() = default;
    const SamplerDesc& desc() const { return m_desc; }

protected:
    Sampler(Device& device, SamplerDesc desc) : DeviceChild(device), m_desc(std::move(desc)) {}
    SamplerDesc m_desc;
};

/// A fixed number of GPU timestamp slots, written by CommandEncoder::writeTimestamp and read by
/// Device::readTimestamps in nanoseconds.
class QueryPool : public DeviceChild {
public:
    virtual ~QueryPool() = default;
    uint32_t count() const { return m_count; }

protected:
    QueryPool(Device& device, uint32_t count) : DeviceChild(device), m_count(count) {}
    uint32_t m_count;
};

}  // namespace facet::rhi
