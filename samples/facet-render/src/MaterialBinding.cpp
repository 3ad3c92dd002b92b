#include "facet/render/MaterialBinding.h"

#include "DesignSupport.h"
#include "facet/shaderlib/ShaderLibrary.h"

namespace facet::render {

using rhi::reflect::BlockCursor;

std::string materialTypeExpression(const Material& material) {
    switch (material.kind) {
        case MaterialKind::Standard: return shaderlib::standardMaterialType(material.features());
        case MaterialKind::Lambertian: return "LambertianMaterial";
        case MaterialKind::TexturedLambertian: return "TexturedLambertian";
        case MaterialKind::Glossy: return "GlossyMaterial";
    }
    return "?";
}

Status fillMaterial(const BlockCursor& c, const Material& m, const GpuScene& gpu) {
    const glm::vec3 base(m.baseColorFactor);
    switch (m.kind) {
        case MaterialKind::Standard:
            FACET_TRY(c["baseColorFactor"].setFloats(&m.baseColorFactor.x, 4));
            FACET_TRY(c["metallicFactor"].set(m.metallicFactor));
            FACET_TRY(c["roughnessFactor"].set(m.roughnessFactor));
            FACET_TRY(setVec3(c["emissiveFactor"], m.emissiveFactor));
            FACET_TRY(c["normalScale"].set(m.normalScale));
            FACET_TRY(c["occlusionStrength"].set(m.occlusionStrength));
            FACET_TRY(c["alphaCutoff"].set(m.alphaCutoff));
            FACET_TRY(setVec3(c["uvTransform0"], m.uvTransform[0]));
            FACET_TRY(setVec3(c["uvTransform1"], m.uvTransform[1]));
            FACET_TRY(c["baseColorTexture"].setTexture(gpu.texture(m.baseColorTexture, DefaultTexture::White)));
            FACET_TRY(c["metallicRoughnessTexture"].setTexture(
                gpu.texture(m.metallicRoughnessTexture, DefaultTexture::White)));
            FACET_TRY(c["normalTexture"].setTexture(gpu.texture(m.normalTexture, DefaultTexture::FlatNormal)));
            FACET_TRY(c["occlusionTexture"].setTexture(gpu.texture(m.occlusionTexture, DefaultTexture::White)));
            FACET_TRY(c["emissiveTexture"].setTexture(gpu.texture(m.emissiveTexture, DefaultTexture::White)));
            return c["materialSampler"].setSampler(gpu.sampler(m.sampler));
        case MaterialKind::Lambertian:
            return setVec3(c["albedo"], base);
        case MaterialKind::TexturedLambertian:
            FACET_TRY(c["albedoMap"].setTexture(gpu.texture(m.baseColorTexture, DefaultTexture::White)));
            FACET_TRY(c["albedoSampler"].setSampler(gpu.sampler(m.sampler)));
            return setVec3(c["tint"], base);
        case MaterialKind::Glossy: {
            const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), base, m.metallicFactor);
            FACET_TRY(setVec3(c["diffuse"], base * (1.0f - m.metallicFactor)));
            FACET_TRY(setVec3(c["f0"], f0));
            return c["roughness"].set(m.roughnessFactor);
        }
    }
    return makeError("material '" + m.name + "': unknown kind");
}

}  // namespace facet::render
