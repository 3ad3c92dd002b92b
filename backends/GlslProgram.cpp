#include "facet/backends/GlslProgram.h"

#include "facet/glslang/GlslToSpirv.h"

namespace facet::rhi {

static const char* kPrelude = R"(
#ifdef FACET_VK
#define BIND(s, vk, gl) set = s, binding = vk
#define TEX2D(t, s) sampler2D(t, s)
#define TEXCUBE(t, s) samplerCube(t, s)
#define VERTEX_ID gl_VertexIndex
#define INSTANCE_ID gl_InstanceIndex
#else
#define BIND(s, vk, gl) binding = gl
#define TEX2D(t, s) t##_##s
#define TEXCUBE(t, s) t##_##s
#define VERTEX_ID gl_VertexID
#define INSTANCE_ID gl_InstanceID
#endif
#line 2
)";

std::string prepareGlsl(Backend backend, const std::string& source) {
    size_t lineEnd = source.find('\n');
    std::string versionLine = source.substr(0, lineEnd);
    std::string rest = lineEnd == std::string::npos ? std::string() : source.substr(lineEnd + 1);
    return versionLine + "\n" + (backend == Backend::Vulkan ? "#define FACET_VK 1" : "#define FACET_GL 1") +
           kPrelude + rest;
}

Result<Ref<ShaderProgram>> createGlslProgram(Device& device, const std::vector<GlslStage>& stages,
                                             std::vector<Ref<BlockLayout>> blocks, const std::string& label) {
    ProgramDesc desc;
    desc.label = label;
    desc.blocks = std::move(blocks);
    for (const GlslStage& source : stages) {
        ShaderStageDesc stage;
        stage.stage = source.stage;
        std::string text = prepareGlsl(device.backend(), source.source);
        if (device.backend() == Backend::Vulkan) {
            glsl::CompileOptions options;
            options.debugName = label + "." + std::string(shaderStageName(source.stage));
            Result<std::vector<uint32_t>> spirv = glsl::compileGlslToSpirv(source.stage, text, options);
            if (!spirv.ok()) return spirv.error();
            // Every SPIR-V module handed to a driver passes spirv-val first.
            FACET_TRY(glsl::validateSpirv(spirv.value()));
            stage.spirv = std::move(spirv.value());
        } else {
            stage.glsl = std::move(text);
        }
        desc.stages.push_back(std::move(stage));
    }
    return device.createProgram(desc);
}

}  // namespace facet::rhi
