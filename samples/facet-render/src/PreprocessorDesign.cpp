// The `preprocessor` design (paper section 2.2, listing 1): a variant is the text of
// shaderlib/designs/preprocessor.slang with `#define MATERIAL_TYPE` / `#define LIGHT_ENV_TYPE` lines pasted in
// front (shaderlib::preprocessorSource), compiled as a module of its own and kept in a cache keyed by the
// string of active defines. Its parameters are globals (the implicit block of loose parameters), so every draw
// fills and uploads the camera, its transform, its material and the whole light environment, found by name, as
// the original renderer did.
#include <chrono>
#include <unordered_map>

#include "DesignSupport.h"
#include "facet/render/LightEnvironment.h"
#include "facet/render/MaterialBinding.h"
#include "facet/shaderlib/ShaderLibrary.h"

namespace facet::render {

using namespace rhi;
using reflect::BlockCursor;
namespace fc = compiler;

namespace {

/// One compiled variant and the per-draw blocks made for it (global parameters: a block per draw).
struct PreprocessorVariant {
    CompiledPipeline pipeline;
    const fc::layout::BlockBindingLayout* globals = nullptr;
    std::vector<Ref<ParameterBlock>> pool;  // one per draw that uses the variant in a frame
    uint32_t taken = 0;                     // pool entries used so far this frame
};

class PreprocessorDesign final : public ShadingDesign {
public:
    explicit PreprocessorDesign(DesignContext& context) : m_context(context) {}
    DesignKind kind() const override { return DesignKind::Preprocessor; }
    uint32_t variantCount() const override { return uint32_t(m_variants.size()); }

    Status load() override {
        m_lights = composeLightEnvironment(m_context.scene);
        for (const Material& material : m_context.scene.materials)
            m_materialTypes.push_back(materialTypeExpression(material));

        // What each variant's draws need: how many blocks, which draw states.
        struct Uses {
            uint32_t draws = 0;
            DrawStateSet states = 0;
        };
        std::unordered_map<std::string, Uses> uses;
        for (uint32_t index : m_context.drawOrder) {
            Uses& u = uses[defineKey(index)];
            ++u.draws;
            u.states |= drawStateBit(m_context.drawStates[index]);
        }
        // Compile every variant the scene needs (first use) and give each a block per draw that uses it.
        for (uint32_t index : m_context.drawOrder) {
            auto variant = findOrCompile(index, uses.at(defineKey(index)).states);
            if (!variant.ok()) return variant.error();
        }
        for (auto& [key, u] : uses) {
            PreprocessorVariant& variant = m_variants.at(key);
            for (uint32_t i = 0; i < u.draws; ++i) {
                auto block = m_context.device.createParameterBlock(variant.pipeline.blockLayouts[0]);
                if (!block.ok()) return block.error();
                variant.pool.push_back(block.value());
            }
        }
        return {};
    }

    Status encodeFrame(CommandEncoder& encoder, const FrameView& view) override {
        m_counters = {};
        for (auto& entry : m_variants) entry.second.taken = 0;
        const Pipeline* bound = nullptr;
        uint32_t boundPrimitive = ~0u;
        for (uint32_t index : m_context.drawOrder) {
            const DrawItem& item = m_context.scene.draws[index];
            const Material& material = m_context.scene.materials[materialOf(index)];
            // The string-keyed lookup of the original renderer: the active defines make the key.
            PreprocessorVariant* variant = lookup(defineKey(index));
            if (!variant) return makeError("no variant for draw " + std::to_string(index));
            if (variant->taken >= variant->pool.size()) return makeError("preprocessor design: block pool exhausted");
            const Ref<ParameterBlock>& block = variant->pool[variant->taken++];

            // Global parameters: everything the shader reads, set by name for this draw.
            BlockCursor globals(*block, *variant->globals);
            FACET_TRY(setMatrix(globals["gCamera"]["viewProj"], view.viewProj));
            FACET_TRY(globals["gCamera"]["position"].setFloats(&view.cameraPosition.x, 3));
            FACET_TRY(globals["gCamera"]["exposure"].set(view.exposure));
            FACET_TRY(setMatrix(globals["gDraw"]["world"], item.world));
            FACET_TRY(setMatrix(globals["gDraw"]["normalMatrix"], item.normalMatrix));
            FACET_TRY(fillMaterial(globals["gMaterial"], material, m_context.gpu));
            FACET_TRY(fillLightEnvironment(globals["gLights"], m_lights, m_context.scene));
            FACET_TRY(block->commit());
            ++m_counters.blockCommits;

            const Ref<Pipeline>& pipeline = variant->pipeline.pipeline(m_context.drawStates[index]);
            if (!pipeline) return makeError("no pipeline for the draw state of draw " + std::to_string(index));
            if (bindPipeline(encoder, pipeline, bound)) ++m_counters.pipelineBinds;
            encoder.setBlock(0, block);
            ++m_counters.blockBinds;
            drawPrimitive(encoder, m_context.gpu, item.primitive, boundPrimitive);
            ++m_counters.draws;
        }
        return {};
    }

private:
    uint32_t materialOf(uint32_t drawIndex) const {
        const DrawItem& item = m_context.scene.draws[drawIndex];
        return uint32_t(m_context.scene.primitives[item.primitive].material);
    }

    /// The active defines of a draw, as the original renderer keyed its variants: each subsystem's part joined.
    std::string defineKey(uint32_t drawIndex) const {
        return "MATERIAL_TYPE=" + m_materialTypes[materialOf(drawIndex)] + ";LIGHT_ENV_TYPE=" + m_lights.typeExpression;
    }

    PreprocessorVariant* lookup(const std::string& key) {
        ++m_counters.variantLookups;
        auto found = m_variants.find(key);
        return found == m_variants.end() ? nullptr : &found->second;
    }

    double lookupNanoseconds(uint32_t repeats) override {
        const auto start = std::chrono::steady_clock::now();
        size_t found = 0;
        for (uint32_t r = 0; r < repeats; ++r)
            for (uint32_t index : m_context.drawOrder) found += m_variants.count(defineKey(index));
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const size_t lookups = size_t(repeats) * m_context.drawOrder.size();
        if (found != lookups) return -1;
        return lookups ? seconds * 1e9 / double(lookups) : 0;
    }

    Result<PreprocessorVariant*> findOrCompile(uint32_t drawIndex, DrawStateSet states) {
        const std::string defines = defineKey(drawIndex);
        auto found = m_variants.find(defines);
        if (found != m_variants.end()) return &found->second;
        ShaderSystem& shaders = m_context.shaders;
        auto source = shaderlib::preprocessorSource(m_materialTypes[materialOf(drawIndex)], m_lights.typeExpression,
                                                    m_lights.hasQuadLights);
        if (!source.ok()) return source.error();
        const std::string name = "preprocessor/variant" + std::to_string(m_variants.size()) + ".slang";
        auto module = shaders.session().loadModuleFromSource(name, source.value());
        if (!module.ok()) return makeError("variant " + defines + ": " + module.message());
        auto vertex = shaders.session().findEntryPoint(*module.value(), "preprocessorVertex");
        if (!vertex.ok()) return vertex.error();
        auto fragment = shaders.session().findEntryPoint(*module.value(), "preprocessorFragment");
        if (!fragment.ok()) return fragment.error();
        auto pipeline = shaders.compile({vertex.value(), fragment.value()}, {}, name, states);
        if (!pipeline.ok()) return pipeline.error();
        const fc::layout::ProgramBindingLayout& bindings = pipeline.value().program->bindings;
        if (bindings.blocks.size() != 1 || !bindings.blocks[0].loose)
            return makeError(name + ": expected the global parameters as the program's only block");
        PreprocessorVariant variant;
        variant.pipeline = pipeline.value();
        variant.globals = &bindings.blocks[0].layout;
        return &m_variants.emplace(defines, std::move(variant)).first->second;
    }

    DesignContext& m_context;
    LightEnvironment m_lights;
    std::vector<std::string> m_materialTypes;  // per scene material
    std::unordered_map<std::string, PreprocessorVariant> m_variants;
};

}  // namespace

std::unique_ptr<ShadingDesign> createPreprocessorDesign(DesignContext& context) {
    return std::make_unique<PreprocessorDesign>(context);
}

}  // namespace facet::render
