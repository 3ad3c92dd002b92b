// Session::compileProgram: entry points + generic arguments -> specialized IR per entry -> the program's binding
// layout (globals of the entry's module and its imports, then the entries' uniform parameters) -> GLSL of the
// requested flavour -> SPIR-V through glslang for Target::Spirv. Results are cached by the request.
#include <algorithm>
#include <chrono>

#include "facet/compiler/ir/IrPrinter.h"
#include "facet/compiler/ir/IrValidator.h"

#include "DefaultMatrixLayout.h"
#include "SessionImpl.h"
#include "SpecializationParams.h"
#include "facet/compiler/ast/Decl.h"
#include "facet/compiler/layout/TypeLayout.h"
#include "facet/compiler/layout/VertexInputs.h"
#include "facet/compiler/passes/Specialize.h"
#include "facet/compiler/targets/GlslEmitter.h"
#include "facet/compiler/targets/TextureSamplerUses.h"
#include "facet/glslang/GlslToSpirv.h"

namespace facet::compiler {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string codeOptionsKey(const CodeOptions& o) {
    return std::to_string(o.generateCode) + std::to_string(o.validateSpirv) + std::to_string(o.optimizationLevel) +
           std::to_string(o.debugInfo) + std::to_string(o.lineDirectives) + std::to_string(o.spirvMinorVersion) +
           std::to_string(o.keepIr);
}

std::vector<ast::GenericArg> genericArgsOf(const std::vector<SpecializationArg>& args, size_t count) {
    std::vector<ast::GenericArg> out;
    for (size_t i = 0; i < count && i < args.size(); ++i) {
        ast::GenericArg g;
        if (args[i].isValue) g.value = ast::IntVal::constant(args[i].value);
        else g.type = args[i].type.type;
        out.push_back(g);
    }
    return out;
}

}  // namespace

const layout::TextureSamplerUses& Session::Impl::textureSamplerUses() {
    // Lowering first: lowering again (new modules loaded) forgets the uses of the module set before.
    auto module = loweredIr();
    if (!uses) {
        uses = std::make_unique<layout::TextureSamplerUses>();
        if (module.ok()) *uses = targets::collectTextureSamplerUses(*module.value());
    }
    return *uses;
}

Result<Kernel> Session::Impl::compileKernel(const ProgramRequest& request, const EntryPointRef& entry,
                                           const std::vector<ast::GenericArg>& args, const CompiledProgram& program,
                                           const ast::Substitution& globals) {
    const ir::Module& generic = *lowered;
    auto fn = generic.functionOf.find(entry.decl);
    if (fn == generic.functionOf.end() || fn->second == nullptr)
        return makeError("entry point '" + entry.name + "' was not lowered to IR");
    const ir::Function& entryFunction = *fn->second;
    Kernel kernel;
    kernel.entryName = entry.name;
    kernel.stage = entry.stage;
    if (entry.stage == Stage::Vertex) kernel.vertexInputs = layout::vertexInputs(*entry.decl, *checker, args);
    for (int i = 0; i < 3; ++i) kernel.numThreads[i] = entryFunction.numThreads[i];
    auto phase = Clock::now();
    auto specialized = specializeEntryPoint(generic, entryFunction, args, *checker, diagnostics, globals);
    if (!specialized.ok()) return failure(specialized.message());
    ir::Function* specializedEntry = specialized.value()->findFunction(entryFunction.name);
    if (!specializedEntry) return makeError("entry point '" + entry.name + "' is missing after specialization");
    // The stage is the request's: a function without [shader] may be an entry of any stage. Set on the
    // kernel's own copy, so the session's generic IR stays as lowered.
    specializedEntry->stage = entry.stage;
    if (request.code.keepIr) {
        ir::ValidateOptions check;
        check.requireSpecialized = true;
        for (const std::string& problem : ir::validateModule(*specialized.value(), check))
            diagnostics.report(DiagCode::InternalError, entry.decl->span, "invalid IR after specialization: " + problem);
        if (diagnostics.hasErrors()) return failure("invalid IR after specialization");
        kernel.ir = ir::printModule(*specialized.value());
    }
    kernel.specializeSeconds = secondsSince(phase);

    phase = Clock::now();
    targets::GlslEmitOptions emitOptions;
    if (request.code.debugInfo && request.code.lineDirectives)
        emitOptions.lineOf = [this](SourceLoc at) {
            PresumedLoc where = sources.presume(at);
            targets::GlslSourceLine line;
            if (!where.file) return line;
            line.file = where.file->path;
            std::replace(line.file.begin(), line.file.end(), '"', '_');
            std::replace(line.file.begin(), line.file.end(), '\\', '/');
            line.line = where.line;
            return line;
        };
    const targets::GlslFlavor flavor =
        request.target == Target::GlslOpenGL ? targets::GlslFlavor::OpenGL : targets::GlslFlavor::Vulkan;
    auto code = targets::emitGlsl(*specialized.value(), *specializedEntry, program.bindings, flavor, diagnostics,
                                  emitOptions);
    if (!code.ok()) return failure(code.message());
    kernel.emitSeconds = secondsSince(phase);
    kernel.code = std::move(code.value());
    if (request.target != Target::Spirv) return kernel;

    glsl::CompileOptions options;
    options.debugName = entry.name;
    options.spirvMinorVersion = request.code.spirvMinorVersion;
    options.debugInfo = request.code.debugInfo;
    phase = Clock::now();
    auto spirv = glsl::compileGlslToSpirv(entry.stage, kernel.code, options);
    if (!spirv.ok()) return internalError(entry, "glslang rejected the GLSL emitted for it", spirv.message());
    auto optimized = glsl::optimizeSpirv(spirv.value(), request.code.optimizationLevel);
    if (!optimized.ok()) return internalError(entry, "the SPIR-V optimizer failed on it", optimized.message());
    kernel.glslangSeconds = secondsSince(phase);
    if (request.code.validateSpirv) {
        Status valid = glsl::validateSpirv(optimized.value());
        if (!valid.ok()) return internalError(entry, "the SPIR-V made from it does not pass spirv-val", valid.message());
    }
    kernel.spirv = std::move(optimized.value());
    return kernel;
}

Error Session::Impl::internalError(const EntryPointRef& entry, const std::string& what, const std::string& detail) {
    diagnostics.report(DiagCode::InternalError, SourceSpan{entry.decl->name.loc, uint32_t(entry.decl->name.text().size())},
                       "internal compiler error in entry point '" + entry.name + "': " + what +
                           " (please report this with the source):\n" + detail);
    return failure(what);
}

/// The request by content: entry points by module path, name and stage, arguments by type (Impl::typeKey) or
/// value, the target and the code options; and the sources lowering takes, so a program compiled before more
/// modules were loaded is compiled again against them.
std::string Session::Impl::requestKey(const ProgramRequest& request) {
    std::string key = std::string(targetName(request.target)) + "|" + codeOptionsKey(request.code);
    for (const EntryPointRef& e : request.entryPoints)
        key += "|" + (e.module ? e.module->path() : std::string("?")) + ":" + e.name + ":" + shaderStageName(e.stage);
    for (const SpecializationArg& a : request.args)
        key += a.isValue ? "|v" + std::to_string(a.value) : "|t" + (a.type ? typeKey(a.type.type) : std::string());
    return key + "|" + loweredKey;
}

std::vector<SpecializationParamInfo> Session::specializationParameters(const std::vector<EntryPointRef>& entries) {
    if (entries.empty() || !entries[0].module) return {};
    const std::vector<ast::ModuleDecl*> files = m_impl->programFiles(*entries[0].module->decl());
    return api::describeSpecializationParams(api::globalSpecializationParams(files), entries, {}, true);
}

Result<const CompiledProgram*> Session::compileProgram(const ProgramRequest& request) {
    if (request.entryPoints.empty()) return makeError("compileProgram: the request names no entry point");
    for (const SpecializationArg& a : request.args)
        if (!a.isValue && !a.type) return makeError("compileProgram: a specialization argument has no type");
    auto lowerStart = Clock::now();
    auto lowered = m_impl->loweredIr();  // first: the key names the sources it was lowered from
    if (!lowered.ok()) return lowered.error();
    const double lowerSeconds = secondsSince(lowerStart);
    const std::string key = m_impl->requestKey(request);
    auto cached = m_impl->programs.find(key);
    if (cached != m_impl->programs.end()) return cached->second.get();

    auto program = std::make_unique<CompiledProgram>();
    program->target = request.target;
    SemanticChecker& checker = *m_impl->checker;
    program->lowerSeconds = lowerSeconds;
    auto phase = Clock::now();

    // The binding layout every stage agrees on: globals of the first entry's module and its imports, then each
    // entry's uniform parameters in entry order (Slang's rule for programs of several entry points).
    const std::vector<ast::ModuleDecl*> files = m_impl->programFiles(*request.entryPoints[0].module->decl());
    std::vector<layout::ShaderParameter> globals;
    for (ast::ModuleDecl* file : files) {
        std::vector<layout::ShaderParameter> declared = layout::globalParameters(*file);
        globals.insert(globals.end(), declared.begin(), declared.end());
    }
    // The request's arguments are the program's global specialization parameters (type_params and
    // interface-typed globals, in declaration order), then the entries' generic parameters one entry after
    // the other (Slang's rule for programs): entry i takes the slice after those of the entries before it.
    const std::vector<api::SpecializationParam> globalParams = api::globalSpecializationParams(files);
    size_t expected = globalParams.size();
    std::string counts = globalParams.empty() ? "" : "the global parameters " + std::to_string(globalParams.size());
    for (const EntryPointRef& entry : request.entryPoints) {
        expected += entry.genericParameterCount;
        counts += (counts.empty() ? "" : ", ") + entry.name + " " + std::to_string(entry.genericParameterCount);
    }
    if (api::reportInterfacesInsideParameters(m_impl->diagnostics, checker, files, request.entryPoints))
        return m_impl->failure("an interface inside a shader parameter");
    program->specializationParams = api::describeSpecializationParams(globalParams, request.entryPoints, request.args);
    // Laid out without arguments (reflection of an unspecialized program): only interface-typed parameters
    // may be unspecialized; they are reported in specializationParams and take no bindings.
    const bool unspecializedLayout = request.args.empty() && expected != 0 && !request.code.generateCode &&
                                     expected == program->specializationParams.size();
    if (!unspecializedLayout && request.args.empty() && expected != 0 &&
        api::reportUnspecialized(m_impl->diagnostics, globalParams, request.entryPoints))
        return m_impl->failure("the program is not specialized");
    if (unspecializedLayout) {
        auto existential = [](const layout::ShaderParameter& p) { return api::isUnspecializedExistential(p.type); };
        globals.erase(std::remove_if(globals.begin(), globals.end(), existential), globals.end());
        std::vector<layout::ShaderParameter> entryParams;
        for (size_t e = 0; e < request.entryPoints.size(); ++e)
            for (layout::ShaderParameter& p : layout::entryPointParameters(*request.entryPoints[e].decl, checker))
                if (!existential(p)) {
                    p.entryPoint = int(e);
                    entryParams.push_back(std::move(p));
                }
        layout::TypeLayoutBuilder builder(checker, layout::LayoutOptions{layoutMatrixLayout(m_impl->desc.defaultMatrixLayout)});
        auto bindings = layout::layoutProgram(globals, entryParams, builder, m_impl->textureSamplerUses());
        if (!bindings.ok()) {
            // A parameter whose type uses a type_param has no layout until it is known.
            api::reportUnspecialized(m_impl->diagnostics, globalParams, request.entryPoints);
            return m_impl->failure(bindings.message());
        }
        program->bindings = std::move(bindings.value());
        program->layoutSeconds = secondsSince(phase);
        m_impl->keepWarnings();
        const CompiledProgram* result = program.get();
        m_impl->programs.emplace(key, std::move(program));
        return result;
    }
    if (request.args.size() != expected) {
        const ast::FuncDecl& first = *request.entryPoints[0].decl;
        m_impl->diagnostics.report(DiagCode::SpecializationArgumentCount,
                                   SourceSpan{first.name.loc, uint32_t(first.name.text().size())},
                                   std::string(globalParams.empty() ? "the program's entry points take " : "the program takes ") +
                                       std::to_string(expected) +
                                       " specialization argument(s) (" + counts + "), " +
                                       std::to_string(request.args.size()) + " given");
        return m_impl->failure("wrong number of specialization arguments");
    }
    ast::Substitution globalArgs;
    if (!api::bindGlobalArguments(m_impl->diagnostics, *lowered.value(), checker, globalParams,
                                  genericArgsOf(request.args, globalParams.size()), globalArgs))
        return m_impl->failure("bad specialization arguments");
    if (!globalArgs.empty())
        for (layout::ShaderParameter& p : globals) {
            if (p.type) p.type = checker.substitute(p.type, globalArgs);
            for (FieldInfo& f : p.cbufferFields)
                if (f.type) f.type = checker.substitute(f.type, globalArgs);
        }
    std::vector<std::vector<ast::GenericArg>> argsOf;
    size_t next = globalParams.size();
    for (const EntryPointRef& entry : request.entryPoints) {
        std::vector<SpecializationArg> slice(request.args.begin() + long(next),
                                             request.args.begin() + long(next + entry.genericParameterCount));
        next += entry.genericParameterCount;
        argsOf.push_back(genericArgsOf(slice, slice.size()));
        if (!api::checkExistentialEntryArguments(m_impl->diagnostics, *lowered.value(), checker,
                                                 *request.entryPoints[argsOf.size() - 1].decl, argsOf.back()))
            return m_impl->failure("bad specialization arguments");
    }
    std::vector<layout::ShaderParameter> entryParams;
    for (size_t e = 0; e < request.entryPoints.size(); ++e) {
        std::vector<layout::ShaderParameter> params =
            layout::entryPointParameters(*request.entryPoints[e].decl, checker, argsOf[e]);
        for (layout::ShaderParameter& p : params) p.entryPoint = int(e);  // reflection lists it under entry e
        entryParams.insert(entryParams.end(), params.begin(), params.end());
    }
    layout::TypeLayoutBuilder builder(checker, layout::LayoutOptions{layoutMatrixLayout(m_impl->desc.defaultMatrixLayout)});
    auto bindings = layout::layoutProgram(globals, entryParams, builder, m_impl->textureSamplerUses());
    if (!bindings.ok()) {
        // A layout refusal names the parameter first ('name', 'name.field', parameter 'name'): it is reported
        // at that parameter's declaration, as a construct this build does not translate.
        const std::string& message = bindings.error().message;
        for (const auto* list : {&globals, &entryParams})
            for (const layout::ShaderParameter& p : *list) {
                const bool named = message.rfind("'" + p.name + "'", 0) == 0 || message.rfind("'" + p.name + ".", 0) == 0 ||
                                   message.rfind("'" + p.name + "[", 0) == 0 || message.rfind("parameter '" + p.name + "'", 0) == 0 ||
                                   message.rfind("cbuffer '" + p.name + "'", 0) == 0;
                if (!named || p.span.length == 0) continue;
                m_impl->diagnostics.report(DiagCode::NotAvailableYet, p.span, message);
                return m_impl->failure("a shader parameter cannot be laid out");
            }
        return bindings.error();
    }
    program->bindings = std::move(bindings.value());
    program->layoutSeconds = secondsSince(phase);

    if (!request.code.generateCode) {
        m_impl->keepWarnings();
        const CompiledProgram* result = program.get();
        m_impl->programs.emplace(key, std::move(program));
        return result;
    }
    for (size_t e = 0; e < request.entryPoints.size(); ++e) {
        auto kernel = m_impl->compileKernel(request, request.entryPoints[e], argsOf[e], *program, globalArgs);
        if (!kernel.ok()) return kernel.error();
        program->kernels.push_back(std::move(kernel.value()));
    }
    m_impl->keepWarnings();
    const CompiledProgram* result = program.get();
    m_impl->programs.emplace(key, std::move(program));
    return result;
}

}  // namespace facet::compiler
