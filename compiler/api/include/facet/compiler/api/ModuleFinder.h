#pragma once
// How modules are found and parsed, shared by the Session and facetc's front end: `import a.b;` -> a/b.slang
// looked up in the search path (the main file's folder first, then each -I folder: Slang's rule for dotted
// module names); `import "path.slang";` the same way (an absolute path is taken as is); `__include "part.slang";`
// next to the including file, then the search path. Each file is preprocessed and parsed once into the shared
// AST context; the same file reached by two spellings is one module.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/Preprocessor.h"
#include "facet/compiler/SourceManager.h"
#include "facet/compiler/ast/AstContext.h"
#include "facet/compiler/sema/SemanticChecker.h"

namespace facet::compiler {

class ModuleFinder {
public:
    /// `searchPath`: where `import` looks, in order (facetc: the main file's folder, then each -I folder).
    ModuleFinder(SourceManager& sources, DiagnosticSink& diagnostics, ast::AstContext& context,
                 const PreprocessorOptions& preprocessorOptions, std::vector<std::filesystem::path> searchPath);

    /// Appends a folder to the search path.
    void addSearchPath(const std::filesystem::path& dir);
    /// Adds the folder of a file loaded by path (Session::loadModuleFromFile) before the -I folders, after the
    /// folders of files loaded before it: Slang searches the importing file's folder first.
    void addFileFolder(const std::filesystem::path& dir);
    /// The module `import name;` names; null when no file matches (remembered: one lookup per name).
    ast::ModuleDecl* load(std::string_view name);
    /// The module an import names, searched as Slang does: the importing file's folder, then the search
    /// path; in each folder `import a.shader_toy;` tries a/shader-toy.slang then a/shader_toy.slang, and
    /// `import "dir/file";` dir/file.slang then dir/file. Not found: what was tried, for the error.
    ModuleLookup locate(const ModuleRequest& request);
    /// The file `__include "path";` at `from` names; null when there is none.
    ast::ModuleDecl* loadPart(std::string_view path, SourceLoc from);
    /// A module given by its file path (the file facetc or Session::loadModuleFromFile is asked for).
    ast::ModuleDecl* loadFile(const std::filesystem::path& path);
    /// A module from text in memory, registered under `path` so that `import "path";` finds it again.
    ast::ModuleDecl* loadSource(std::string_view path, std::string_view source);

    /// Every module and module part parsed so far, in load order.
    const std::vector<ast::ModuleDecl*>& loaded() const { return m_loadOrder; }
    /// The modules among them (not `__include`d parts), in load order.
    const std::vector<ast::ModuleDecl*>& modules() const { return m_moduleOrder; }
    /// `root` and every module it imports, transitively, imports before importers (depth first, in import
    /// order), each module followed by its `__include`d parts. This is the one order the program's
    /// parameters bind in and lowering takes, for facetc and the Session alike. Call after checking `root`.
    std::vector<ast::ModuleDecl*> dependencyOrder(ast::ModuleDecl& root);
    /// `module`'s own files: itself, then the parts its `__include`s name (theirs too), each once.
    std::vector<ast::ModuleDecl*> filesOf(ast::ModuleDecl& module);

    /// Whether a parsed file is a module part (`__include`d) rather than a module of its own.
    bool isPart(const ast::ModuleDecl* file) const;

private:
    ast::ModuleDecl* parseFile(const std::filesystem::path& path);
    ast::ModuleDecl* parseTokens(FileId file);
    ast::ModuleDecl* remember(const std::string& canonicalPath, ast::ModuleDecl* module);

    SourceManager& m_sources;
    DiagnosticSink& m_diagnostics;
    ast::AstContext& m_context;
    PreprocessorOptions m_options;
    std::vector<std::filesystem::path> m_searchPath;
    size_t m_fileFolders = 0;  // the first entries of m_searchPath that addFileFolder put there
    std::map<std::string, ast::ModuleDecl*, std::less<>> m_byName;
    std::map<std::string, ModuleLookup, std::less<>> m_located;  // by importing folder and request
    std::map<std::string, ast::ModuleDecl*, std::less<>> m_parts;   // by canonical path
    std::map<std::string, ast::ModuleDecl*, std::less<>> m_byPath;  // modules by canonical path
    std::vector<ast::ModuleDecl*> m_loadOrder;
    std::vector<ast::ModuleDecl*> m_moduleOrder;
    std::vector<std::unique_ptr<std::vector<Token>>> m_tokens;  // the ASTs view their token texts' storage
};

}  // namespace facet::compiler
