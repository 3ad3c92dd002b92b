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

namespace facet::compiler {

std::string moduleReferenceName(const ast::ModuleReferenceDecl& ref) {
    std::string name(ref.fileName);
    for (const ast::Identifier& part : ref.path) name += (name.empty() ? "" : ".") + std::string(part.text());
    return name;
}

std::vector<std::string> includePathCandidates(const ast::IncludeDecl& include) {
    std::vector<std::string> out;
    if (!include.fileName.empty()) {
        std::string path(include.fileName);
        if (!path.ends_with(".slang")) out.push_back(path + ".slang");
        out.push_back(path);
        return out;
    }
    std::string literal;
    for (const ast::Identifier& part : include.path) literal += (literal.empty() ? "" : "/") + std::string(part.text());
    std::string hyphenated = literal;
    std::replace(hyphenated.begin(), hyphenated.end(), '_', '-');
    out.push_back(hyphenated + ".slang");
    if (hyphenated != literal) out.push_back(literal + ".slang");
    return out;
}

}  // namespace facet::compiler

namespace facet::compiler::sema {

namespace {

std::string referenceName(const ModuleReferenceDecl* ref) { return moduleReferenceName(*ref); }

/// A module's name as `module` and `implementing` may spell it, for comparing the two: `implementing m;`,
/// `implementing "m";` and `implementing "m.slang";` all name module m, and an identifier's underscores are
/// the file name's hyphens (`shader_toy` is the module of shader-toy.slang).
std::string comparableName(const ModuleReferenceDecl* ref) {
    std::string name = ref->fileName.empty() ? referenceName(ref) : std::string(ref->fileName);
    if (!ref->fileName.empty()) {
        if (name.size() > 6 && name.ends_with(".slang")) name.resize(name.size() - 6);
        std::replace(name.begin(), name.end(), '\\', '/');
        std::replace(name.begin(), name.end(), '/', '.');
    }
    std::replace(name.begin(), name.end(), '_', '-');
    return name.substr(name.rfind('.') == std::string::npos ? 0 : name.rfind('.') + 1);
}

std::string quotedList(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& item : items) out += (out.empty() ? "'" : ", '") + item + "'";
    return out;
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
            std::vector<std::string> candidates = includePathCandidates(*inc);
            ModuleDecl* part = nullptr;
            for (size_t c = 0; part == nullptr && c < candidates.size(); ++c)
                part = includeLoader ? includeLoader(candidates[c], inc->span.begin) : nullptr;
            if (part == nullptr) {
                error(DiagCode::ModuleFileNotFound, inc->span,
                      "cannot find " + quotedList(candidates) + " (looked next to the including file and on the search path)");
                continue;
            }
            // Included twice, or a file including itself (`__include m;` in m.slang): part of the module once.
            if (std::find(files.begin(), files.end(), part) != files.end()) continue;
            const std::string& path = candidates.front();
            auto* impl = firstOf<ImplementingDecl>(*part);
            if (impl == nullptr) {
                error(DiagCode::WrongImplementing, inc->span,
                      "'" + path + "' is included as a part of module" + (moduleName.empty() ? "" : " '" + moduleName + "'") +
                          " but does not begin with 'implementing " + (moduleName.empty() ? "<module>" : moduleName) + ";'");
            } else if (named && comparableName(impl) != comparableName(named)) {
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

ModuleDecl* Checker::findImported(const ImportDecl* imp) {
    std::string name = referenceName(imp);
    ModuleLookup found;
    if (locator) {
        found = locator(ModuleRequest{name, !imp->fileName.empty(), imp->span.begin});
    } else if (loader) {
        // A plain loader may parse anew each time it is asked: ask once per name.
        auto cached = m_loadedByName.find(name);
        found.module = cached != m_loadedByName.end() ? cached->second : (m_loadedByName[name] = loader(name));
    }
    if (found.module == nullptr) {
        error(DiagCode::ModuleNotFound, imp->span,
              "cannot find module '" + name + "'" + (found.searched.empty() ? "" : " (" + found.searched + ")"));
        return nullptr;
    }
    // Only a module's primary file is importable (Slang's rule): a part is compiled as part of its module.
    auto* impl = firstOf<ImplementingDecl>(*found.module);
    if (impl && !firstOf<ModuleNameDecl>(*found.module)) {
        error(DiagCode::ImportOfModulePart, imp->span,
              "'" + name + "' is a file of module '" + referenceName(impl) + "' (it begins with 'implementing " +
                  referenceName(impl) + ";'): import '" + referenceName(impl) + "' instead")
            .note(impl->span, "declared a part of that module here");
        return nullptr;
    }
    return found.module;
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
        ModuleDecl* imported = nullptr;
        std::string name;
        SourceSpan at = module.span;
        if (imp) {
            at = imp->span;
            imported = findImported(imp);
            name = referenceName(imp);
        } else {
            // A loader without the ray-tracing module implies none (no error: nothing imported it by name).
            name = std::string(kRayTracingModuleName);
            imported = m_rayTracingModule ? m_rayTracingModule : loader(name);
            m_rayTracingModule = imported;
        }
        if (imported == nullptr) continue;
        if (m_modules[imported].checking) {
            error(DiagCode::ImportCycle, at, "module '" + name + "' imports itself (through this import)");
            continue;
        }
        if (!m_moduleRoots.count(imported)) {
            if (m_importDepth >= 64) {
                error(DiagCode::ImportCycle, at, "imports are nested deeper than 64 modules");
                continue;
            }
            ++m_importDepth;
            Scope* saved = scope;
            checkModule(*imported);
            scope = saved;
            --m_importDepth;
        }
        LoadedModule done = m_modules[imported];
        done.module = imported;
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
            for (const auto& [declName, decls] : s->names) {
                std::vector<Decl*>& into = imports->names[declName];
                into.insert(into.end(), decls.begin(), decls.end());
            }
        }
    }
    return imports;
}

}  // namespace facet::compiler::sema
