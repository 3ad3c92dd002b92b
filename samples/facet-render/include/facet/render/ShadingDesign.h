#pragma once
// One of the three shading-system designs (docs/renderer.md): how a design compiles its variants, keeps its
// parameters and records a frame's draws. The renderer owns the device, the scene's GPU data, the render pass and
// the timing; a design only decides what is bound for each draw.
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "facet/render/GpuScene.h"
#include "facet/render/RenderOptions.h"
#include "facet/render/Scene.h"
#include "facet/render/ShaderSystem.h"

namespace facet::render {

/// Per-frame view parameters.
struct FrameView {
    glm::mat4 viewProj{1.0f};  // world to clip, API y flip applied
    glm::vec3 cameraPosition{0.0f};
    float exposure = 1.0f;
};
static_assert(sizeof(FrameView) == 80, "FrameView is compared bytewise (no padding)");

/// What a design did in the last frame (for the summary and the benchmarks).
struct DesignCounters {
    uint32_t draws = 0;
    uint32_t pipelineBinds = 0;
    uint32_t blockBinds = 0;
    uint32_t blockCommits = 0;    // blocks filled and uploaded during the frame
    uint64_t variantLookups = 0;  // per-draw variant lookups (string or ID keyed)
};

/// Everything a design reads; owned by the renderer and alive as long as the design.
struct DesignContext {
    rhi::Device& device;
    const Scene& scene;
    const GpuScene& gpu;
    ShaderSystem& shaders;
    std::vector<uint32_t> drawOrder;  // indices into scene.draws: opaque by material then primitive, then blended
                                      // back to front from the active camera
    std::vector<DrawState> drawStates;  // per scene draw (indexed by draw, not by draw order)
    std::vector<FrameView> cameraViews;  // one per scene camera (or the default view when it has none)
    uint32_t activeCamera = 0;           // the one being rendered
};

class ShadingDesign {
public:
    virtual ~ShadingDesign() = default;
    virtual DesignKind kind() const = 0;
    /// Load time: modules, types, variants the scene needs (compiled here, on first use) and long-lived blocks.
    virtual Status load() = 0;
    /// Records the frame's draws into an open render pass. Everything per frame that is CPU work of the design
    /// (block filling, uploads, variant lookups) happens here, so the renderer's encode time covers it.
    virtual Status encodeFrame(rhi::CommandEncoder& encoder, const FrameView& view) = 0;
    const DesignCounters& counters() const { return m_counters; }
    /// The mean time of one per-draw variant lookup, as encodeFrame does it (key building included), over
    /// `repeats` passes across the frame's draws; -1 for a design that looks nothing up (uber).
    virtual double lookupNanoseconds(uint32_t repeats) = 0;
    /// How many distinct pipeline variants the design compiled.
    virtual uint32_t variantCount() const = 0;

protected:
    DesignCounters m_counters;
};

std::unique_ptr<ShadingDesign> createBlocksDesign(DesignContext& context);
/// The blocks design over shaderlib/scene/forward_interfaces.slang: the material and the light environment are
/// interface-typed ParameterBlock globals, specialized by the program's global arguments.
std::unique_ptr<ShadingDesign> createInterfacesDesign(DesignContext& context);
std::unique_ptr<ShadingDesign> createUberDesign(DesignContext& context);
std::unique_ptr<ShadingDesign> createPreprocessorDesign(DesignContext& context);

}  // namespace facet::render
