#pragma once
// Programs from hand-written GLSL 450, for code that does not use the Facet compiler: RHI tests, the RHI
// demo, benchmarks. One source serves both APIs: after its #version line this inserts FACET_VK or
// FACET_GL and these macros:
//   BIND(set, vkBinding, glBinding)  -> "set = s, binding = vk" (Vulkan) or "binding = gl" (GL)
//   TEX2D(t, s) / TEXCUBE(t, s)      -> sampler2D(t, s) / samplerCube(t, s) (Vulkan), the combined t_s (GL)
//   VERTEX_ID, INSTANCE_ID           -> gl_VertexIndex/gl_VertexID, gl_InstanceIndex/gl_InstanceID
// Declarations that differ (separate texture + sampler vs combined sampler2D) go under #ifdef FACET_VK.
// For Vulkan the source is compiled to SPIR-V in process with glslang and checked with spirv-val.
#include <string>
#include <vector>

#include "facet/rhi/Device.h"

namespace facet::rhi {

struct GlslStage {
    ShaderStage stage;
    std::string source;
};

/// The source with the prelude, as the backend's compiler sees it.
std::string prepareGlsl(Backend backend, const std::string& source);

/// Compiles the stages for the device's backend and creates the program with the given block layouts.
Result<Ref<ShaderProgram>> createGlslProgram(Device& device, const std::vector<GlslStage>& stages,
                                             std::vector<Ref<BlockLayout>> blocks, const std::string& label);

}  // namespace facet::rhi
