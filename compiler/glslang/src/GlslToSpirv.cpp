#include "facet/glslang/GlslToSpirv.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <memory>

namespace facet::glsl {

namespace {

// glslang needs one process-wide initialisation; its builtin tables are built on first use (about 150 ms).
struct ProcessInit {
    ProcessInit() { glslang::InitializeProcess(); }
    ~ProcessInit() { glslang::FinalizeProcess(); }
};

EShLanguage toLanguage(Stage stage) {
    switch (stage) {
        case Stage::Vertex: return EShLangVertex;
        case Stage::Fragment: return EShLangFragment;
        case Stage::Compute: return EShLangCompute;
    }
    return EShLangVertex;
}

}  // namespace

Result<std::vector<uint32_t>> compileGlslToSpirv(Stage stage, std::string_view source,
                                                 const CompileOptions& options) {
    static ProcessInit init;
    EShLanguage language = toLanguage(stage);
    glslang::TShader shader(language);
    const char* text = source.data();
    const int length = int(source.size());
    const char* name = options.debugName.c_str();
    shader.setStringsWithLengthsAndNames(&text, &length, &name, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientVulkan, 100);
    // Subgroup (wave) operations are SPIR-V 1.3 (Vulkan 1.1); every other shader stays SPIR-V 1.0, so the
    // binaries of code that does not use them do not change.
    const bool subgroups = source.find("GL_KHR_shader_subgroup") != std::string_view::npos;
    shader.setEnvClient(glslang::EShClientVulkan, subgroups ? glslang::EShTargetVulkan_1_1 : glslang::EShTargetVulkan_1_0);
    shader.setEnvTarget(glslang::EShTargetSpv, subgroups ? glslang::EShTargetSpv_1_3 : glslang::EShTargetSpv_1_0);
    const EShMessages messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
    if (!shader.parse(GetDefaultResources(), 450, ECoreProfile, false, false, messages))
        return makeError("GLSL compile of '" + options.debugName + "' failed:\n" + shader.getInfoLog());
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages))
        return makeError("GLSL link of '" + options.debugName + "' failed:\n" + program.getInfoLog());
    std::vector<unsigned int> spirv;
    glslang::SpvOptions spvOptions;
    spvOptions.disableOptimizer = !options.optimize;
    spvOptions.optimizeSize = options.optimize;
    spvOptions.validate = false;
    glslang::GlslangToSpv(*program.getIntermediate(language), spirv, &spvOptions);
    return std::vector<uint32_t>(spirv.begin(), spirv.end());
}

}  // namespace facet::glsl
