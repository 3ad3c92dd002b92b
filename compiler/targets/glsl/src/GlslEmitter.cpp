// emitGlsl: the target passes on a private copy of the kernel, then the writer.
#include "facet/compiler/targets/GlslEmitter.h"

#include "GlslWriter.h"
#include "facet/compiler/ir/IrValidator.h"
#include "facet/compiler/passes/IrUtil.h"
#include "facet/compiler/passes/RemoveDeadCode.h"

namespace facet::compiler::targets {

Result<std::string> emitGlsl(const ir::Module& specialized, const ir::Function& entry,
                             const layout::ProgramBindingLayout& bindings, GlslFlavor flavor,
                             DiagnosticSink& diagnostics, const GlslEmitOptions& options) {
    std::map<const ir::Function*, ir::Function*> functions;
    std::unique_ptr<ir::Module> module = passes::cloneModule(specialized, &functions);
    auto found = functions.find(&entry);
    if (found == functions.end()) return makeError("emitGlsl: the entry point is not a function of the module");
    ir::Function& kernel = *found->second;
    // Types the passes make that the module does not use yet (uint3 for a builtin, resource arrays) come from
    // a context of our own; those the module has are reused, so type identity still holds.
    ast::TypeContext ownTypes;
    passes::TypeSource types(*module, ownTypes);
    auto fail = [&](const std::string& what) {
        return makeError("GLSL emission of '" + entry.name + "' failed: " + what);
    };
    auto validate = [&](const char* after) {
        ir::ValidateOptions options;
        options.requireSpecialized = true;
        bool ok = true;
        for (const std::string& problem : ir::validateModule(*module, options)) {
            diagnostics.report(DiagCode::InternalError, SourceSpan{},
                               std::string("invalid IR after ") + after + ": " + problem);
            ok = false;
        }
        return ok;
    };

    // The kernel as given first, so that a problem of an earlier stage is not blamed on the target passes.
    if (!validate("specialization (the module emitGlsl was given)")) return fail("internal error");
    passes::ResourceLegalization resources;
    if (!passes::legalizeResources(*module, kernel, types, resources, diagnostics)) return fail("resources");
    if (!validate("LegalizeResources")) return fail("internal error");
    passes::EntryInterface interface;
    passes::EntryPointOptions entryOptions;
    entryOptions.stage = kernel.stage;
    entryOptions.vulkan = flavor == GlslFlavor::Vulkan;
    if (!passes::legalizeEntryPoint(*module, kernel, types, entryOptions, interface, diagnostics))
        return fail("entry point");
    if (!validate("LegalizeEntryPoint")) return fail("internal error");
    passes::removeDeadCode(*module, *interface.main);
    if (!validate("RemoveDeadCode")) return fail("internal error");

    GlslWriter writer(*module, bindings, resources, interface, flavor, *interface.main->stage, diagnostics);
    writer.setLineResolver(options.lineOf);
    std::string text = writer.run();
    if (writer.failed()) return fail("unsupported constructs");
    return text;
}

std::string GlslWriter::unsupported(SourceLoc at, const std::string& what) {
    m_diagnostics.report(DiagCode::NotAvailableYet, SourceSpan{at, 0},
                         "the GLSL targets do not support " + what + " yet");
    m_failed = true;
    return "0";
}

std::string GlslWriter::rayTracingUnavailable(SourceLoc at, const std::string& what) {
    m_diagnostics.report(DiagCode::NotAvailableYet, SourceSpan{at, 0},
                         "ray tracing ('" + what + "') is not available on the " + (vulkan() ? "Vulkan" : "GL") +
                             " target: its GLSL has no ray-tracing stages, acceleration structures or ray queries");
    m_failed = true;
    return "0";
}

std::string GlslWriter::internalError(SourceLoc at, const std::string& what) {
    m_diagnostics.report(DiagCode::InternalError, SourceSpan{at, 0}, "GLSL writer: " + what);
    m_failed = true;
    return "0";
}

void GlslWriter::lineDirective(SourceLoc at, std::string& out) {
    if (!m_lines || !at.valid()) return;
    GlslSourceLine where = m_lines(at);
    if (where.file.empty() || where.line == 0) return;
    if (where.file == m_lastLine.file && where.line == m_lastLine.line) return;
    std::string file;
    if (vulkan()) {
        file = "\"" + where.file + "\"";
    } else {
        auto known = std::find(m_lineFiles.begin(), m_lineFiles.end(), where.file);
        if (known == m_lineFiles.end()) known = m_lineFiles.insert(m_lineFiles.end(), where.file);
        file = std::to_string(known - m_lineFiles.begin() + 1);
    }
    // #line N names the line that follows the directive.
    out += "#line " + std::to_string(where.line) + " " + file + "\n";
    m_lastLine = where;
}

void GlslWriter::needHelper(const std::string& key, const std::string& definition) {
    if (m_helpers.emplace(key, definition).second) m_helperOrder.push_back(key);
}

std::string GlslWriter::run() {
    nameEverything();
    std::string functions;
    for (const ir::Function* f : m_module.functions) functions += functionDecl(*f);
    std::string declarations = structDecls() + bindingDecls() + globalDecls() + interfaceDecls();
    std::string out = vulkan() ? "#version 450\n" : "#version 450 core\n";
    if (m_lines && vulkan()) needExtension("GL_GOOGLE_cpp_style_line_directive");
    for (const std::string& e : m_extensions) out += "#extension " + e + " : require\n";
    if (m_lines && !vulkan())
        for (size_t i = 0; i < m_lineFiles.size(); ++i)
            out += "// #line file " + std::to_string(i + 1) + ": " + m_lineFiles[i] + "\n";
    if (m_stage == ir::Stage::Compute && m_interface.main) {
        const uint32_t* n = m_interface.main->numThreads;
        out += "layout(local_size_x = " + std::to_string(n[0]) + ", local_size_y = " + std::to_string(n[1]) +
               ", local_size_z = " + std::to_string(n[2]) + ") in;\n";
    }
    out += declarations;
    for (const std::string& d : m_combinedDecls) out += d;
    if (!m_helperOrder.empty()) out += "\n";
    for (const std::string& key : m_helperOrder) out += m_helpers[key];
    out += functions;
    return out;
}

}  // namespace facet::compiler::targets
