#pragma once
// The render-test scenes: each renders one image on a given device and knows which pixels it must contain.
// They are written once; CrossBackendRenderTest runs every scene on every requested backend, checks the
// expected pixels on each, and compares the backends' images with each other.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "GpuHarness.h"

namespace facet::test {

struct RenderScene {
    std::string name;
    std::function<Result<Image>(rhi::Device&)> render;
    /// "" when the image holds what the scene draws; otherwise the first mismatch.
    std::function<std::string(const Image&)> expect;
};

inline void PrintTo(const RenderScene& scene, std::ostream* out) { *out << scene.name; }

std::vector<RenderScene> basicScenes();     // clear, triangle, depth, blend, cull, sRGB
std::vector<RenderScene> resourceScenes();  // textured instanced quad, two blocks, cube map, mips

/// Helpers shared by the scenes.
namespace scene {
constexpr uint32_t kSize = 64;
Result<rhi::Ref<rhi::Texture>> colorTarget(rhi::Device& device, rhi::Format format = rhi::Format::RGBA8Unorm);
Result<rhi::Ref<rhi::Buffer>> vertexBuffer(rhi::Device& device, const void* data, size_t size,
                                           rhi::BufferUsage usage = rhi::BufferUsage::Vertex);
/// Records `body` inside one render pass that clears the target to `clear`, submits, and reads the image.
Result<Image> renderPass(rhi::Device& device, const rhi::Ref<rhi::Texture>& target,
                         const std::function<void(rhi::CommandEncoder&)>& body, const float clear[4],
                         const rhi::Ref<rhi::Texture>& depth = nullptr);
/// A 1-layer RGBA8 texture filled with one color per texel (row-major, row 0 first).
Result<rhi::Ref<rhi::Texture>> texture(rhi::Device& device, uint32_t width, uint32_t height,
                                       const std::vector<uint32_t>& texels, const std::string& label);
/// Packs r, g, b, a bytes into the little-endian RGBA8 word textures take.
constexpr uint32_t rgba(uint32_t r, uint32_t g, uint32_t b, uint32_t a = 255) {
    return r | (g << 8) | (b << 16) | (a << 24);
}
}  // namespace scene

}  // namespace facet::test
