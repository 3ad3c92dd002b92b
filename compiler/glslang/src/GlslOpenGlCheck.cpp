// The OpenGL-client compile: glslang in GL mode, parse and link only (a GL driver compiles the text itself).
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <memory>

#include "GlslangStage.h"
#include "facet/glslang/GlslToSpirv.h"

namespace facet::glsl {

namespace {

struct ProcessInit {
    ProcessInit() { glslang::InitializeProcess(); }
    ~ProcessInit() { glslang::FinalizeProcess(); }
};

}  // namespace

Status checkOpenGlGlsl(Stage stage, std::string_view source, const CompileOptions& options) {
    static ProcessInit init;
    const EShLanguage language = glslangLanguage(stage);
    glslang::TShader shader(language);
    const char* text = source.data();
    const int length = int(source.size());
    const char* name = options.debugName.c_str();
    shader.setStringsWithLengthsAndNames(&text, &length, &name, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientOpenGL, 450);
    shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
    const EShMessages messages = EShMsgDefault;
    if (!shader.parse(GetDefaultResources(), 450, ECoreProfile, false, false, messages))
        return makeError("OpenGL GLSL compile of '" + options.debugName + "' failed:\n" + shader.getInfoLog());
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages))
        return makeError("OpenGL GLSL link of '" + options.debugName + "' failed:\n" + program.getInfoLog());
    return {};
}

Status checkOpenGlProgram(const std::vector<std::pair<Stage, std::string>>& stages, const std::string& name) {
    static ProcessInit init;
    std::vector<std::unique_ptr<glslang::TShader>> shaders;
    glslang::TProgram program;
    for (const auto& [stage, source] : stages) {
        const EShLanguage language = glslangLanguage(stage);
        auto shader = std::make_unique<glslang::TShader>(language);
        const char* text = source.c_str();
        shader->setStrings(&text, 1);
        shader->setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientOpenGL, 450);
        shader->setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
        if (!shader->parse(GetDefaultResources(), 450, ECoreProfile, false, false, EShMsgDefault))
            return makeError("OpenGL GLSL compile of a stage of '" + name + "' failed:\n" + shader->getInfoLog());
        program.addShader(shader.get());
        shaders.push_back(std::move(shader));
    }
    if (!program.link(EShMsgDefault))
        return makeError("OpenGL link of '" + name + "' failed:\n" + std::string(program.getInfoLog()));
    return {};
}

}  // namespace facet::glsl
