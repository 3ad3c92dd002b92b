#include "facet/render/ShaderSystem.h"

#include <chrono>

#include "facet/render/Scene.h"
#include "facet/rhi/reflect/ReflectedLayout.h"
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
    ProgramDesc programDesc;
    programDesc.label = label;
    for (const fc::layout::ProgramBlock& block : program.bindings.blocks) {
        auto layout = blockLayout(block.layout);
        if (!layout.ok()) return makeError(label + ": block '" + block.parameterName + "': " + layout.message());
        programDesc.blocks.push_back(layout.value());
    }
    out.blockLayouts = programDesc.blocks;
    for (const fc::Kernel& kernel : program.kernels) {
        ShaderStageDesc stage;
        stage.stage = kernel.stage == fc::Stage::Vertex ? ShaderStage::Vertex : ShaderStage::Fragment;
        if (m_target == fc::Target::Spirv)
            stage.spirv = kernel.spirv;
        else
            stage.glsl = kernel.code;
        programDesc.stages.push_back(std::move(stage));
    }
    auto shaderProgram = m_device.createProgram(programDesc);
    if (!shaderProgram.ok()) return makeError(label + ": " + shaderProgram.message());

    GraphicsPipelineDesc pipeline;
    pipeline.program = shaderProgram.value();
    pipeline.label = label;
    pipeline.vertexBuffers = {VertexBufferLayoutDesc{uint32_t(sizeof(Vertex)), false}};
    pipeline.attributes = {
        {0, 0, VertexFormat::Float3, uint32_t(offsetof(Vertex, position))},
        {1, 0, VertexFormat::Float3, uint32_t(offsetof(Vertex, normal))},
        {2, 0, VertexFormat::Float2, uint32_t(offsetof(Vertex, uv))},
        {3, 0, VertexFormat::Float4, uint32_t(offsetof(Vertex, tangent))},
    };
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

}  // namespace facet::render
