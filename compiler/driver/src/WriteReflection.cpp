#include "WriteReflection.h"

#include <filesystem>
#include <fstream>

#include "facet/compiler/ReflectionJson.h"
#include "facet/compiler/Session.h"

namespace facet::compiler::driver {

namespace {

compiler::Target apiTarget(const std::optional<driver::Target>& target) {
    if (!target) return compiler::Target::Spirv;
    switch (*target) {
        case driver::Target::GlslVulkan: return compiler::Target::GlslVulkan;
        case driver::Target::GlslGl: return compiler::Target::GlslOpenGL;
        default: return compiler::Target::Spirv;
    }
}

Result<Stage> stageNamed(const std::string& name) {
    if (name == "vertex") return Stage::Vertex;
    if (name == "fragment" || name == "pixel") return Stage::Fragment;
    if (name == "compute") return Stage::Compute;
    return makeError("unknown stage '" + name + "' (vertex, fragment or compute)");
}

}  // namespace

Status writeReflectionJson(const Options& options) {
    if (options.entryPoints.empty()) return makeError("-reflection-json needs at least one -entry");
    SessionDesc desc;
    desc.searchPaths = options.includePaths;
    desc.defines = options.defines;
    Session session(desc);
    auto module = session.loadModuleFromFile(options.inputFile);
    if (!module.ok()) return module.error();
    ProgramRequest request;
    request.target = apiTarget(options.target);
    for (const EntryPointRequest& e : options.entryPoints) {
        Result<EntryPointRef> entry = makeError("");
        if (e.stage.empty()) {
            entry = session.findEntryPoint(*module.value(), e.name);
        } else {
            auto stage = stageNamed(e.stage);
            if (!stage.ok()) return stage.error();
            entry = session.findEntryPoint(*module.value(), e.name, stage.value());
        }
        if (!entry.ok()) return entry.error();
        request.entryPoints.push_back(entry.value());
    }
    for (const std::string& arg : options.specializationArguments) {
        const bool isInteger = !arg.empty() && arg.find_first_not_of("0123456789") == std::string::npos;
        if (isInteger) {
            request.args.push_back(SpecializationArg::ofValue(std::stoll(arg)));
            continue;
        }
        auto type = session.findType(*module.value(), arg);
        if (!type.ok()) return type.error();
        request.args.push_back(SpecializationArg::ofType(type.value()));
    }
    auto program = session.compileProgram(request);
    if (!program.ok()) return program.error();
    std::ofstream out(options.reflectionJsonFile, std::ios::binary);
    out << reflectionJson(*program.value(), std::filesystem::path(options.inputFile).filename().string());
    if (!out) return makeError("cannot write " + options.reflectionJsonFile);
    return Status::success();
}

}  // namespace facet::compiler::driver
