#pragma once
// The state behind a Session (Session.h): one source manager, diagnostic sink, AST context, checker and module
// finder for everything the session loads, the IR lowered from all loaded modules (redone when modules are
// added), and the caches of block layouts and compiled programs.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/Session.h"
#include "facet/compiler/SourceManager.h"
#include "facet/compiler/api/ModuleFinder.h"
#include "facet/compiler/ast/AstContext.h"
#include "facet/compiler/ir/Ir.h"
#include "facet/compiler/layout/BlockBindingLayout.h"
#include "facet/compiler/sema/SemanticChecker.h"

namespace facet::compiler {

struct Session::Impl {
    explicit Impl(SessionDesc desc);

    /// The formatted diagnostics reported since the last call, then forgotten (warnings included).
    std::string takeDiagnostics();
    /// An error result carrying the diagnostics reported so far, or `fallback` when there are none.
    Error failure(const std::string& fallback);

    Result<Module*> adopt(ast::ModuleDecl* decl, const std::string& path);
    /// The files whose globals a program of `module` binds, in binding order (ModuleFinder::dependencyOrder).
    std::vector<ast::ModuleDecl*> programFiles(const ast::ModuleDecl& module);
    /// The IR of every loaded module, lowered once per set of loaded modules.
    Result<const ir::Module*> loweredIr();
    /// The (texture, sampler) pairs the loaded code uses, for the GL pairing of block layouts.
    const layout::TextureSamplerUses& textureSamplerUses();

    SessionDesc desc;
    SourceManager sources;
    DiagnosticSink diagnostics;
    ast::AstContext context;
    PreprocessorOptions preprocessorOptions;
    std::unique_ptr<ModuleFinder> finder;
    std::unique_ptr<SemanticChecker> checker;
    std::vector<std::unique_ptr<Module>> modules;
    std::map<const ast::ModuleDecl*, Module*> moduleOf;
    uint32_t queryCount = 0;

    std::unique_ptr<ir::Module> lowered;
    size_t loweredModuleCount = 0;  // modules() when `lowered` was made
    std::unique_ptr<layout::TextureSamplerUses> uses;
    std::map<const ast::Type*, std::unique_ptr<layout::BlockBindingLayout>> blockLayouts;
    std::map<std::string, std::unique_ptr<CompiledProgram>> programs;
};

}  // namespace facet::compiler
