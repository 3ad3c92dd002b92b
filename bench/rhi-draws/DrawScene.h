#pragma once
// What every mode of the draw benchmark draws: N small textured triangles into a 256x256 target, each with
// its own block of uniform data (offset, scale, color) + one texture + one sampler, cycling through 100
// prebuilt blocks. The modes differ only in how the per-draw binding is issued.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "facet/rhi/Rhi.h"

namespace facet::bench {

constexpr uint32_t kTargetSize = 256;
constexpr uint32_t kPrebuiltBlocks = 100;

struct DrawUniforms {
    float offsetScale[4];
    float color[4];
};

struct DrawScene {
    rhi::Ref<rhi::Texture> target;
    rhi::Ref<rhi::Pipeline> pipeline;
    rhi::Ref<rhi::BlockLayout> layout;
    std::vector<rhi::Ref<rhi::Texture>> textures;  // 4, used round robin
    rhi::Ref<rhi::Sampler> sampler;
    std::vector<rhi::Ref<rhi::ParameterBlock>> blocks;  // kPrebuiltBlocks, committed

    /// The uniform data of draw i (the same in every mode, so every mode renders the same image).
    static DrawUniforms uniformsFor(uint32_t i);
};

Result<DrawScene> buildDrawScene(rhi::Device& device);

/// Times of one frame, in microseconds: recording the commands, then submit until the device is idle.
struct FrameTime {
    double encodeUs = 0;
    double submitUs = 0;
    double totalUs() const { return encodeUs + submitUs; }
};

/// One way of issuing the frame's draws.
struct Mode {
    std::string name;
    /// Records and runs one frame of `draws` draws.
    std::function<Result<FrameTime>(uint32_t draws)> frame;
};

Mode rhiPrebuiltMode(rhi::Device& device, DrawScene& scene);
Mode rhiFreshBlockMode(rhi::Device& device, DrawScene& scene);
/// Raw API calls on the same driver objects (no RHI on the per-draw or submit path): prebuilt descriptor sets
/// on Vulkan, UBO ranges and texture units on GL.
Result<Mode> rawVulkanMode(rhi::Device& device, DrawScene& scene);
Result<Mode> rawGlMode(rhi::Device& device, DrawScene& scene);

}  // namespace facet::bench
