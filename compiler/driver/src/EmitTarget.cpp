#include "EmitTarget.h"

#include <filesystem>
#include <fstream>

#include "facet/compiler/ir/IrValidator.h"
#include "facet/compiler/layout/ProgramBindingLayout.h"
#include "facet/compiler/lower/LowerToIr.h"
#include "facet/compiler/passes/Specialize.h"
#include "facet/compiler/targets/GlslEmitter.h"
#include "facet/glslang/GlslToSpirv.h"

namespace facet::compiler::driver {

namespace {

/// -o for entry `index` of `count`: the path itself for one entry, else the entry's name before the extension.
std::string outputPath(const std::string& out, const std::string& entry, size_t count) {
    if (count == 1) return out;
    std::filesystem::path p(out);
    return (p.parent_path() / (p.stem().string() + "." + entry + p.extension().string())).string();
}

}  // namespace

std::string emitTarget(const Options& options, const std::vector<ast::ModuleDecl*>& modules,
                       const std::vector<ast::GenericArg>& args, SemanticChecker& checker,
                       DiagnosticSink& diagnostics) {
    const Target target = *options.target;
    if (options.entryPoints.empty()) {
        diagnostics.report(DiagCode::NotAvailableYet, SourceSpan{}, "-target needs at least one -entry");
        return {};
    }
    if (target == Target::Spirv && options.outputFile.empty()) {
        diagnostics.report(DiagCode::NotAvailableYet, SourceSpan{}, "-target spirv writes binary SPIR-V: give -o FILE");
        return {};
    }
    std::unique_ptr<ir::Module> lowered = lowerToIr(modules, checker, diagnostics);
    if (diagnostics.hasErrors()) return {};

    // The program's layout: every module's globals in dependency order (as the Session binds them, so
    // -reflection-json agrees), then each entry's uniform parameters.
    std::vector<layout::ShaderParameter> globals, entryParams;
    for (ast::ModuleDecl* m : modules) {
        std::vector<layout::ShaderParameter> declared = layout::globalParameters(*m);
        globals.insert(globals.end(), declared.begin(), declared.end());
    }
    std::vector<ir::Function*> entries;
    for (const EntryPointRequest& request : options.entryPoints) {
        ir::Function* entry = lowered->findFunction(request.name);
        if (!entry || !entry->decl || !entry->decl->is<ast::FuncDecl>()) {
            diagnostics.report(DiagCode::NotAvailableYet, SourceSpan{}, "no entry point named '" + request.name + "'");
            return {};
        }
        ShaderStage stage = ShaderStage::Compute;
        if (!entry->stage && parseShaderStage(request.stage, stage)) entry->stage = stage;
        std::vector<layout::ShaderParameter> params =
            layout::entryPointParameters(*static_cast<const ast::FuncDecl*>(entry->decl), checker,
                                         entry->generics.empty() ? std::vector<ast::GenericArg>{} : args);
        entryParams.insert(entryParams.end(), params.begin(), params.end());
        entries.push_back(entry);
    }
    layout::TypeLayoutBuilder builder(checker);
    auto bindings = layout::layoutProgram(globals, entryParams, builder, targets::collectTextureSamplerUses(*lowered));
    if (!bindings.ok()) {
        diagnostics.report(DiagCode::NotAvailableYet, entries[0]->decl->span,
                           "cannot lay out the program's parameters: " + bindings.message());
        return {};
    }

    std::string stdoutText;
    const targets::GlslFlavor flavor =
        target == Target::GlslGl ? targets::GlslFlavor::OpenGL : targets::GlslFlavor::Vulkan;
    for (size_t i = 0; i < entries.size(); ++i) {
        ir::Function& entry = *entries[i];
        auto kernel = specializeEntryPoint(
            *lowered, entry, entry.generics.empty() ? std::vector<ast::GenericArg>{} : args, checker, diagnostics);
        if (!kernel.ok()) continue;
        const ir::Function* specialized = kernel.value()->findFunction(entry.name);
        if (!specialized) {
            diagnostics.report(DiagCode::InternalError, entry.decl->span,
                               "entry point '" + entry.name + "' lost in specialization");
            continue;
        }
        auto code = targets::emitGlsl(*kernel.value(), *specialized, bindings.value(), flavor, diagnostics);
        if (!code.ok()) continue;
        std::string text = code.value();
        std::vector<uint32_t> words;
        if (target == Target::Spirv || target == Target::SpirvAsm) {
            glsl::CompileOptions compile;
            compile.debugName = entry.name;
            auto spirv = glsl::compileGlslToSpirv(*specialized->stage, text, compile);
            Status valid = spirv.ok() ? glsl::validateSpirv(spirv.value()) : Status(spirv.error());
            if (!valid.ok()) {
                diagnostics.report(
                    DiagCode::InternalError, entry.decl->span,
                    "the GLSL emitted for '" + entry.name + "' does not compile to valid SPIR-V: " + valid.message());
                continue;
            }
            words = std::move(spirv.value());
            if (target == Target::SpirvAsm) {
                auto disassembly = glsl::disassembleSpirv(words);
                if (!disassembly.ok()) {
                    diagnostics.report(DiagCode::InternalError, entry.decl->span, disassembly.message());
                    continue;
                }
                text = std::move(disassembly.value());
            }
        }
        if (options.outputFile.empty()) {
            stdoutText += (entries.size() > 1 ? "// entry " + entry.name + "\n" : std::string()) + text;
            continue;
        }
        const std::string path = outputPath(options.outputFile, entry.name, entries.size());
        std::ofstream out(path, std::ios::binary);
        if (target == Target::Spirv)
            out.write(reinterpret_cast<const char*>(words.data()), std::streamsize(words.size() * 4));
        else
            out << text;
        if (!out) diagnostics.report(DiagCode::CannotOpenFile, SourceSpan{}, "cannot write '" + path + "'");
    }
    return stdoutText;
}

}  // namespace facet::compiler::driver
