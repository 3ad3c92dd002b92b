// createProgram: a CompiledProgram's kernels and blocks as one RHI program (ReflectedProgram.h).
#include "facet/rhi/reflect/ReflectedProgram.h"

#include "facet/rhi/reflect/ReflectedLayout.h"

namespace facet::rhi::reflect {

namespace fc = compiler;

namespace {

std::string defaultLabel(const fc::CompiledProgram& compiled) {
    std::string label;
    for (const fc::Kernel& kernel : compiled.kernels) label += (label.empty() ? "" : "+") + kernel.entryName;
    return label.empty() ? "program" : label;
}

/// The target a device of `backend` runs, and why another one does not fit.
Status checkTarget(Backend backend, fc::Target target) {
    const fc::Target wanted = backend == Backend::Vulkan ? fc::Target::Spirv : fc::Target::GlslOpenGL;
    if (target == wanted) return {};
    return makeError(std::string("the program was compiled for target ") + fc::targetName(target) + ", but a " +
                     std::string(backendName(backend)) + " device runs " + fc::targetName(wanted) +
                     " (compile the request with that target)");
}

Result<ShaderStageDesc> stageOf(Backend backend, const fc::Kernel& kernel) {
    ShaderStageDesc stage;
    stage.stage = kernel.stage;
    stage.entryPoint = "main";  // the emitted GLSL's entry, whatever the source called it
    const std::string what = std::string(shaderStageName(kernel.stage)) + " kernel '" + kernel.entryName + "'";
    if (backend == Backend::Vulkan) {
        if (kernel.spirv.empty()) return makeError(what + " has no SPIR-V code");
        stage.spirv = kernel.spirv;
    } else {
        if (kernel.code.empty()) return makeError(what + " has no GLSL code");
        stage.glsl = kernel.code;
    }
    return stage;
}

}  // namespace

Result<ReflectedProgram> createProgram(Device& device, const fc::CompiledProgram& compiled, std::string label) {
    if (label.empty()) label = defaultLabel(compiled);
    const std::string what = "createProgram '" + label + "': ";
    if (compiled.kernels.empty()) return makeError(what + "the compiled program has no kernel");
    if (Status target = checkTarget(device.backend(), compiled.target); !target.ok())
        return makeError(what + target.error().message);

    ReflectedProgram out;
    ProgramDesc desc;
    desc.label = label;
    for (const fc::Kernel& kernel : compiled.kernels) {
        Result<ShaderStageDesc> stage = stageOf(device.backend(), kernel);
        if (!stage.ok()) return makeError(what + stage.error().message);
        desc.stages.push_back(std::move(stage.value()));
        if (kernel.stage == ShaderStage::Compute) {
            out.compute = true;
            out.threadGroupSize = kernel.numThreads;
        }
        if (kernel.stage == ShaderStage::Vertex) out.vertexInputs = kernel.vertexInputs;
    }
    for (const fc::layout::ProgramBlock& block : compiled.bindings.blocks) {
        Result<BlockLayoutDesc> layoutDesc = toBlockLayoutDesc(block.layout);
        if (!layoutDesc.ok())
            return makeError(what + "block '" + block.parameterName + "': " + layoutDesc.error().message);
        Result<Ref<BlockLayout>> layout = device.createBlockLayout(layoutDesc.value());
        if (!layout.ok()) return makeError(what + "block '" + block.parameterName + "': " + layout.error().message);
        desc.blocks.push_back(layout.value());
    }
    // The device checks the composition (one stage of each kind, a compute stage alone, a vertex stage in a
    // graphics program) and the block count against its limits; its message already names the program.
    Result<Ref<ShaderProgram>> program = device.createProgram(desc);
    if (!program.ok()) return program.error();
    out.program = program.value();
    out.blockLayouts = std::move(desc.blocks);
    return out;
}

}  // namespace facet::rhi::reflect
