// Helpers of the shader library tests (see the header).
#include "ShaderlibTestUtil.h"

#include <sstream>

#include "facet/glslang/GlslToSpirv.h"

namespace facet::shaderlib::testing {

fc::SessionDesc librarySessionDesc() {
    fc::SessionDesc desc;
    desc.searchPaths = shaderLibrarySearchPaths();
    return desc;
}

const fc::Kernel* kernelOf(const fc::CompiledProgram& program, fc::Stage stage) {
    for (const fc::Kernel& k : program.kernels)
        if (k.stage == stage) return &k;
    return nullptr;
}

Result<const fc::CompiledProgram*> compileAndCheck(fc::Session& session, const fc::Module& module,
                                                   const std::string& vertex, const std::string& fragment,
                                                   const std::vector<std::string>& typeArgs, fc::Target target) {
    std::string variant = fragment + "<";
    for (size_t i = 0; i < typeArgs.size(); ++i) variant += (i ? ", " : "") + typeArgs[i];
    variant += "> for " + std::string(fc::targetName(target));
    auto vs = session.findEntryPoint(module, vertex);
    if (!vs.ok()) return makeError(variant + ": " + vs.message());
    auto fs = session.findEntryPoint(module, fragment);
    if (!fs.ok()) return makeError(variant + ": " + fs.message());
    fc::ProgramRequest request;
    request.entryPoints = {vs.value(), fs.value()};
    for (const std::string& arg : typeArgs) {
        auto type = session.findType(module, arg);
        if (!type.ok()) return makeError(variant + ": " + type.message());
        request.args.push_back(fc::SpecializationArg::ofType(type.value()));
    }
    request.target = target;
    auto program = session.compileProgram(request);
    if (!program.ok()) return makeError(variant + ": " + program.message());
    if (target == fc::Target::Spirv) {
        for (const fc::Kernel& k : program.value()->kernels) {
            if (k.spirv.empty()) return makeError(variant + ": no SPIR-V for " + k.entryName);
            Status valid = glsl::validateSpirv(k.spirv);
            if (!valid.ok()) return makeError(variant + ": spirv-val: " + valid.message());
        }
    } else if (target == fc::Target::GlslOpenGL) {
        std::vector<std::pair<glsl::Stage, std::string>> stages;
        for (const fc::Kernel& k : program.value()->kernels) stages.push_back({k.stage, k.code});
        Status linked = glsl::checkOpenGlProgram(stages, variant);
        if (!linked.ok()) return makeError(variant + ": GL link: " + linked.message());
    }
    return program.value();
}

Result<const fc::CompiledProgram*> compileForwardVariant(fc::Session& session, const fc::Module& forward,
                                                         const fc::Module& scope, const std::string& material,
                                                         const std::string& lights, fc::Target target) {
    const std::string variant = "forwardFragment<" + material + ", " + lights + ">";
    auto vs = session.findEntryPoint(forward, "forwardVertex");
    if (!vs.ok()) return makeError(variant + ": " + vs.message());
    auto fs = session.findEntryPoint(forward, "forwardFragment");
    if (!fs.ok()) return makeError(variant + ": " + fs.message());
    auto m = session.findType(scope, material);
    if (!m.ok()) return makeError(variant + ": " + m.message());
    auto l = session.findType(scope, lights);
    if (!l.ok()) return makeError(variant + ": " + l.message());
    fc::ProgramRequest request;
    request.entryPoints = {vs.value(), fs.value()};
    request.args = {fc::SpecializationArg::ofType(m.value()), fc::SpecializationArg::ofType(l.value())};
    request.target = target;
    auto program = session.compileProgram(request);
    if (!program.ok()) return makeError(variant + ": " + program.message());
    return program.value();
}

std::vector<std::string> textureCallsMentioning(const std::string& code, const std::string& name) {
    std::vector<std::string> lines;
    std::istringstream in(code);
    for (std::string line; std::getline(in, line);)
        if (line.find("texture(") != std::string::npos && line.find(name) != std::string::npos) lines.push_back(line);
    return lines;
}

}  // namespace facet::shaderlib::testing
