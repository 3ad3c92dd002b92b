#include "facet/render/ShaderSystem.h"

#include <chrono>

#include "facet/render/Scene.h"
#include "facet/rhi/reflect/ReflectedLayout.h"
#include "facet/rhi/reflect/ReflectedProgram.h"
#include "facet/shaderlib/ShaderLibrary.h"

namespace facet::render {

using namespace rhi;
namespace fc = compiler;

ShaderSystem::ShaderSystem(Device& device)
    : m_device(device), m_target(device.backend() == Backend::Vulkan ? fc::Target::Spirv : fc::Target::GlslOpenGL) {
    fc::SessionDesc desc;
    desc.searchPaths = shaderlib::shaderLibrarySearchPaths();
    m_session = std::make_unique<fc::Session>(desc);
}

Result<fc::Module*> ShaderSystem::module(std::string_view name) { return m_session->loadModule(name); }

Result<fc::TypeRef> ShaderSystem::type(const fc::Module& scope, std::string_view expression) {
    return m_session->findType(scope, expression);
}

Result<Ref<BlockLayout>> ShaderSystem::blockLayout(const fc::layout::BlockBindingLayout& block) {
    auto desc = reflect::toBlockLayoutDesc(block);
    if (!desc.ok()) return desc.error();
    return m_device.createBlockLayout(desc.value());
}

Result<CompiledPipeline> ShaderSystem::compile(const std::vector<fc::EntryPointRef>& entries,
                                               const std::vector<fc::SpecializationArg>& args,
                                               const std::string& label, DrawStateSet states) {
    if (states == 0) return makeError(label + ": no draw state asked for");
    auto start = std::chrono::steady_clock::now();
    fc::ProgramRequest request;
    request.entryPoints = entries;
    request.args = args;
    request.target = m_target;
    auto compiled = m_session->compileProgram(request);
    if (!compiled.ok()) return makeError(label + ": " + compiled.message());
    const fc::CompiledProgram& program = *compiled.value();

    CompiledPipeline out;
    out.program = &program;
    auto reflected = reflect::createProgram(m_device, program, label);
    if (!reflected.ok()) return reflected.error();
    out.blockLayouts = reflected.value().blockLayouts;

    GraphicsPipelineDesc pipeline;
    pipeline.program = reflected.value().program;
    pipeline.label = label;
    // The scene's one interleaved vertex buffer; each field feeds the vertex input of its semantic
    // (shaderlib/scene/frame.slang's VertexInput), at the location the compiler gave that input.
    pipeline.vertexBuffers = {VertexBufferLayoutDesc{uint32_t(sizeof(Vertex)), false}};
    auto attributes = reflect::vertexAttributes(
        reflected.value(), {
                               {"POSITION", 0, VertexFormat::Float3, uint32_t(offsetof(Vertex, position))},
                               {"NORMAL", 0, VertexFormat::Float3, uint32_t(offsetof(Vertex, normal))},
                               {"TEXCOORD0", 0, VertexFormat::Float2, uint32_t(offsetof(Vertex, uv))},
                               {"TANGENT", 0, VertexFormat::Float4, uint32_t(offsetof(Vertex, tangent))},
                           });
    if (!attributes.ok()) return makeError(label + ": " + attributes.message());
    pipeline.attributes = std::move(attributes.value());
    pipeline.depth = {true, true, CompareOp::Less};
    pipeline.depthFormat = kDepthFormat;
    pipeline.colorFormats = {kColorFormat};
    // One pipeline per draw state the draws need; they share the program (same shaders, other fixed state).
    for (uint32_t i = 0; i < kDrawStateCount; ++i) {
        const DrawState state = DrawState::fromIndex(i);
        if (!(states & drawStateBit(state))) continue;
        pipeline.raster.cull = state.culling == FaceCulling::None ? CullMode::None : CullMode::Back;
        pipeline.raster.frontFace =
            state.culling == FaceCulling::BackMirrored ? FrontFace::Clockwise : FrontFace::CounterClockwise;
        pipeline.depth.writeEnable = !state.blend;  // blended draws test depth against the opaque ones only
        BlendDesc blend;
        blend.enable = state.blend;
        blend.srcColor = BlendFactor::SrcAlpha;
        blend.dstColor = BlendFactor::OneMinusSrcAlpha;
        blend.srcAlpha = BlendFactor::One;
        blend.dstAlpha = BlendFactor::OneMinusSrcAlpha;
        pipeline.blend = {blend};
        pipeline.label = label + (state.culling == FaceCulling::None ? " (no culling)"
                                  : state.culling == FaceCulling::BackMirrored ? " (mirrored)" : "") +
                         (state.blend ? " (blended)" : "");
        auto created = m_device.createGraphicsPipeline(pipeline);
        if (!created.ok()) return makeError(pipeline.label + ": " + created.message());
        out.pipelines[i] = created.value();
    }
    m_compileSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++m_pipelinesCompiled;
    return out;
}

Result<uint32_t> CompiledPipeline::blockIndex(std::string_view parameterName) const {
    if (program)
        for (size_t i = 0; i < program->bindings.blocks.size(); ++i)
            if (program->bindings.blocks[i].parameterName == parameterName) return uint32_t(i);
    return makeError("the program has no parameter block '" + std::string(parameterName) + "'");
}

}  // namespace facet::render
