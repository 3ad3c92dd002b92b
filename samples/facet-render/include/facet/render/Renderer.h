#pragma once
// The forward renderer: a scene's GPU data, one shading design, the render targets and the frame loop with its
// timing (CPU encode, submit-to-idle, GPU timestamps). Headless; facet-render's main adds the window.
#include <memory>

#include "facet/common/Image.h"
#include "facet/render/GpuScene.h"
#include "facet/render/RenderOptions.h"
#include "facet/render/Scene.h"
#include "facet/render/ShaderSystem.h"
#include "facet/render/ShadingDesign.h"

namespace facet::render {

/// Where one frame's time went.
struct FrameTiming {
    double encodeSeconds = 0;        // everything the design does to produce the frame's commands
    double submitToIdleSeconds = 0;  // submit + wait for idle (on these drivers the GPU work runs here)
    double gpuSeconds = -1;          // timestamps around the frame's commands; -1 when the device has none
};

class Renderer {
public:
    /// Uploads the scene, creates the design and loads it (compiling its variants). `scene` must outlive the
    /// renderer.
    static Result<std::unique_ptr<Renderer>> create(rhi::Device& device, const Scene& scene,
                                                    const RenderOptions& options);
    ~Renderer();

    /// Records, submits and waits for one frame.
    Result<FrameTiming> renderFrame();
    /// The color target's pixels (row 0 = top of the picture).
    Result<Image> readColor();
    const rhi::Ref<rhi::Texture>& colorTarget() const { return m_color; }

    ShadingDesign& design() { return *m_design; }
    ShaderSystem& shaders() { return *m_shaders; }
    const FrameView& view() const { return m_view; }
    /// Seconds spent in create(): upload, and the design's load (variant compiles included).
    double loadSeconds() const { return m_loadSeconds; }
    double uploadSeconds() const { return m_uploadSeconds; }

private:
    Renderer(rhi::Device& device, const Scene& scene) : m_device(device), m_scene(scene) {}
    Status initialize(const RenderOptions& options);

    rhi::Device& m_device;
    const Scene& m_scene;
    std::unique_ptr<GpuScene> m_gpu;
    std::unique_ptr<ShaderSystem> m_shaders;
    std::unique_ptr<DesignContext> m_context;
    std::unique_ptr<ShadingDesign> m_design;
    rhi::Ref<rhi::Texture> m_color, m_depth;
    rhi::Ref<rhi::QueryPool> m_timestamps;
    FrameView m_view;
    uint32_t m_width = 0, m_height = 0;
    double m_loadSeconds = 0, m_uploadSeconds = 0;
};

/// The camera a run uses: options.camera, else the scene's first, else one that frames the scene.
Result<Camera> chooseCamera(const Scene& scene, int32_t index);
/// The frame view of a camera for a viewport (y flipped for the RHI's image convention).
FrameView frameViewOf(const Camera& camera, uint32_t width, uint32_t height);

}  // namespace facet::render
