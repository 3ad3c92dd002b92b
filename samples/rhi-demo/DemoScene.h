#pragma once
// The RHI demo scene: a grid of lit, textured cubes drawn with parameter blocks (one camera block, two
// material blocks, one block per object), all built once and reused for every frame.
#include <memory>

#include "facet/common/Image.h"
#include "facet/rhi/Rhi.h"

namespace facet::demo {

class DemoScene {
public:
    /// Builds the scene's resources, blocks and pipeline on the device.
    static Result<std::unique_ptr<DemoScene>> create(rhi::Device& device, uint32_t width, uint32_t height);

    /// Records and submits one frame at time `seconds` into the color target.
    Status renderFrame(float seconds);
    Result<Image> readColor();
    const rhi::Ref<rhi::Texture>& colorTarget() const { return m_color; }
    uint32_t drawCount() const;

private:
    explicit DemoScene(rhi::Device& device) : m_device(device) {}
    Status build(uint32_t width, uint32_t height);

    rhi::Device& m_device;
    rhi::Ref<rhi::Texture> m_color, m_depth;
    rhi::Ref<rhi::Pipeline> m_pipeline;
    rhi::Ref<rhi::Buffer> m_vertices, m_indices;
    rhi::Ref<rhi::ParameterBlock> m_camera;
    std::vector<rhi::Ref<rhi::ParameterBlock>> m_materials;
    std::vector<rhi::Ref<rhi::ParameterBlock>> m_objects;
    uint32_t m_indexCount = 0;
};

}  // namespace facet::demo
