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
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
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
