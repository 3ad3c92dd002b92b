// The `blocks` design (paper sections 6.1-6.3): the generic forward pass forwardFragment<M : IMaterial,
// L : ILightEnv> with one ParameterBlock per material, one for the light environment (its type composed from the
// scene's lights), one per camera and one per draw transform, all built and committed at load. Per draw the
// design looks the variant up by the small integer IDs of the bound blocks' types and binds handles; nothing is
// filled or uploaded per draw (per frame only when the view moved), and no string is touched.
#include <chrono>
#include <cstring>

#include "DesignSupport.h"
#include "facet/render/LightEnvironment.h"
#include "facet/render/MaterialBinding.h"
#include "facet/rhi/reflect/TypeIds.h"
#include "facet/rhi/reflect/VariantCache.h"

namespace facet::render {

using namespace rhi;
using reflect::BlockCursor;
using reflect::TypeId;
namespace fc = compiler;

namespace {

/// A block built from a reflected type, with the layout its cursor needs.
struct TypedBlock {
    fc::TypeRef type;
    TypeId id = reflect::TypeIdRegistry::kInvalid;
    const fc::layout::BlockBindingLayout* layout = nullptr;
    Ref<ParameterBlock> block;
};

/// Where a forward pass takes its material and light environment. Both programs take the two types as their
/// specialization arguments in that order: forward.slang as forwardFragment<M, L>'s generic parameters,
/// forward_interfaces.slang as its interface-typed globals gMaterial and gLightEnv (global arguments come
/// first, and the entry points have none).
struct ForwardProgram {
    DesignKind kind;
    const char* module;
    const char* materialBlock;
    const char* lightsBlock;
};
constexpr ForwardProgram kGenericEntry{DesignKind::Blocks, "forward", "material", "lights"};
constexpr ForwardProgram kInterfaceGlobals{DesignKind::Interfaces, "forward_interfaces", "gMaterial", "gLightEnv"};

class BlocksDesign final : public ShadingDesign {
public:
    BlocksDesign(DesignContext& context, const ForwardProgram& program) : m_context(context), m_program(program) {}
    DesignKind kind() const override { return m_program.kind; }
    uint32_t variantCount() const override { return uint32_t(m_variants.size()); }

    Status load() override {
        ShaderSystem& shaders = m_context.shaders;
        const Scene& scene = m_context.scene;
        m_lights = composeLightEnvironment(scene);
        // forward names every library type; quad_light is data driven: only when the scene has quad lights.
        std::vector<std::string> imports = {m_program.module};
        if (m_lights.hasQuadLights) imports.push_back("quad_light");
        auto scope = makeScopeModule(shaders, std::string(designName(m_program.kind)), imports);
        if (!scope.ok()) return scope.error();
        auto forward = shaders.module(m_program.module);
        if (!forward.ok()) return forward.error();
        auto vertex = shaders.session().findEntryPoint(*forward.value(), "forwardVertex");
        if (!vertex.ok()) return vertex.error();
        auto fragment = shaders.session().findEntryPoint(*forward.value(), "forwardFragment");
        if (!fragment.ok()) return fragment.error();
        m_entries = {vertex.value(), fragment.value()};

        // One block per camera, filled once; the frame binds the active one.
        FACET_TRY(makeBlock(*scope.value(), "Camera", m_camera));
        for (const FrameView& view : m_context.cameraViews) {
            auto block = m_cameraBlocks.empty() ? Result<Ref<ParameterBlock>>(m_camera.block)
                                                : m_context.device.createParameterBlock(m_camera.block->layout());
            if (!block.ok()) return block.error();
            m_cameraBlocks.push_back(block.value());
            m_cameraViews.push_back(view);
            FACET_TRY(writeCamera(*block.value(), view));
        }
        FACET_TRY(makeBlock(*scope.value(), m_lights.typeExpression, m_lightBlock));
        FACET_TRY(fillLightEnvironment(BlockCursor(*m_lightBlock.block, *m_lightBlock.layout), m_lights, scene));
        FACET_TRY(m_lightBlock.block->commit());

        // One block per material, of the material's own (specialized) type.
        m_materials.resize(scene.materials.size());
        for (size_t i = 0; i < scene.materials.size(); ++i) {
            const Material& material = scene.materials[i];
            FACET_TRY(makeBlock(*scope.value(), materialTypeExpression(material), m_materials[i]));
            Status filled =
                fillMaterial(BlockCursor(*m_materials[i].block, *m_materials[i].layout), material, m_context.gpu);
            if (!filled.ok()) return makeError("material '" + material.name + "': " + filled.message());
            FACET_TRY(m_materials[i].block->commit());
        }

        // One transform block per draw, filled once: a static scene uploads nothing per frame.
        TypedBlock transformType;
        FACET_TRY(makeBlock(*scope.value(), "DrawTransform", transformType));
        m_draws.resize(scene.draws.size());
        for (size_t i = 0; i < scene.draws.size(); ++i) {
            const DrawItem& item = scene.draws[i];
            auto block = m_context.device.createParameterBlock(transformType.block->layout());
            if (!block.ok()) return block.error();
            BlockCursor cursor(*block.value(), *transformType.layout);
            FACET_TRY(setMatrix(cursor["world"], item.world));
            FACET_TRY(setMatrix(cursor["normalMatrix"], item.normalMatrix));
            FACET_TRY(block.value()->commit());
            const Primitive& primitive = scene.primitives[item.primitive];
            DrawRecord& record = m_draws[i];
            record.transform = block.value();
            record.material = uint32_t(primitive.material);
            record.primitive = item.primitive;
            record.key = reflect::VariantKey{m_materials[record.material].id, m_lightBlock.id};
        }

        // Variants: compiled on first use, which for a static scene is this walk over its draws; each with a
        // pipeline for every draw state of the draws that share its key.
        for (uint32_t index : m_context.drawOrder) {
            const DrawRecord& record = m_draws[index];
            auto variant = m_variants.findOrCreate(record.key, [&]() -> Result<CompiledPipeline> {
                const TypedBlock& material = m_materials[record.material];
                const DrawStateSet states =
                    drawStatesOf(m_context, [&](uint32_t other) { return m_draws[other].key == record.key; });
                auto compiled = shaders.compile(m_entries,
                                                {fc::SpecializationArg::ofType(material.type),
                                                 fc::SpecializationArg::ofType(m_lightBlock.type)},
                                                "forward<" + m_typeIds.nameOf(material.id) + ", " +
                                                    m_typeIds.nameOf(m_lightBlock.id) + ">",
                                                states);
                if (!compiled.ok()) return compiled.error();
                FACET_TRY(takeBlockIndices(compiled.value()));
                return compiled;
            });
            if (!variant.ok()) return variant.error();
        }
        return {};
    }

    Status encodeFrame(CommandEncoder& encoder, const FrameView& view) override {
        m_counters = {};
        const uint32_t active = m_context.activeCamera;
        if (active >= m_cameraBlocks.size()) return makeError("no camera block " + std::to_string(active));
        const Ref<ParameterBlock>& camera = m_cameraBlocks[active];
        if (std::memcmp(&m_cameraViews[active], &view, sizeof view) != 0) {  // the view moved: upload it
            FACET_TRY(writeCamera(*camera, view));
            m_cameraViews[active] = view;
            ++m_counters.blockCommits;
        }

        const Pipeline* bound = nullptr;
        uint32_t boundMaterial = ~0u, boundPrimitive = ~0u;
        for (uint32_t index : m_context.drawOrder) {
            const DrawRecord& draw = m_draws[index];
            const CompiledPipeline* variant = lookup(draw.key);
            if (!variant) return makeError("no variant for draw " + std::to_string(index));
            const Ref<Pipeline>& pipeline = variant->pipeline(m_context.drawStates[index]);
            if (!pipeline) return makeError("no pipeline for the draw state of draw " + std::to_string(index));
            if (bindPipeline(encoder, pipeline, bound)) {
                encoder.setBlock(m_blockIndex.camera, camera);
                encoder.setBlock(m_blockIndex.lights, m_lightBlock.block);
                boundMaterial = ~0u;
                ++m_counters.pipelineBinds;
                m_counters.blockBinds += 2;
            }
            if (draw.material != boundMaterial) {
                encoder.setBlock(m_blockIndex.material, m_materials[draw.material].block);
                boundMaterial = draw.material;
                ++m_counters.blockBinds;
            }
            encoder.setBlock(m_blockIndex.transform, draw.transform);
            ++m_counters.blockBinds;
            drawPrimitive(encoder, m_context.gpu, draw.primitive, boundPrimitive);
            ++m_counters.draws;
        }
        return {};
    }

private:
    struct DrawRecord {
        Ref<ParameterBlock> transform;
        uint32_t material = 0;
        uint32_t primitive = 0;
        reflect::VariantKey key;
    };

    /// Where forward.slang's blocks sit, from the program's reflection: the same in every variant (the blocks
    /// are the same parameters in the same order), which this checks for each variant as it is compiled.
    struct BlockIndices {
        uint32_t camera = 0, transform = 0, material = 0, lights = 0;
        bool operator==(const BlockIndices&) const = default;
    };

    Status takeBlockIndices(const CompiledPipeline& variant) {
        BlockIndices indices;
        const std::pair<const char*, uint32_t*> parameters[] = {{"gCamera", &indices.camera},
                                                                {"gDraw", &indices.transform},
                                                                                {m_program.materialBlock, &indices.material},
                                                                {m_program.lightsBlock, &indices.lights}};
        for (const auto& [name, index] : parameters) {
            auto found = variant.blockIndex(name);
            if (!found.ok()) return found.error();
            *index = found.value();
        }
        if (m_variants.size() > 0 && !(indices == m_blockIndex))
            return makeError("a variant of the forward pass places its blocks differently from the others");
        m_blockIndex = indices;
        return {};
    }

    const CompiledPipeline* lookup(const reflect::VariantKey& key) {
        ++m_counters.variantLookups;
        return m_variants.find(key);
    }

    double lookupNanoseconds(uint32_t repeats) override {
        const auto start = std::chrono::steady_clock::now();
        size_t found = 0;
        for (uint32_t r = 0; r < repeats; ++r)
            for (uint32_t index : m_context.drawOrder) found += m_variants.find(m_draws[index].key) != nullptr;
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const size_t lookups = size_t(repeats) * m_context.drawOrder.size();
        if (found != lookups) return -1;  // every draw has its variant after load
        return lookups ? seconds * 1e9 / double(lookups) : 0;
    }

    Status writeCamera(ParameterBlock& block, const FrameView& view) {
        BlockCursor camera(block, *m_camera.layout);
        FACET_TRY(setMatrix(camera["viewProj"], view.viewProj));
        FACET_TRY(camera["position"].setFloats(&view.cameraPosition.x, 3));
        FACET_TRY(camera["exposure"].set(view.exposure));
        return block.commit();
    }

    Status makeBlock(const fc::Module& scope, const std::string& expression, TypedBlock& out) {
        auto type = m_context.shaders.type(scope, expression);
        if (!type.ok()) return makeError("type '" + expression + "': " + type.message());
        auto layout = m_context.shaders.session().parameterBlockLayout(type.value());
        if (!layout.ok()) return makeError("type '" + expression + "': " + layout.message());
        auto rhiLayout = m_context.shaders.blockLayout(*layout.value());
        if (!rhiLayout.ok()) return rhiLayout.error();
        auto block = m_context.device.createParameterBlock(rhiLayout.value());
        if (!block.ok()) return block.error();
        out.type = type.value();
        out.id = m_typeIds.idOf(type.value());
        out.layout = layout.value();
        out.block = block.value();
        return {};
    }

    DesignContext& m_context;
    const ForwardProgram& m_program;
    LightEnvironment m_lights;
    std::vector<fc::EntryPointRef> m_entries;
    reflect::TypeIdRegistry m_typeIds;
    reflect::VariantCache<CompiledPipeline> m_variants;
    BlockIndices m_blockIndex;  // set with the first variant
    TypedBlock m_camera;                            // the Camera type's layout (and the first camera's block)
    std::vector<Ref<ParameterBlock>> m_cameraBlocks;  // one per camera of the context
    std::vector<FrameView> m_cameraViews;             // what each camera block holds
    TypedBlock m_lightBlock;
    std::vector<TypedBlock> m_materials;
    std::vector<DrawRecord> m_draws;
};

}  // namespace

std::unique_ptr<ShadingDesign> createBlocksDesign(DesignContext& context) {
    return std::make_unique<BlocksDesign>(context, kGenericEntry);
}

std::unique_ptr<ShadingDesign> createInterfacesDesign(DesignContext& context) {
    return std::make_unique<BlocksDesign>(context, kInterfaceGlobals);
}

}  // namespace facet::render
