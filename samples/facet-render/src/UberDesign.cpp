// The `uber` design, as the paper's original renderer worked (section 6.1): one shader
// (shaderlib/designs/uber.slang) for every material and light, with a tagged-union light array and a dynamic
// loop over tagged material layers, and one monolithic block per draw holding every parameter (camera,
// transform, material, all lights, textures), filled by name and uploaded for every draw of every frame.
#include <cmath>

#include "DesignSupport.h"
#include "facet/shaderlib/ShaderLibrary.h"

namespace facet::render {

using namespace rhi;
using reflect::BlockCursor;
namespace fc = compiler;

namespace {

using shaderlib::kMaxUberLayers;
using shaderlib::kMaxUberLights;
using shaderlib::kUberLayerGgxSpecular;
using shaderlib::kUberLayerLambertian;
using shaderlib::kUberLayerMetallicRoughness;

struct Layer {
    int32_t tag;
    glm::vec3 color;
    float roughness = 1.0f;
    float metallic = 0.0f;
};

/// A material as uber layers and flags: the same BxDFs the library's material types produce.
struct UberMaterial {
    std::vector<Layer> layers;
    int32_t flags = 0;
};

UberMaterial uberMaterialOf(const Material& m) {
    const glm::vec3 base(m.baseColorFactor);
    UberMaterial u;
    switch (m.kind) {
        case MaterialKind::Standard:
            u.layers.push_back({kUberLayerMetallicRoughness, base, m.roughnessFactor, m.metallicFactor});
            u.flags = int32_t(m.features());
            break;
        case MaterialKind::Lambertian:
            u.layers.push_back({kUberLayerLambertian, base});
            break;
        case MaterialKind::TexturedLambertian:
            u.layers.push_back({kUberLayerLambertian, base});
            u.flags = int32_t(kFeatureBaseColorTexture);
            break;
        case MaterialKind::Glossy:
            u.layers.push_back({kUberLayerLambertian, base * (1.0f - m.metallicFactor)});
            u.layers.push_back(
                {kUberLayerGgxSpecular, glm::mix(glm::vec3(0.04f), base, m.metallicFactor), m.roughnessFactor});
            break;
    }
    return u;
}


class UberDesign final : public ShadingDesign {
public:
    explicit UberDesign(DesignContext& context) : m_context(context) {}
    DesignKind kind() const override { return DesignKind::Uber; }
    uint32_t variantCount() const override { return m_pipeline.program ? 1 : 0; }
    double lookupNanoseconds(uint32_t) override { return -1; }  // one shader: nothing to look up

    Status load() override {
        const Scene& scene = m_context.scene;
        if (scene.lights.size() > kMaxUberLights)
            return makeError("the uber shader holds at most " + std::to_string(kMaxUberLights) + " lights; the scene has " +
                             std::to_string(scene.lights.size()));
        ShaderSystem& shaders = m_context.shaders;
        auto module = shaders.module("uber");
        if (!module.ok()) return module.error();
        auto vertex = shaders.session().findEntryPoint(*module.value(), "uberVertex");
        if (!vertex.ok()) return vertex.error();
        auto fragment = shaders.session().findEntryPoint(*module.value(), "uberFragment");
        if (!fragment.ok()) return fragment.error();
        auto pipeline = shaders.compile({vertex.value(), fragment.value()}, {}, "uber",
                                        drawStatesOf(m_context, [](uint32_t) { return true; }));
        if (!pipeline.ok()) return pipeline.error();
        m_pipeline = pipeline.value();
        if (m_pipeline.program->bindings.blocks.size() != 1)
            return makeError("uber: expected one block (gParams)");
        m_layout = &m_pipeline.program->bindings.blocks[0].layout;
        for (const Material& material : scene.materials) {
            m_materials.push_back(uberMaterialOf(material));
            if (m_materials.back().layers.size() > kMaxUberLayers) return makeError("uber: too many layers");
        }
        // One block per draw: a frame fills all of them, and none may be rewritten while the GPU reads it.
        for (size_t i = 0; i < scene.draws.size(); ++i) {
            auto block = m_context.device.createParameterBlock(m_pipeline.blockLayouts[0]);
            if (!block.ok()) return block.error();
            m_pool.push_back(block.value());
        }
        return {};
    }

    Status encodeFrame(CommandEncoder& encoder, const FrameView& view) override {
        m_counters = {};
        const Scene& scene = m_context.scene;
        const Pipeline* bound = nullptr;
        uint32_t boundPrimitive = ~0u, poolIndex = 0;
        for (uint32_t index : m_context.drawOrder) {
            const DrawItem& item = scene.draws[index];
            // One shader, but the fixed-function state follows the draw (culling, blending).
            const Ref<Pipeline>& pipeline = m_pipeline.pipeline(m_context.drawStates[index]);
            if (!pipeline) return makeError("no pipeline for the draw state of draw " + std::to_string(index));
            if (bindPipeline(encoder, pipeline, bound)) ++m_counters.pipelineBinds;
            const uint32_t materialIndex = uint32_t(scene.primitives[item.primitive].material);
            const Ref<ParameterBlock>& block = m_pool[poolIndex++];
            BlockCursor params(*block, *m_layout);
            FACET_TRY(fillFrame(params, view, item));
            FACET_TRY(fillMaterial(params, scene.materials[materialIndex], m_materials[materialIndex]));
            FACET_TRY(fillLights(params));
            FACET_TRY(block->commit());
            ++m_counters.blockCommits;
            encoder.setBlock(0, block);
            ++m_counters.blockBinds;
            drawPrimitive(encoder, m_context.gpu, item.primitive, boundPrimitive);
            ++m_counters.draws;
        }
        return {};
    }

private:
    Status fillFrame(const BlockCursor& params, const FrameView& view, const DrawItem& item) {
        BlockCursor camera = params["camera"];
        FACET_TRY(setMatrix(camera["viewProj"], view.viewProj));
        FACET_TRY(setVec3(camera["position"], view.cameraPosition));
        FACET_TRY(camera["exposure"].set(view.exposure));
        FACET_TRY(setMatrix(params["transform"]["world"], item.world));
        return setMatrix(params["transform"]["normalMatrix"], item.normalMatrix);
    }

    Status fillMaterial(const BlockCursor& params, const Material& m, const UberMaterial& u) {
        BlockCursor material = params["material"];
        FACET_TRY(material["layerCount"].set(int32_t(u.layers.size())));
        FACET_TRY(material["flags"].set(u.flags));
        FACET_TRY(material["normalScale"].set(m.normalScale));
        FACET_TRY(material["occlusionStrength"].set(m.occlusionStrength));
        FACET_TRY(setVec3(material["emissiveFactor"], m.emissiveFactor));
        FACET_TRY(material["baseAlpha"].set(m.baseColorFactor.a));
        FACET_TRY(material["alphaCutoff"].set(m.alphaCutoff));
        FACET_TRY(setVec3(material["uvTransform0"], m.uvTransform[0]));
        FACET_TRY(setVec3(material["uvTransform1"], m.uvTransform[1]));
        for (uint32_t k = 0; k < u.layers.size(); ++k) {
            BlockCursor layer = material["layers"][k];
            FACET_TRY(layer["tag"].set(u.layers[k].tag));
            FACET_TRY(setVec3(layer["color"], u.layers[k].color));
            FACET_TRY(layer["roughness"].set(u.layers[k].roughness));
            FACET_TRY(layer["metallic"].set(u.layers[k].metallic));
        }
        const GpuScene& gpu = m_context.gpu;
        FACET_TRY(params["baseColorTexture"].setTexture(gpu.texture(m.baseColorTexture, DefaultTexture::White)));
        FACET_TRY(params["metallicRoughnessTexture"].setTexture(
            gpu.texture(m.kind == MaterialKind::Standard ? m.metallicRoughnessTexture : -1, DefaultTexture::White)));
        FACET_TRY(params["normalTexture"].setTexture(
            gpu.texture(m.kind == MaterialKind::Standard ? m.normalTexture : -1, DefaultTexture::FlatNormal)));
        FACET_TRY(params["occlusionTexture"].setTexture(
            gpu.texture(m.kind == MaterialKind::Standard ? m.occlusionTexture : -1, DefaultTexture::White)));
        FACET_TRY(params["emissiveTexture"].setTexture(
            gpu.texture(m.kind == MaterialKind::Standard ? m.emissiveTexture : -1, DefaultTexture::White)));
        return params["materialSampler"].setSampler(gpu.sampler(m.sampler));
    }

    Status fillLights(const BlockCursor& params) {
        const std::vector<Light>& lights = m_context.scene.lights;
        FACET_TRY(params["lightCount"].set(int32_t(lights.size())));
        for (uint32_t j = 0; j < lights.size(); ++j) {
            const Light& light = lights[j];
            BlockCursor u = params["lights"][j];
            int32_t tag = shaderlib::kUberLightDirectional;
            switch (light.type) {
                case Light::Type::Directional: tag = shaderlib::kUberLightDirectional; break;
                case Light::Type::Point: tag = shaderlib::kUberLightPoint; break;
                case Light::Type::Spot: tag = shaderlib::kUberLightSpot; break;
                case Light::Type::Ambient: tag = shaderlib::kUberLightAmbient; break;
                case Light::Type::Quad: tag = shaderlib::kUberLightQuad; break;
            }
            FACET_TRY(u["tag"].set(tag));
            FACET_TRY(setVec3(u["position"], light.position));
            FACET_TRY(setVec3(u["direction"], light.direction));
            // An ambient term is one color, as the blocks design's AmbientLight holds it.
            const bool ambient = light.type == Light::Type::Ambient;
            FACET_TRY(u["intensity"].set(ambient ? 1.0f : light.intensity));
            FACET_TRY(setVec3(u["color"], ambient ? light.color * light.intensity : light.color));
            FACET_TRY(u["range"].set(light.range));
            FACET_TRY(u["innerConeCos"].set(float(std::cos(light.innerConeAngle))));
            FACET_TRY(u["outerConeCos"].set(float(std::cos(light.outerConeAngle))));
            for (uint32_t c = 0; c < 4; ++c) FACET_TRY(setVec3(u["corners"][c], light.corners[c]));
        }
        return {};
    }

    DesignContext& m_context;
    CompiledPipeline m_pipeline;
    const fc::layout::BlockBindingLayout* m_layout = nullptr;
    std::vector<UberMaterial> m_materials;
    std::vector<Ref<ParameterBlock>> m_pool;
};

}  // namespace

std::unique_ptr<ShadingDesign> createUberDesign(DesignContext& context) {
    return std::make_unique<UberDesign>(context);
}

}  // namespace facet::render
