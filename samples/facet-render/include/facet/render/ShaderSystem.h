#pragma once
// The renderer's link to the compiler: one compiler Session over the shader library for the device's target,
// and the step from a compiled program (kernels + reflected bindings) to an RHI pipeline through the bridge
// (reflect::createProgram), its vertex attributes placed where reflection says the vertex entry reads them. Every design compiles through it, so compile times compare.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "facet/compiler/Session.h"
#include "facet/rhi/Device.h"

namespace facet::render {

/// Which faces a draw culls. glTF: a single-sided material culls back faces, front faces being
/// counter-clockwise, or clockwise where the draw's world matrix mirrors (negative determinant); a double-sided
/// material culls nothing.
enum class FaceCulling : uint8_t { Back, BackMirrored, None };

/// The fixed-function state of a draw that the pipeline holds: its face culling, and whether it blends (glTF
/// alphaMode BLEND: source-alpha-over blending, depth test without depth writes).
struct DrawState {
    FaceCulling culling = FaceCulling::Back;
    bool blend = false;
    uint32_t index() const { return uint32_t(culling) + (blend ? 3u : 0u); }
    static DrawState fromIndex(uint32_t i) { return {FaceCulling(i % 3), i >= 3}; }
};
inline constexpr size_t kDrawStateCount = 6;
/// A set of DrawStates, one bit per index().
using DrawStateSet = uint8_t;
inline DrawStateSet drawStateBit(DrawState s) { return DrawStateSet(1u << s.index()); }

/// A program's pipelines, one per draw state its draws need, and the block layouts the program was made with
/// (block i = Vulkan set i / GL range i).
struct CompiledPipeline {
    std::array<rhi::Ref<rhi::Pipeline>, kDrawStateCount> pipelines;  // null for a state nobody asked for
    std::vector<rhi::Ref<rhi::BlockLayout>> blockLayouts;
    const compiler::CompiledProgram* program = nullptr;  // owned by the session
    const rhi::Ref<rhi::Pipeline>& pipeline(DrawState state) const { return pipelines[state.index()]; }
    /// The block index (what CommandEncoder::setBlock takes) of the block of shader parameter `parameterName`
    /// ("gCamera", "material"), from the program's reflection; an error when the program has no such block.
    Result<uint32_t> blockIndex(std::string_view parameterName) const;
};

class ShaderSystem {
public:
    /// A session whose search paths are the shader library's folders.
    explicit ShaderSystem(rhi::Device& device);

    compiler::Session& session() { return *m_session; }
    rhi::Device& device() { return m_device; }
    /// Spirv on Vulkan, GlslOpenGL on GL.
    compiler::Target target() const { return m_target; }

    /// Loads a shader-library module by name (cached by the session).
    Result<compiler::Module*> module(std::string_view name);
    /// Finds a (possibly generic-applied) type expression in the scope of a module.
    Result<compiler::TypeRef> type(const compiler::Module& scope, std::string_view expression);

    /// Compiles vertex + fragment entries with their generic arguments and makes a pipeline for each draw
    /// state in `states` (at least one).
    Result<CompiledPipeline> compile(const std::vector<compiler::EntryPointRef>& entries,
                                     const std::vector<compiler::SpecializationArg>& args, const std::string& label,
                                     DrawStateSet states);
    /// The RHI layout of a reflected block (deduplicated by the device).
    Result<rhi::Ref<rhi::BlockLayout>> blockLayout(const compiler::layout::BlockBindingLayout& block);

    /// Time spent in compile() (front end excluded: modules load once), and how many pipelines it made.
    double compileSeconds() const { return m_compileSeconds; }
    uint32_t pipelinesCompiled() const { return m_pipelinesCompiled; }

private:
    rhi::Device& m_device;
    compiler::Target m_target;
    std::unique_ptr<compiler::Session> m_session;
    double m_compileSeconds = 0;
    uint32_t m_pipelinesCompiled = 0;
};

/// The render targets' formats every pipeline is made for.
inline constexpr rhi::Format kColorFormat = rhi::Format::RGBA8Unorm;
inline constexpr rhi::Format kDepthFormat = rhi::Format::Depth32Float;

}  // namespace facet::render
