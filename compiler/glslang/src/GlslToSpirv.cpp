#include "facet/glslang/GlslToSpirv.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <memory>

#include "GlslangStage.h"

namespace facet::glsl {

namespace {

// glslang needs one process-wide initialisation; its builtin tables are built on first use (about 150 ms).
struct ProcessInit {
    ProcessInit() { glslang::InitializeProcess(); }
    ~ProcessInit() { glslang::FinalizeProcess(); }
};

}  // namespace

Result<std::vector<uint32_t>> compileGlslToSpirv(Stage stage, std::string_view source,
                                                 const CompileOptions& options) {
    static ProcessInit init;
    EShLanguage language = glslangLanguage(stage);
    glslang::TShader shader(language);
    const char* text = source.data();
    const int length = int(source.size());
    const char* name = options.debugName.c_str();
    shader.setStringsWithLengthsAndNames(&text, &length, &name, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientVulkan, 100);
    if (options.spirvMinorVersion < 0 || options.spirvMinorVersion > 6)
        return makeError("SPIR-V 1." + std::to_string(options.spirvMinorVersion) + " is not a SPIR-V version glslang writes");
    static const glslang::EShTargetLanguageVersion kSpirv[] = {
        glslang::EShTargetSpv_1_0, glslang::EShTargetSpv_1_1, glslang::EShTargetSpv_1_2, glslang::EShTargetSpv_1_3,
        glslang::EShTargetSpv_1_4, glslang::EShTargetSpv_1_5, glslang::EShTargetSpv_1_6};
    // SPIR-V 1.4 and later are only allowed for Vulkan 1.2 clients, 1.6 for Vulkan 1.3.
    // Subgroup (wave) operations need SPIR-V 1.3 (Vulkan 1.1) at least: a shader using them is raised to it.
    const bool subgroups = source.find("GL_KHR_shader_subgroup") != std::string_view::npos;
    const int minor = subgroups && options.spirvMinorVersion < 3 ? 3 : options.spirvMinorVersion;
    const glslang::EShTargetClientVersion client = minor >= 6   ? glslang::EShTargetVulkan_1_3
                                                   : minor >= 4 ? glslang::EShTargetVulkan_1_2
                                                   : minor >= 3 ? glslang::EShTargetVulkan_1_1
                                                                : glslang::EShTargetVulkan_1_0;
    shader.setEnvClient(glslang::EShClientVulkan, client);
    shader.setEnvTarget(glslang::EShTargetSpv, kSpirv[minor]);
    if (options.debugInfo) shader.setDebugInfo(true);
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
    spvOptions.generateDebugInfo = options.debugInfo;
    glslang::GlslangToSpv(*program.getIntermediate(language), spirv, &spvOptions);
    return std::vector<uint32_t>(spirv.begin(), spirv.end());
}

}  // namespace facet::glsl
