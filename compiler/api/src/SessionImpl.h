#pragma once
// The state behind a Session (Session.h): one source manager, diagnostic sink, AST context, checker and module
// finder for everything the session loads, the IR lowered from the loaded modules, and the caches of types,
// block layouts and compiled programs. Every cache is keyed by content (source texts, type expressions,
// declarations by file and offset, options), so a query never makes a later one see other results, and asking
// the same thing twice allocates nothing new.
#include <map>
#include <memory>
#include <set>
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
    /// Keeps the warnings of a step that succeeded for takeWarnings(), and clears the sink.
    void keepWarnings();

    Result<Module*> adopt(ast::ModuleDecl* decl, const std::string& path);
    /// The files whose globals a program of `module` binds, in binding order (ModuleFinder::dependencyOrder).
    std::vector<ast::ModuleDecl*> programFiles(const ast::ModuleDecl& module);
    /// Where findEntryPoint looks: the module's own files, then the modules it imports.
    std::vector<ast::ModuleDecl*> entrySearchOrder(const Module& module);
    /// The modules and parts lowering takes: every loaded file except the type queries.
    std::vector<ast::ModuleDecl*> programSources() const;
    /// The IR of every loaded module, lowered again only when the set of loaded sources changed.
    Result<const ir::Module*> loweredIr();
    /// The (texture, sampler) pairs the loaded code uses, for the GL pairing of block layouts.
    const layout::TextureSamplerUses& textureSamplerUses();
    /// A key naming a type by content: its spelling plus the file and offset of every declaration in it, so
    /// two same-named types of different modules differ.
    std::string typeKey(const ast::Type* type) const;
    /// ProgramCompiler.cpp: a request by content (the programs cache key).
    std::string requestKey(const ProgramRequest& request);
    /// One entry of a request: specialized, emitted, and for SPIR-V compiled, optimized and validated.
    Result<Kernel> compileKernel(const ProgramRequest& request, const EntryPointRef& entry,
                                 const std::vector<ast::GenericArg>& args, const CompiledProgram& program,
                                 const ast::Substitution& globals);
    /// Emitted code a downstream tool rejected: an internal error at the entry point, once, with the detail.
    Error internalError(const EntryPointRef& entry, const std::string& what, const std::string& detail);

    SessionDesc desc;
    SourceManager sources;
    DiagnosticSink diagnostics;
    ast::AstContext context;
    PreprocessorOptions preprocessorOptions;
    std::unique_ptr<ModuleFinder> finder;
    std::unique_ptr<SemanticChecker> checker;
    std::vector<std::unique_ptr<Module>> modules;
    std::map<const ast::ModuleDecl*, Module*> moduleOf;
    std::string warnings;  // formatted, waiting for takeWarnings()

    std::set<const ast::ModuleDecl*> typeQueries;          // the small modules findType checks expressions in
    std::map<std::string, TypeRef> typesByExpression;       // module path + "\n" + expression -> type

    std::unique_ptr<ir::Module> lowered;
    std::string loweredKey;  // the sources `lowered` was made from (paths and texts)
    std::map<FileId, size_t> sourceHashes;  // each loaded file's text hash, for loweredKey
    std::unique_ptr<layout::TextureSamplerUses> uses;
    std::map<std::string, std::unique_ptr<layout::BlockBindingLayout>> blockLayouts;  // by type and its pairs
    std::map<std::string, std::unique_ptr<CompiledProgram>> programs;
};

}  // namespace facet::compiler
