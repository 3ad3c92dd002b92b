// Session::compileProgram: entry points + generic arguments -> specialized IR per entry -> the program's binding
// layout (globals of the entry's module and its imports, then the entries' uniform parameters) -> GLSL of the
// requested flavour -> SPIR-V through glslang for Target::Spirv. Results are cached by the request.
#include <algorithm>
#include <chrono>

#include "SessionImpl.h"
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

std::string requestKey(const ProgramRequest& request) {
    std::string key = targetName(request.target);
    for (const EntryPointRef& e : request.entryPoints)
        key += "|" + std::to_string(reinterpret_cast<uintptr_t>(e.decl)) + ":" + shaderStageName(e.stage);
    for (const SpecializationArg& a : request.args)
        key += a.isValue ? "|v" + std::to_string(a.value) : "|t" + std::to_string(reinterpret_cast<uintptr_t>(a.type.type));
    return key;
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

Result<const CompiledProgram*> Session::compileProgram(const ProgramRequest& request) {
    if (request.entryPoints.empty()) return makeError("compileProgram: the request names no entry point");
    const std::string key = requestKey(request);
    auto cached = m_impl->programs.find(key);
    if (cached != m_impl->programs.end()) return cached->second.get();

    auto program = std::make_unique<CompiledProgram>();
    program->target = request.target;
    auto phase = Clock::now();
    auto lowered = m_impl->loweredIr();
    if (!lowered.ok()) return lowered.error();
    const ir::Module& generic = *lowered.value();
    SemanticChecker& checker = *m_impl->checker;
    program->lowerSeconds = secondsSince(phase);
    phase = Clock::now();

    // The binding layout every stage agrees on: globals of the first entry's module and its imports, then each
    // entry's uniform parameters in entry order (Slang's rule for programs of several entry points).
    std::vector<layout::ShaderParameter> globals;
    for (ast::ModuleDecl* file : m_impl->programFiles(*request.entryPoints[0].module->decl())) {
        std::vector<layout::ShaderParameter> declared = layout::globalParameters(*file);
        globals.insert(globals.end(), declared.begin(), declared.end());
    }
    // The request's arguments are the entries' generic parameters one entry after the other (Slang's rule
    // for programs): entry i takes the slice after those of the entries before it.
    size_t expected = 0;
    std::string counts;
    for (const EntryPointRef& entry : request.entryPoints) {
        expected += entry.genericParameterCount;
        counts += (counts.empty() ? "" : ", ") + entry.name + " " + std::to_string(entry.genericParameterCount);
    }
    if (request.args.size() != expected)
        return makeError("the program's entry points take " + std::to_string(expected) + " generic argument(s) (" +
                         counts + "), the request gives " + std::to_string(request.args.size()));
    std::vector<std::vector<ast::GenericArg>> argsOf;
    size_t next = 0;
    for (const EntryPointRef& entry : request.entryPoints) {
        std::vector<SpecializationArg> slice(request.args.begin() + long(next),
                                             request.args.begin() + long(next + entry.genericParameterCount));
        next += entry.genericParameterCount;
        argsOf.push_back(genericArgsOf(slice, slice.size()));
    }
    std::vector<layout::ShaderParameter> entryParams;
    for (size_t e = 0; e < request.entryPoints.size(); ++e) {
        std::vector<layout::ShaderParameter> params =
            layout::entryPointParameters(*request.entryPoints[e].decl, checker, argsOf[e]);
        entryParams.insert(entryParams.end(), params.begin(), params.end());
    }
    layout::TypeLayoutBuilder builder(checker);
    auto bindings = layout::layoutProgram(globals, entryParams, builder, m_impl->textureSamplerUses());
    if (!bindings.ok()) return bindings.error();
    program->bindings = std::move(bindings.value());
    program->layoutSeconds = secondsSince(phase);

    const targets::GlslFlavor flavor =
        request.target == Target::GlslOpenGL ? targets::GlslFlavor::OpenGL : targets::GlslFlavor::Vulkan;
    for (size_t e = 0; e < request.entryPoints.size(); ++e) {
        const EntryPointRef& entry = request.entryPoints[e];
        auto fn = generic.functionOf.find(entry.decl);
        if (fn == generic.functionOf.end() || fn->second == nullptr)
            return makeError("entry point '" + entry.name + "' was not lowered to IR");
        const ir::Function& entryFunction = *fn->second;
        Kernel kernel;
        phase = Clock::now();
        auto specialized = specializeEntryPoint(generic, entryFunction, argsOf[e], checker, m_impl->diagnostics);
        if (!specialized.ok()) return m_impl->failure(specialized.message());
        ir::Function* specializedEntry = specialized.value()->findFunction(entryFunction.name);
        if (!specializedEntry) return makeError("entry point '" + entry.name + "' is missing after specialization");
        // The stage is the request's: a function without [shader] may be an entry of any stage. Set on the
        // kernel's own copy, so the session's generic IR stays as lowered.
        specializedEntry->stage = entry.stage;
        kernel.specializeSeconds = secondsSince(phase);
        phase = Clock::now();
        auto code = targets::emitGlsl(*specialized.value(), *specializedEntry, program->bindings, flavor,
                                      m_impl->diagnostics);
        if (!code.ok()) return m_impl->failure(code.message());
        kernel.emitSeconds = secondsSince(phase);
        kernel.entryName = entry.name;
        kernel.stage = entry.stage;
        if (entry.stage == Stage::Vertex) kernel.vertexInputs = layout::vertexInputs(*entry.decl, checker, argsOf[e]);
        kernel.code = std::move(code.value());
        for (int i = 0; i < 3; ++i) kernel.numThreads[i] = entryFunction.numThreads[i];
        if (request.target == Target::Spirv) {
            glsl::CompileOptions options;
            options.debugName = entry.name;
            phase = Clock::now();
            auto spirv = glsl::compileGlslToSpirv(entry.stage, kernel.code, options);
            if (!spirv.ok())
                return makeError("internal error: glslang rejected the GLSL emitted for '" + entry.name +
                                 "':\n" + spirv.message());
            kernel.spirv = std::move(spirv.value());
            kernel.glslangSeconds = secondsSince(phase);
        }
        program->kernels.push_back(std::move(kernel));
    }
    m_impl->diagnostics.clear();
    const CompiledProgram* result = program.get();
    m_impl->programs.emplace(key, std::move(program));
    return result;
}

}  // namespace facet::compiler
