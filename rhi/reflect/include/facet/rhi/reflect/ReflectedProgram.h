#pragma once
// The bridge from the compiler to the RHI (docs/rhi.md "From a compiled program to the RHI"): one call turns a
// compiler::CompiledProgram into the RHI program that runs it, with the block layout of each of its blocks, so no
// host writes a ProgramDesc by hand. It checks that the program fits the device (SPIR-V for Vulkan, GLSL for
// OpenGL), takes every stage from the kernel's own stage, and keeps what a host needs after the compile: the
// compute thread-group size and the vertex inputs, from which vertexAttributes() builds a pipeline's attributes.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "facet/common/Result.h"
#include "facet/compiler/Session.h"
#include "facet/rhi/Device.h"

namespace facet::rhi::reflect {

/// A compiled program as RHI objects. Owns nothing of the compiler: it may outlive the session.
struct ReflectedProgram {
    Ref<ShaderProgram> program;
    /// Block i of the compiled program's bindings (Vulkan set i, GL ranges in this order): the layout to make its
    /// ParameterBlock from. The same objects as program->blockLayout(i).
    std::vector<Ref<BlockLayout>> blockLayouts;
    bool compute = false;
    /// A compute program's [numthreads] size; {1, 1, 1} for a graphics program.
    std::array<uint32_t, 3> threadGroupSize = {1, 1, 1};
    /// A graphics program's vertex inputs as the compiler numbered them (empty for compute).
    std::vector<compiler::layout::VertexInput> vertexInputs;
};

/// Creates the RHI program of `compiled` on `device` and the block layouts of its blocks. Errors (never a crash)
/// for a program without kernels, a program compiled for another API than the device's (Target::Spirv is for
/// Vulkan, Target::GlslOpenGL for OpenGL, Target::GlslVulkan for neither), a kernel without code, a block the RHI
/// cannot express, and whatever the device refuses. `label` names the program in messages (default: its entries).
Result<ReflectedProgram> createProgram(Device& device, const compiler::CompiledProgram& compiled,
                                       std::string label = {});

/// Where the host keeps one vertex input in its vertex buffers.
struct HostVertexAttribute {
    /// The shader input it feeds: its semantic ("POSITION", "TEXCOORD0"; compared ignoring case, as HLSL and
    /// Slang compare semantics), or for an input without a semantic its name.
    std::string semantic;
    uint32_t bufferIndex = 0;
    VertexFormat format = VertexFormat::Float3;
    uint32_t offset = 0;
};

/// The pipeline attributes for `program`'s vertex inputs: each reflected input at its location, read from the
/// host attribute that names it. An error names an input the host does not provide, or one whose format does not
/// hold the input's type (a float3 input needs Float3; a float4 one Float4 or UByte4Norm; a uint2 one Uint2).
/// Host attributes no input names are left out (a variant may read fewer inputs).
Result<std::vector<VertexAttributeDesc>> vertexAttributes(const ReflectedProgram& program,
                                                          const std::vector<HostVertexAttribute>& host);

}  // namespace facet::rhi::reflect
