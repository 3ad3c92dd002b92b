#include "facet/compiler/api/ModuleFinder.h"

#include <algorithm>
#include <functional>
#include <set>

#include "facet/compiler/Parser.h"
#include "facet/compiler/sema/RayTracingModule.h"

namespace facet::compiler {

namespace fs = std::filesystem;

namespace {

std::string canonicalKey(const fs::path& path) { return fs::weakly_canonical(path).string(); }

/// `a.b` -> a/b.slang; a name that already names a .slang file is a relative or absolute path.
std::string relativePathOf(std::string_view name) {
    std::string relative(name);
    if (relative.find(".slang") != std::string::npos) return relative;
    std::replace(relative.begin(), relative.end(), '.', '/');
    return relative + ".slang";
}

}  // namespace

ModuleFinder::ModuleFinder(SourceManager& sources, DiagnosticSink& diagnostics, ast::AstContext& context,
                           const PreprocessorOptions& preprocessorOptions, std::vector<fs::path> searchPath)
    : m_sources(sources),
      m_diagnostics(diagnostics),
      m_context(context),
      m_options(preprocessorOptions),
      m_searchPath(std::move(searchPath)) {}

void ModuleFinder::addSearchPath(const fs::path& dir) {
    if (std::find(m_searchPath.begin(), m_searchPath.end(), dir) == m_searchPath.end()) m_searchPath.push_back(dir);
}

void ModuleFinder::addFileFolder(const fs::path& dir) {
    auto firstInclude = m_searchPath.begin() + long(m_fileFolders);
    if (std::find(m_searchPath.begin(), firstInclude, dir) != firstInclude) return;
    m_searchPath.insert(firstInclude, dir);
    ++m_fileFolders;
}

ast::ModuleDecl* ModuleFinder::load(std::string_view name) {
    auto cached = m_byName.find(name);
    if (cached != m_byName.end()) return cached->second;
    // The ray-tracing declarations the checker imports implicitly (sema/RayTracingModule.h): in memory.
    if (name == sema::kRayTracingModuleName) {
        ast::ModuleDecl* module = loadSource(name, sema::rayTracingModuleSource());
        m_byName.emplace(std::string(name), module);
        return module;
    }
    const std::string relative = relativePathOf(name);
    ast::ModuleDecl* module = nullptr;
    // An in-memory module (loadSource) is found by the path it was registered under.
    auto inMemory = m_byPath.find(relative);
    if (inMemory != m_byPath.end()) module = inMemory->second;
    for (size_t i = 0; module == nullptr && i < m_searchPath.size(); ++i) {
        fs::path candidate = m_searchPath[i] / relative;
        if (fs::is_regular_file(candidate)) module = loadFile(candidate);
    }
    m_byName.emplace(std::string(name), module);  // null is remembered too: one "not found" per name
    return module;
}

namespace {

/// The relative paths an import may name, in the order tried (see locate).
std::vector<std::string> importCandidates(const ModuleRequest& request) {
    std::vector<std::string> out;
    std::string name(request.name);
    if (request.isFileName) {
        if (!name.ends_with(".slang")) out.push_back(name + ".slang");
        out.push_back(name);
        return out;
    }
    std::replace(name.begin(), name.end(), '.', '/');
    std::string hyphenated = name;
    std::replace(hyphenated.begin(), hyphenated.end(), '_', '-');  // Slang's file-name rule for identifiers
    out.push_back(hyphenated + ".slang");
    if (hyphenated != name) out.push_back(name + ".slang");
    return out;
}

}  // namespace

ModuleLookup ModuleFinder::locate(const ModuleRequest& request) {
    std::vector<fs::path> folders;
    if (const SourceFile* importer = m_sources.fileOf(request.from))
        if (fs::path(importer->path).has_parent_path()) folders.push_back(fs::path(importer->path).parent_path());
    for (const fs::path& dir : m_searchPath)
        if (std::find(folders.begin(), folders.end(), dir) == folders.end()) folders.push_back(dir);
    std::string key = (folders.empty() ? std::string() : folders.front().string()) + '\n' +
                      (request.isFileName ? "\"" : "") + std::string(request.name);
    auto cached = m_located.find(key);
    if (cached != m_located.end()) return cached->second;

    const std::vector<std::string> candidates = importCandidates(request);
    ModuleLookup found;
    // An in-memory module (loadSource) is found by the path it was registered under.
    for (size_t c = 0; found.module == nullptr && c < candidates.size(); ++c) {
        auto inMemory = m_byPath.find(candidates[c]);
        if (inMemory != m_byPath.end()) found.module = inMemory->second;
    }
    bool absolute = request.isFileName && fs::path(std::string(request.name)).is_absolute();
    for (size_t f = 0; found.module == nullptr && f < (absolute ? 1 : folders.size()); ++f)
        for (size_t c = 0; found.module == nullptr && c < candidates.size(); ++c) {
            fs::path candidate = absolute ? fs::path(candidates[c]) : folders[f] / candidates[c];
            if (fs::is_regular_file(candidate)) found.module = loadFile(candidate);
        }
    if (found.module == nullptr) {
        std::string tried, searched;
        for (const std::string& c : candidates) tried += (tried.empty() ? "'" : ", '") + c + "'";
        for (const fs::path& f : folders) searched += (searched.empty() ? "'" : ", '") + (f.empty() ? "." : f.string()) + "'";
        found.searched = "looked for " + tried + (absolute ? "" : " in " + (searched.empty() ? "no folder" : searched));
    }
    m_located.emplace(std::move(key), found);
    return found;
}

ast::ModuleDecl* ModuleFinder::loadPart(std::string_view path, SourceLoc from) {
    std::vector<fs::path> candidates;
    if (const SourceFile* includer = m_sources.fileOf(from))
        candidates.push_back(fs::path(includer->path).parent_path() / path);
    for (const fs::path& dir : m_searchPath) candidates.push_back(dir / path);
    for (const fs::path& candidate : candidates) {
        if (!fs::is_regular_file(candidate)) continue;
        // The same file reached by two spellings is one part (the checker collects each part once).
        std::string key = canonicalKey(candidate);
        auto cached = m_parts.find(key);
        if (cached != m_parts.end()) return cached->second;
        // A module's own primary file (`__include m;` in m.slang): the module itself, not a second copy.
        auto module = m_byPath.find(key);
        if (module != m_byPath.end()) return module->second;
        ast::ModuleDecl* part = parseFile(candidate);
        m_parts.emplace(key, part);
        return part;
    }
    return nullptr;
}

ast::ModuleDecl* ModuleFinder::loadFile(const fs::path& path) {
    // `import noise;` and `import modules.noise;` may name one file: it is one module, parsed once.
    std::string key = canonicalKey(path);
    auto same = m_byPath.find(key);
    if (same != m_byPath.end()) return same->second;
    ast::ModuleDecl* module = parseFile(path);
    return remember(key, module);
}

ast::ModuleDecl* ModuleFinder::loadSource(std::string_view path, std::string_view source) {
    auto same = m_byPath.find(path);
    if (same != m_byPath.end()) return same->second;
    FileId file = m_sources.addFile(std::string(path), std::string(source));
    return remember(std::string(path), parseTokens(file));
}

std::vector<ast::ModuleDecl*> ModuleFinder::filesOf(ast::ModuleDecl& module) {
    std::vector<ast::ModuleDecl*> files{&module};
    for (size_t i = 0; i < files.size(); ++i)
        for (ast::Decl* m : files[i]->members) {
            auto* inc = m->as<ast::IncludeDecl>();
            if (!inc) continue;
            ast::ModuleDecl* part = nullptr;
            for (const std::string& path : includePathCandidates(*inc))
                if (part == nullptr) part = loadPart(path, inc->span.begin);
            if (part && std::find(files.begin(), files.end(), part) == files.end()) files.push_back(part);
        }
    return files;
}

std::vector<ast::ModuleDecl*> ModuleFinder::dependencyOrder(ast::ModuleDecl& root) {
    std::vector<ast::ModuleDecl*> order;
    std::set<const ast::ModuleDecl*> seen;
    std::function<void(ast::ModuleDecl*)> visit = [&](ast::ModuleDecl* module) {
        if (!module || !seen.insert(module).second) return;
        std::vector<ast::ModuleDecl*> files = filesOf(*module);
        for (ast::ModuleDecl* file : files)
            for (ast::Decl* m : file->members)
                if (auto* imp = m->as<ast::ImportDecl>()) {
                    std::string name = moduleReferenceName(*imp);
                    visit(locate(ModuleRequest{name, !imp->fileName.empty(), imp->span.begin}).module);
                }
        order.insert(order.end(), files.begin(), files.end());
    };
    visit(&root);
    return order;
}

bool ModuleFinder::isPart(const ast::ModuleDecl* file) const {
    return std::find(m_moduleOrder.begin(), m_moduleOrder.end(), file) == m_moduleOrder.end();
}

ast::ModuleDecl* ModuleFinder::remember(const std::string& canonicalPath, ast::ModuleDecl* module) {
    m_byPath.emplace(canonicalPath, module);
    if (module) m_moduleOrder.push_back(module);
    return module;
}

ast::ModuleDecl* ModuleFinder::parseFile(const fs::path& path) {
    auto file = m_sources.loadFile(path.string());
    if (!file.ok()) return nullptr;
    return parseTokens(file.value());
}

ast::ModuleDecl* ModuleFinder::parseTokens(FileId file) {
    Preprocessor preprocessor(m_sources, m_diagnostics, m_options);
    m_tokens.push_back(std::make_unique<std::vector<Token>>(preprocessor.preprocess(file)));
    ast::ModuleDecl* module = Parser(*m_tokens.back(), m_sources, m_diagnostics, m_context).parseModule();
    if (module) m_loadOrder.push_back(module);
    return module;
}

}  // namespace facet::compiler
