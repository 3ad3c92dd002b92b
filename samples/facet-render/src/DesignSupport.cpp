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

std::vector<uint32_t> sortedDrawOrder(const Scene& scene) {
    std::vector<uint32_t> order(scene.draws.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
        const Primitive& pa = scene.primitives[scene.draws[a].primitive];
        const Primitive& pb = scene.primitives[scene.draws[b].primitive];
        if (pa.material != pb.material) return pa.material < pb.material;
        return scene.draws[a].primitive < scene.draws[b].primitive;
    });
    return order;
}

std::vector<FaceCulling> faceCullingOfDraws(const Scene& scene, bool cullFaces) {
    std::vector<FaceCulling> cullings;
    cullings.reserve(scene.draws.size());
    for (const DrawItem& draw : scene.draws) {
        const Material& material = scene.materials[size_t(scene.primitives[draw.primitive].material)];
        if (material.doubleSided || !cullFaces) cullings.push_back(FaceCulling::None);
        else cullings.push_back(glm::determinant(glm::mat3(draw.world)) < 0.0f ? FaceCulling::BackMirrored : FaceCulling::Back);
    }
    return cullings;
}

bool bindPipeline(rhi::CommandEncoder& encoder, const rhi::Ref<rhi::Pipeline>& pipeline, const rhi::Pipeline*& bound) {
    if (pipeline.get() == bound) return false;
    encoder.setPipeline(pipeline);
    bound = pipeline.get();
    return true;
}

}  // namespace facet::render
