// A module's files and its imports.
//   - A module is its primary file plus the files it `__include`s; each included file begins with
//     `implementing <module>;`. Their declarations form one scope (SemanticChecker.cpp collects them all).
//   - `import m;` makes m's own declarations visible, not those m imports (Slang's rule, so a module's
//     dependencies do not leak into its importers), plus those of the modules m imports with
//     `__exported import`, transitively. Each module is checked once, by this checker, so its types are the
//     importer's types.
#include <algorithm>

#include "CheckerImpl.h"
#include "facet/compiler/sema/RayTracingModule.h"

namespace facet::compiler::sema {

namespace {

/// `a.b` as "a.b", or the string of the `"file"` form.
std::string referenceName(const ModuleReferenceDecl* ref) {
    std::string name(ref->fileName);
    for (const Identifier& part : ref->path) name += (name.empty() ? "" : ".") + std::string(part.text());
    return name;
}

template <typename T>
T* firstOf(const ModuleDecl& module) {
    for (Decl* m : module.members)
        if (auto* d = m->as<T>()) return d;
    return nullptr;
}

}  // namespace

std::vector<ModuleDecl*> Checker::moduleFiles(ModuleDecl& primary) {
    std::vector<ModuleDecl*> files{&primary};
    // The module's name is what its `module` declaration says; a primary file without one is a module
    // named after its file, which the checker does not know, so its parts may name any module.
    auto* named = firstOf<ModuleNameDecl>(primary);
    std::string moduleName = named ? referenceName(named) : "";
    for (size_t i = 0; i < files.size() && files.size() < 256; ++i) {
        for (Decl* m : files[i]->members) {
            auto* inc = m->as<IncludeDecl>();
            if (!inc) continue;
            // `__include "part.slang";` names a file; `__include a.b;` the file a/b.slang.
            std::string path(inc->fileName);
            if (path.empty()) {
                for (const Identifier& part : inc->path) path += (path.empty() ? "" : "/") + std::string(part.text());
                path += ".slang";
            }
            ModuleDecl* part = includeLoader ? includeLoader(path, inc->span.begin) : nullptr;
            if (part == nullptr) {
                error(DiagCode::ModuleFileNotFound, inc->span,
                      "cannot find '" + path + "' (looked next to the including file and on the search path)");
                continue;
            }
            if (std::find(files.begin(), files.end(), part) != files.end()) continue;  // included twice: once
            auto* impl = firstOf<ImplementingDecl>(*part);
            if (impl == nullptr) {
                error(DiagCode::WrongImplementing, inc->span,
                      "'" + path + "' is included as a part of module" + (moduleName.empty() ? "" : " '" + moduleName + "'") +
                          " but does not begin with 'implementing " + (moduleName.empty() ? "<module>" : moduleName) + ";'");
            } else if (!moduleName.empty() && referenceName(impl) != moduleName) {
                error(DiagCode::WrongImplementing, impl->span,
                      "this file implements module '" + referenceName(impl) + "', but module '" + moduleName + "' includes it")
                    .note(inc->span, "included here");
                continue;  // its declarations belong to another module
            }
            files.push_back(part);
        }
    }
    return files;
}

Scope* Checker::importScope(ModuleDecl& module, const std::vector<ModuleDecl*>& files) {
    Scope* imports = nullptr;
    std::vector<Scope*> added;  // roots already visible: a module reached twice adds its names once
    // The ray-tracing declarations (RayTracingModule.h) are imported by every module once a source names them
    // (Slang's core module is visible everywhere; these are loaded only when something may use them). All the
    // files read so far are scanned, once each, so a name in a file `#include`d by the module counts too.
    for (; m_rayTracingScanned < m_sources.fileCount() && !m_rayTracingMentioned; ++m_rayTracingScanned)
        m_rayTracingMentioned = mentionsRayTracing(m_sources.file(FileId(m_rayTracingScanned)).contents);
    const bool rayTracing = loader && m_rayTracingMentioned && &module != m_rayTracingModule;
    std::vector<ImportDecl*> importDecls;
    for (ModuleDecl* file : files)
        for (Decl* m : file->members)
            if (auto* imp = m->as<ImportDecl>()) importDecls.push_back(imp);
    if (rayTracing) importDecls.push_back(nullptr);  // null: the implicit import
    for (ImportDecl* imp : importDecls) {
            std::string name = imp ? referenceName(imp) : std::string(kRayTracingModuleName);
            SourceSpan at = imp ? imp->span : module.span;
            LoadedModule& loaded = m_modules[name];
            if (loaded.checking) {
                error(DiagCode::ImportCycle, at, "module '" + name + "' imports itself (through this import)");
                continue;
            }
            if (loaded.module == nullptr) {
                if (m_importDepth >= 64) {
                    error(DiagCode::ImportCycle, at, "imports are nested deeper than 64 modules");
                    continue;
                }
                ModuleDecl* imported = loader ? loader(name) : nullptr;
                if (!imp) m_rayTracingModule = imported;
                if (imported == nullptr && !imp) {  // a loader without the ray-tracing module: none implied
                    m_modules.erase(name);
                    continue;
                }
                if (imported == nullptr) {
                    error(DiagCode::ModuleNotFound, at, "cannot find module '" + name + "'");
                    m_modules.erase(name);
                    continue;
                }
                loaded.module = imported;
                loaded.checking = true;
                ++m_importDepth;
                Scope* saved = scope;
                checkModule(*imported);
                scope = saved;
                --m_importDepth;
                m_modules[name].checking = false;
                m_modules[name].root = m_moduleRoots[imported];
            }
            const LoadedModule& done = m_modules[name];
            if (done.root == nullptr) continue;
            // What the import makes visible: the module's own declarations and what it re-exports.
            std::vector<Scope*> visible{done.root};
            const std::vector<Scope*>& reexported = m_exports[done.module];
            visible.insert(visible.end(), reexported.begin(), reexported.end());
            if (imp && imp->modifiers.has(ModifierKind::Exported)) {
                std::vector<Scope*>& mine = m_exports[&module];
                for (Scope* s : visible)
                    if (std::find(mine.begin(), mine.end(), s) == mine.end()) mine.push_back(s);
            }
            if (imports == nullptr) {
                m_scopes.emplace_back();
                imports = &m_scopes.back();
            }
            // The imported names are visible behind the importer's own.
            for (Scope* s : visible) {
                if (std::find(added.begin(), added.end(), s) != added.end()) continue;
                added.push_back(s);
                for (const auto& [name, decls] : s->names) {
                    std::vector<Decl*>& into = imports->names[name];
                    into.insert(into.end(), decls.begin(), decls.end());
                }
            }
        }
    return imports;
}

}  // namespace facet::compiler::sema
