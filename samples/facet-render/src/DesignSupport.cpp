#include "DesignSupport.h"

#include <algorithm>
#include <numeric>

namespace facet::render {

Result<compiler::Module*> makeScopeModule(ShaderSystem& shaders, const std::string& name,
                                          const std::vector<std::string>& imports) {
    std::string source = "// The scene's types, named in one scope (written by facet-render).\n";
    for (const std::string& module : imports) source += "import " + module + ";\n";
    return shaders.session().loadModuleFromSource("facet-render/" + name + "-scope.slang", source);
}

Status setMatrix(const rhi::reflect::BlockCursor& cursor, const glm::mat4& matrix) {
    float rows[16];
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) rows[r * 4 + c] = matrix[c][r];
    return cursor.setFloats(rows, 16);
}

void drawPrimitive(rhi::CommandEncoder& encoder, const GpuScene& gpu, uint32_t primitive, uint32_t& boundPrimitive) {
    const GpuPrimitive& p = gpu.primitives()[primitive];
    if (primitive != boundPrimitive) {
        encoder.setVertexBuffer(0, p.vertices);
        encoder.setIndexBuffer(p.indices, rhi::IndexFormat::Uint32);
        boundPrimitive = primitive;
    }
    encoder.drawIndexed(p.indexCount);
}

namespace {

/// The world-space center of a draw's primitive's bounding box.
glm::vec3 worldCenter(const Scene& scene, const DrawItem& draw) {
    const std::vector<Vertex>& vertices = scene.primitives[draw.primitive].vertices;
    if (vertices.empty()) return glm::vec3(draw.world[3]);
    glm::vec3 lo = vertices[0].position, hi = vertices[0].position;
    for (const Vertex& v : vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
    return glm::vec3(draw.world * glm::vec4((lo + hi) * 0.5f, 1.0f));
}

}  // namespace

std::vector<uint32_t> sortedDrawOrder(const Scene& scene, const std::vector<DrawState>& states, const glm::vec3& viewer) {
    std::vector<uint32_t> order(scene.draws.size());
    std::iota(order.begin(), order.end(), 0u);
    // Blended draws go last, farthest first, so each blends over what is behind it.
    std::vector<float> distance(scene.draws.size(), 0.0f);
    for (size_t i = 0; i < scene.draws.size(); ++i)
        if (states[i].blend) distance[i] = glm::length(worldCenter(scene, scene.draws[i]) - viewer);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
        const bool blendA = states[a].blend, blendB = states[b].blend;
        if (blendA != blendB) return blendB;
        if (blendA) return distance[a] > distance[b];
        const Primitive& pa = scene.primitives[scene.draws[a].primitive];
        const Primitive& pb = scene.primitives[scene.draws[b].primitive];
        if (pa.material != pb.material) return pa.material < pb.material;
        if (states[a].index() != states[b].index()) return states[a].index() < states[b].index();
        return scene.draws[a].primitive < scene.draws[b].primitive;
    });
    return order;
}

std::vector<DrawState> drawStatesOfDraws(const Scene& scene, bool cullFaces) {
    std::vector<DrawState> states;
    states.reserve(scene.draws.size());
    for (const DrawItem& draw : scene.draws) {
        const Material& material = scene.materials[size_t(scene.primitives[draw.primitive].material)];
        DrawState state;
        if (material.doubleSided || !cullFaces) state.culling = FaceCulling::None;
        else state.culling = glm::determinant(glm::mat3(draw.world)) < 0.0f ? FaceCulling::BackMirrored : FaceCulling::Back;
        state.blend = material.alphaMode == Material::AlphaMode::Blend;
        states.push_back(state);
    }
    return states;
}

bool bindPipeline(rhi::CommandEncoder& encoder, const rhi::Ref<rhi::Pipeline>& pipeline, const rhi::Pipeline*& bound) {
    if (pipeline.get() == bound) return false;
    encoder.setPipeline(pipeline);
    bound = pipeline.get();
    return true;
}

}  // namespace facet::render
