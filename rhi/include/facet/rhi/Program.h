#pragma once
// Shader programs and pipelines. A program is backend code (SPIR-V for Vulkan, GLSL 450 for GL) plus its
// binding description: the block layout at each block index.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "facet/rhi/BlockLayout.h"
#include "facet/rhi/DeviceChild.h"
#include "facet/rhi/Types.h"

namespace facet::rhi {

struct ShaderStageDesc {
    ShaderStage stage = ShaderStage::Vertex;
    std::vector<uint32_t> spirv;  // Vulkan
    std::string glsl;             // OpenGL: complete "#version 450 core" source
    std::string entryPoint = "main";
};

struct ProgramDesc {
    std::vector<ShaderStageDesc> stages;
    /// Block index i (set i on Vulkan, GL ranges after blocks 0..i-1) takes layout blocks[i].
    std::vector<Ref<BlockLayout>> blocks;
    std::string label;
};

/// A linked program (GL) or set of shader modules plus pipeline layout (Vulkan).
class ShaderProgram : public DeviceChild {
public:
    virtual ~ShaderProgram() = default;
    const ProgramDesc& desc() const { return m_desc; }
    uint32_t blockCount() const { return uint32_t(m_desc.blocks.size()); }
    const Ref<BlockLayout>& blockLayout(uint32_t index) const { return m_desc.blocks[index]; }
    bool isCompute() const;
    /// GL: first binding of block `index` in a binding class (sum of the ranges of blocks before it).
    uint32_t glBase(uint32_t index, GlBindingClass bindingClass) const {
        return m_glBases[index][size_t(bindingClass)];
    }

protected:
    ShaderProgram(Device& device, ProgramDesc desc);
    ProgramDesc m_desc;
    std::vector<std::array<uint32_t, size_t(GlBindingClass::Count)>> m_glBases;
};

struct VertexAttributeDesc {
    uint32_t location = 0;
    uint32_t bufferIndex = 0;
    VertexFormat format = VertexFormat::Float3;
    uint32_t offset = 0;
};

struct VertexBufferLayoutDesc {
    uint32_t stride = 0;
    bool perInstance = false;
};

struct BlendDesc {
    bool enable = false;
    BlendFactor srcColor = BlendFactor::One, dstColor = BlendFactor::Zero;
    BlendOp colorOp = BlendOp::Add;
    BlendFactor srcAlpha = BlendFactor::One, dstAlpha = BlendFactor::Zero;
    BlendOp alphaOp = BlendOp::Add;
};

struct DepthDesc {
    bool testEnable = false;
    bool writeEnable = false;
    CompareOp compare = CompareOp::Less;
};

struct RasterDesc {
    CullMode cull = CullMode::None;
    FrontFace frontFace = FrontFace::CounterClockwise;
};

struct GraphicsPipelineDesc {
    Ref<ShaderProgram> program;
    std::vector<VertexBufferLayoutDesc> vertexBuffers;
    std::vector<VertexAttributeDesc> attributes;
    PrimitiveTopology topology = PrimitiveTopology::TriangleList;
    RasterDesc raster;
    DepthDesc depth;
    std::vector<Format> colorFormats{Format::RGBA8Unorm};
    std::vector<BlendDesc> blend;  // per color target; missing entries mean blending off
    Format depthFormat = Format::Undefined;
    std::string label;
};

struct ComputePipelineDesc {
    Ref<ShaderProgram> program;
    std::string label;
};

class Pipeline : public DeviceChild {
public:
    virtual ~Pipeline() = default;
    bool isCompute() const { return m_compute; }
    const Ref<ShaderProgram>& program() const { return m_program; }
    const GraphicsPipelineDesc& graphicsDesc() const { return m_graphics; }

protected:
    Pipeline(Device& device, GraphicsPipelineDesc desc)
        : DeviceChild(device), m_program(desc.program), m_graphics(std::move(desc)) {}
    Pipeline(Device& device, const ComputePipelineDesc& desc)
        : DeviceChild(device), m_compute(true), m_program(desc.program) {}
    bool m_compute = false;
    Ref<ShaderProgram> m_program;
    GraphicsPipelineDesc m_graphics;
};

}  // namespace facet::rhi
