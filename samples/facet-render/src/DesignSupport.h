#pragma once
// Small pieces the three designs share: the scope module that names the scene's types, matrix writes through a
// cursor, and the material modules of the shader library.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "facet/render/ShaderSystem.h"
#include "facet/render/ShadingDesign.h"
#include "facet/rhi/reflect/BlockCursor.h"

namespace facet::render {

/// An in-memory module that imports `imports`, so type expressions over all of them resolve in its scope
/// (the renderer composes the import list from the scene: quad_light only when the scene has quad lights).
Result<compiler::Module*> makeScopeModule(ShaderSystem& shaders, const std::string& name,
                                          const std::vector<std::string>& imports);

/// Writes a float3 field.
inline Status setVec3(const rhi::reflect::BlockCursor& cursor, const glm::vec3& v) { return cursor.setFloats(&v.x, 3); }

/// Writes a glm matrix (column-major) where the shader reads the float4x4 m[row][col].
Status setMatrix(const rhi::reflect::BlockCursor& cursor, const glm::mat4& matrix);

/// Binds a primitive's buffers unless `boundPrimitive` already is it, then draws it indexed.
void drawPrimitive(rhi::CommandEncoder& encoder, const GpuScene& gpu, uint32_t primitive, uint32_t& boundPrimitive);

/// The order every design records the draws in: the opaque and alpha-tested ones sorted by material, then
/// draw state (so mirrored draws do not switch pipelines back and forth), then primitive; then the blended ones
/// back to front (by the distance from `viewer` to their bounds' center). `states` is drawStatesOfDraws's.
std::vector<uint32_t> sortedDrawOrder(const Scene& scene, const std::vector<DrawState>& states, const glm::vec3& viewer);

/// The draw state of each of the scene's draws: face culling from its material's doubleSided and its world
/// matrix's handedness (FaceCulling::None for every draw when `cullFaces` is false), blending from alphaMode.
std::vector<DrawState> drawStatesOfDraws(const Scene& scene, bool cullFaces);

/// The draw states of the draws for which `selected(drawIndex)` holds.
template <typename Selected>
DrawStateSet drawStatesOf(const DesignContext& context, Selected&& selected) {
    DrawStateSet set = 0;
    for (uint32_t index : context.drawOrder)
        if (selected(index)) set |= drawStateBit(context.drawStates[index]);
    return set;
}

/// Binds `pipeline` unless it is bound already; true when it bound (the caller rebinds its blocks).
bool bindPipeline(rhi::CommandEncoder& encoder, const rhi::Ref<rhi::Pipeline>& pipeline, const rhi::Pipeline*& bound);

}  // namespace facet::render
