// facetc as a client of the Session: load the inputs, find the entry points and the specialization arguments,
// compile them as one program, then write its kernels, reflection JSON and dependency file.
#include "Facetc.h"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "FrontEnd.h"
#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/ReflectionJson.h"
#include "facet/compiler/Session.h"
#include "facet/glslang/GlslToSpirv.h"

namespace facet::compiler::driver {

namespace fs = std::filesystem;

namespace {

/// A usage error: it names the tool, as a compiler driver's own errors do.
std::string toolError(const std::string& message) { return "facetc: error: " + message + "\n"; }

/// Session results carry formatted diagnostics; a message without a newline at the end gets one.
std::string asLines(std::string text) {
    if (!text.empty() && text.back() != '\n') text += '\n';
    return text;
}

SessionDesc sessionDescOf(const Options& options) {
    SessionDesc desc;
    desc.searchPaths = options.includePaths;
    desc.defines = options.defines;
    desc.warnings.allAsErrors = options.warningsAsErrors;
    desc.warnings.asErrors = options.warningsAsErrorsCodes;
    desc.warnings.disabled = options.disabledWarnings;
    if (options.matrixLayout == MatrixLayoutOption::RowMajor) desc.defaultMatrixLayout = MatrixLayout::RowMajor;
    if (options.matrixLayout == MatrixLayoutOption::ColumnMajor) desc.defaultMatrixLayout = MatrixLayout::ColumnMajor;
    return desc;
}

compiler::Target sessionTarget(const Options& options) {
    if (!options.target) return compiler::Target::Spirv;  // reflection and -dump-ir without -target: Vulkan
    switch (*options.target) {
        case Target::GlslVulkan: return compiler::Target::GlslVulkan;
        case Target::GlslGl: return compiler::Target::GlslOpenGL;
        case Target::Spirv:
        case Target::SpirvAsm: return compiler::Target::Spirv;
    }
    return compiler::Target::Spirv;
}

/// -entry NAME [-stage S] looked up in the inputs in order; without any -entry, every function with a
/// [shader("...")] (or [numthreads]) attribute of every input, as slangc does.
Result<std::vector<EntryPointRef>> entryPointsOf(Session& session, const Options& options,
                                                 const std::vector<Module*>& modules) {
    std::vector<EntryPointRef> entries;
    if (options.entryPoints.empty()) {
        for (const Module* module : modules)
            for (const EntryPointRef& entry : session.entryPoints(*module)) entries.push_back(entry);
        if (entries.empty())
            return makeError(modules[0]->path() + ": error " + diagCodeName(DiagCode::NoSuchEntryPoint) +
                             ": no function has a [shader(\"...\")] attribute: name the entry point with -entry and "
                             "-stage");
        return entries;
    }
    for (const EntryPointRequest& request : options.entryPoints) {
        Result<EntryPointRef> found = makeError("");
        for (const Module* module : modules) {
            if (request.stage.empty()) {
                found = session.findEntryPoint(*module, request.name);
            } else {
                Stage stage = Stage::Compute;
                if (!parseShaderStage(request.stage, stage)) return makeError("unknown stage '" + request.stage + "'");
                found = session.findEntryPoint(*module, request.name, stage);
            }
            if (found.ok()) break;
        }
        if (!found.ok()) return found.error();
        entries.push_back(found.value());
    }
    return entries;
}

bool isInteger(const std::string& text) {
    size_t digits = (!text.empty() && text[0] == '-') ? 1 : 0;
    return text.size() > digits && text.find_first_not_of("0123456789", digits) == std::string::npos;
}

/// Each -specialize argument: an integer is a generic value, anything else a type in the main module's scope.
Result<std::vector<SpecializationArg>> specializationArgsOf(Session& session, const Options& options,
                                                            const Module& module) {
    std::vector<SpecializationArg> args;
    for (const std::string& text : options.specializationArguments) {
        if (isInteger(text)) {
            errno = 0;
            long long value = std::strtoll(text.c_str(), nullptr, 10);
            if (errno == ERANGE) return makeError(toolError("-specialize " + text + ": the value does not fit in 64 bits"));
            args.push_back(SpecializationArg::ofValue(value));
            continue;
        }
        auto type = session.findType(module, text);
        if (!type.ok()) return type.error();
        args.push_back(SpecializationArg::ofType(type.value()));
    }
    return args;
}

/// The output path of kernel `index`: its entry's -o, else the program's -o (with the entry's name before
/// the extension when the program has several kernels: out.vsMain.spv), else none.
std::string outputPathOf(const Options& options, size_t index, const std::string& entry, size_t count) {
    if (index < options.entryPoints.size() && !options.entryPoints[index].outputFile.empty())
        return options.entryPoints[index].outputFile;
    if (options.outputFile.empty()) return {};
    if (count == 1) return options.outputFile;
    fs::path p(options.outputFile);
    return (p.parent_path() / (p.stem().string() + "." + entry + p.extension().string())).string();
}

Status writeFile(const std::string& path, const void* data, size_t size) {
    std::ofstream out(path, std::ios::binary);
    out.write(static_cast<const char*>(data), std::streamsize(size));
    if (!out) return makeError(toolError("cannot write '" + path + "'"));
    return Status::success();
}

/// A make rule: the outputs depend on every file the compile read. Spaces in paths are escaped as make wants.
std::string depfileRule(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs) {
    auto escaped = [](const std::string& path) {
        std::string out;
        for (char c : path) {
            if (c == ' ' || c == '#') out += '\\';
            if (c == '$') out += '$';
            out += c;
        }
        return out;
    };
    std::string rule;
    for (const std::string& o : outputs) rule += (rule.empty() ? "" : " ") + escaped(o);
    rule += ":";
    for (const std::string& i : inputs) rule += " \\\n  " + escaped(i);
    return rule + "\n";
}

}  // namespace

FacetcResult runFacetc(const Options& options) {
    FacetcResult result;
    for (const std::string& warning : options.warnings) result.diagnostics += "facetc: warning: " + warning + "\n";
    if (options.emit == EmitKind::Tokens || options.emit == EmitKind::Preprocessed || options.emit == EmitKind::Ast) {
        FrontEndResult front = runFrontEnd(options);
        result.output = std::move(front.output);
        result.diagnostics += front.diagnostics;
        result.exitCode = front.succeeded ? 0 : 1;
        return result;
    }
    auto fail = [&](const std::string& text) {
        result.diagnostics += asLines(text);
        result.exitCode = 1;
        return result;
    };

    Session session(sessionDescOf(options));
    std::vector<Module*> modules;
    for (const std::string& input : options.inputFiles) {
        auto module = session.loadModuleFromFile(input);
        if (!module.ok()) return fail(module.message());
        modules.push_back(module.value());
    }
    result.diagnostics += session.takeWarnings();

    if (options.emit == EmitKind::Ir && options.entryPoints.empty()) {
        auto ir = session.loweredIrText();
        if (!ir.ok()) return fail(ir.message());
        result.output = std::move(ir.value());
        result.diagnostics += session.takeWarnings();
        return result;
    }
    const bool compiles = options.target || options.emit == EmitKind::Ir || options.noCodegen ||
                          !options.reflectionJsonFile.empty() || !options.depfile.empty();
    if (!compiles) return result;  // a check of the inputs, as `facetc FILE` always was

    auto entries = entryPointsOf(session, options, modules);
    if (!entries.ok()) return fail(entries.message());
    auto args = specializationArgsOf(session, options, *modules[0]);
    if (!args.ok()) return fail(args.message());
    ProgramRequest request;
    request.entryPoints = std::move(entries.value());
    request.args = std::move(args.value());
    // -dump-ir prints the specialized IR, which no target changes: without -target it stops at GLSL instead of
    // also running glslang and spirv-val on code nobody asked for.
    request.target = options.emit == EmitKind::Ir && !options.target ? compiler::Target::GlslVulkan : sessionTarget(options);
    request.code.generateCode = !options.noCodegen && (options.target || options.emit == EmitKind::Ir);
    request.code.validateSpirv = options.validateSpirv;
    request.code.optimizationLevel = options.optimizationLevel;
    request.code.debugInfo = options.debugInfo;
    request.code.lineDirectives = options.lineDirectives;
    request.code.spirvMinorVersion = options.spirvMinorVersion;
    request.code.keepIr = options.emit == EmitKind::Ir;
    if (request.code.generateCode && options.target == Target::Spirv && options.emit != EmitKind::Ir)
        for (size_t i = 0; i < request.entryPoints.size(); ++i)
            if (outputPathOf(options, i, request.entryPoints[i].name, request.entryPoints.size()).empty())
                return fail(toolError("-target spirv writes binary SPIR-V: give -o FILE for entry point '" +
                                      request.entryPoints[i].name + "' (or use -target spirv-asm)"));
    auto compiled = session.compileProgram(request);
    if (!compiled.ok()) return fail(compiled.message());
    const CompiledProgram& program = *compiled.value();
    result.diagnostics += session.takeWarnings();

    std::vector<std::string> written;
    const size_t count = program.kernels.size();
    for (size_t i = 0; i < count; ++i) {
        const Kernel& kernel = program.kernels[i];
        if (options.emit == EmitKind::Ir) {
            result.output += "// kernel " + kernel.entryName + "\n" + kernel.ir;
            continue;
        }
        std::string text = kernel.code;
        if (options.target == Target::SpirvAsm) {
            auto disassembly = glsl::disassembleSpirv(kernel.spirv);
            if (!disassembly.ok()) return fail(toolError(disassembly.message()));
            text = std::move(disassembly.value());
        }
        const std::string path = outputPathOf(options, i, kernel.entryName, count);
        if (path.empty()) {
            result.output += (count > 1 ? "// entry " + kernel.entryName + "\n" : std::string()) + text;
            continue;
        }
        Status saved = options.target == Target::Spirv
                           ? writeFile(path, kernel.spirv.data(), kernel.spirv.size() * sizeof(uint32_t))
                           : writeFile(path, text.data(), text.size());
        if (!saved.ok()) return fail(saved.message());
        written.push_back(path);
    }
    if (!options.reflectionJsonFile.empty()) {
        std::string json = reflectionJson(program, fs::path(options.inputFiles[0]).filename().string());
        Status saved = writeFile(options.reflectionJsonFile, json.data(), json.size());
        if (!saved.ok()) return fail(saved.message());
        written.push_back(options.reflectionJsonFile);
    }
    if (!options.depfile.empty()) {
        if (written.empty())
            return fail(toolError("-depfile needs an output to name as the rule's target (-o or -reflection-json)"));
        std::string rule = depfileRule(written, session.sourceFiles());
        Status saved = writeFile(options.depfile, rule.data(), rule.size());
        if (!saved.ok()) return fail(saved.message());
    }
    return result;
}

}  // namespace facet::compiler::driver
