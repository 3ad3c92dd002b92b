// Session: loading modules, finding entry points and types, block layouts. Compiling programs is in
// ProgramCompiler.cpp.
#include <filesystem>
#include <algorithm>
#include <functional>
#include <set>
#include <utility>

#include "DefaultMatrixLayout.h"
#include "SessionImpl.h"
#include "facet/compiler/ast/Decl.h"
#include "facet/compiler/ast/Expr.h"
#include "facet/compiler/ir/IrPrinter.h"
#include "facet/compiler/ir/IrValidator.h"
#include "facet/compiler/layout/TypeLayout.h"
#include "facet/compiler/lower/LowerToIr.h"

namespace facet::compiler {

namespace fs = std::filesystem;

const char* targetName(Target target) {
    switch (target) {
        case Target::Spirv: return "spirv";
        case Target::GlslVulkan: return "glsl-vk";
        case Target::GlslOpenGL: return "glsl-gl";
    }
    return "?";
}

std::string TypeRef::name() const { return type ? ast::typeName(type) : "<none>"; }

namespace {

const ast::Attribute* findAttribute(const ast::Decl& decl, std::string_view name) {
    for (const ast::Attribute* a : decl.attributes)
        if (a->name.text() == name) return a;
    return nullptr;
}

/// The stage a [shader("...")] attribute names; false when there is none (or it names no stage we have).
bool shaderStageOf(const ast::Decl& decl, Stage& stage) {
    if (findAttribute(decl, "numthreads")) {
        stage = Stage::Compute;
        return true;
    }
    const ast::Attribute* shader = findAttribute(decl, "shader");
    if (!shader || shader->args.size() != 1) return false;
    auto* s = shader->args[0]->as<ast::StringLiteralExpr>();
    if (!s || s->pieces.size() != 1) return false;
    std::string_view text = s->pieces[0];  // the literal's source text, quotes included
    if (text.size() < 2 || text.front() != '"' || text.back() != '"') return false;
    return parseShaderStage(text.substr(1, text.size() - 2), stage);
}

/// An entry point of `module` (the module whose globals the program binds), whichever of its files or imports
/// declares the function.
EntryPointRef entryRef(const Module& module, ast::FuncDecl& func, Stage stage) {
    EntryPointRef ref;
    ref.module = &module;
    ref.decl = &func;
    ref.stage = stage;
    ref.name = std::string(func.name.text());
    ref.genericParameterCount = func.generics ? func.generics->params.size() : 0;
    return ref;
}

/// `"` and `\` cannot appear in an import string; paths with them are not importable by a type query.
bool quotable(const std::string& path) { return path.find_first_of("\"\\\n") == std::string::npos; }

}  // namespace

Session::Impl::Impl(SessionDesc d) : desc(std::move(d)) {
    preprocessorOptions.includePaths = desc.searchPaths;
    preprocessorOptions.defines = desc.defines;
    WarningControl control;
    control.allAsErrors = desc.warnings.allAsErrors;
    for (int code : desc.warnings.asErrors) control.asErrors.push_back(uint16_t(code));
    for (int code : desc.warnings.disabled) control.disabled.push_back(uint16_t(code));
    diagnostics.setWarningControl(std::move(control));
    std::vector<fs::path> searchPath(desc.searchPaths.begin(), desc.searchPaths.end());
    finder = std::make_unique<ModuleFinder>(sources, diagnostics, context, preprocessorOptions, std::move(searchPath));
    checker = std::make_unique<SemanticChecker>(context, sources, diagnostics);
    checker->setModuleLoader([this](std::string_view name) { return finder->load(name); });
    checker->setModuleLocator([this](const ModuleRequest& request) { return finder->locate(request); });
    checker->setIncludeLoader([this](std::string_view path, SourceLoc from) { return finder->loadPart(path, from); });
}

std::string Session::Impl::takeDiagnostics() {
    std::string text = formatDiagnostics(sources, diagnostics);
    diagnostics.clear();
    return text;
}

Error Session::Impl::failure(const std::string& fallback) {
    std::string text = takeDiagnostics();
    return makeError(text.empty() ? fallback : text);
}

void Session::Impl::keepWarnings() { warnings += takeDiagnostics(); }

Result<Module*> Session::Impl::adopt(ast::ModuleDecl* decl, const std::string& path) {
    if (decl == nullptr) return failure("cannot load module '" + path + "'");
    checker->checkModule(*decl);
    if (diagnostics.hasErrors()) return failure("module '" + path + "' has errors");
    keepWarnings();  // warnings of a module that checks are not the caller's failure, but facetc prints them
    auto known = moduleOf.find(decl);
    if (known != moduleOf.end()) return known->second;
    auto module = std::make_unique<Module>();
    module->m_path = path;
    module->m_name = fs::path(path).stem().string();
    module->m_decl = decl;
    Module* result = module.get();
    moduleOf[decl] = result;
    modules.push_back(std::move(module));
    return result;
}

std::vector<ast::ModuleDecl*> Session::Impl::programFiles(const ast::ModuleDecl& module) {
    return finder->dependencyOrder(const_cast<ast::ModuleDecl&>(module));
}

std::vector<ast::ModuleDecl*> Session::Impl::entrySearchOrder(const Module& module) {
    // The module's own files first, then what it imports (a program may name an imported module's function as
    // its entry point, as facetc always allowed); the program's globals are the module's and its imports' anyway.
    std::vector<ast::ModuleDecl*> files = finder->filesOf(*module.decl());
    for (ast::ModuleDecl* dep : programFiles(*module.decl()))
        if (std::find(files.begin(), files.end(), dep) == files.end()) files.push_back(dep);
    return files;
}

std::vector<ast::ModuleDecl*> Session::Impl::programSources() const {
    std::vector<ast::ModuleDecl*> files;
    for (ast::ModuleDecl* file : finder->loaded())
        if (!typeQueries.count(file)) files.push_back(file);
    return files;
}

Result<const ir::Module*> Session::Impl::loweredIr() {
    // Keyed by the sources themselves: a type query or a module loaded twice does not lower everything again.
    std::vector<ast::ModuleDecl*> files = programSources();
    std::string key;
    for (ast::ModuleDecl* file : files) {
        const SourceFile* source = sources.fileOf(file->span.begin);
        if (!source) {
            key += "?";
        } else {
            // A file's text never changes once loaded: its hash is computed once, not at every compile.
            auto [at, added] = sourceHashes.try_emplace(source->id, 0);
            if (added) at->second = std::hash<std::string>{}(source->contents);
            key += source->path + "#" + std::to_string(at->second);
        }
        key += "\n";
    }
    if (lowered && key == loweredKey) return lowered.get();
    lowered = lowerToIr(files, *checker, diagnostics);
    if (lowered) applyDefaultMatrixLayout(*lowered, layoutMatrixLayout(desc.defaultMatrixLayout));
    loweredKey = key;
    uses.reset();
    if (diagnostics.hasErrors()) {
        lowered.reset();
        loweredKey.clear();
        return failure("lowering to IR failed");
    }
    keepWarnings();
    return lowered.get();
}

std::string Session::Impl::typeKey(const ast::Type* type) const {
    std::string key = ast::typeName(const_cast<ast::Type*>(type));
    // Every declaration the type mentions, by file and offset: the spelling alone does not tell two modules'
    // `Material` apart.
    std::vector<const ast::Type*> pending{type};
    while (!pending.empty()) {
        const ast::Type* t = pending.back();
        pending.pop_back();
        if (!t) continue;
        if (t->decl) {
            const SourceFile* file = sources.fileOf(t->decl->span.begin);
            key += "|" + (file ? file->path : std::string("?")) + "@" +
                   std::to_string(file ? t->decl->span.begin.raw - file->base : 0);
        }
        pending.push_back(t->element);
        pending.push_back(t->base);
        for (const ast::GenericArg& arg : t->args) pending.push_back(arg.type);
    }
    return key;
}

Session::Session(SessionDesc desc) : m_impl(std::make_unique<Impl>(std::move(desc))) {}
Session::~Session() = default;

Result<Module*> Session::loadModuleFromFile(const std::string& path) {
    if (!fs::is_regular_file(path))
        return makeError(path + ": error " + diagCodeName(DiagCode::CannotOpenFile) + ": cannot open '" + path + "'");
    // A module's own folder is searched for its imports before the session's search paths (Slang's order).
    m_impl->finder->addFileFolder(fs::path(path).parent_path());
    return m_impl->adopt(m_impl->finder->loadFile(path), path);
}

Result<Module*> Session::loadModule(std::string_view name) {
    // Slang's loadModule takes a module name (`a.b`, underscores for hyphens) or a file's path.
    bool isPath = name.find('/') != std::string_view::npos || name.ends_with(".slang");
    ModuleLookup found = m_impl->finder->locate(ModuleRequest{name, isPath, SourceLoc{}});
    if (found.module == nullptr)
        return makeError("error " + diagCodeName(DiagCode::ModuleNotFound) + ": cannot find module '" + std::string(name) +
                         "' (" + found.searched + ")");
    return m_impl->adopt(found.module, std::string(name));
}

Result<Module*> Session::loadModuleFromSource(std::string_view path, std::string_view source) {
    return m_impl->adopt(m_impl->finder->loadSource(path, source), std::string(path));
}

namespace {

/// `Type::main`, `ns::Type.main` -> `Type.main`, `ns.Type.main`: the one spelling entry point names use.
std::string dottedName(std::string_view name) {
    std::string out;
    for (size_t i = 0; i < name.size(); ++i) {
        if (name[i] == ':' && i + 1 < name.size() && name[i + 1] == ':') {
            out += '.';
            ++i;
        } else {
            out += name[i];
        }
    }
    return out;
}

/// The functions that can be entry points, with their qualified names: module-level functions, functions of
/// namespaces, and static methods of structs (Slang's `-entry Type.main`), each with a body.
void collectCallables(const ast::ContainerDecl& container, const std::string& prefix, bool inType,
                      std::vector<std::pair<std::string, ast::FuncDecl*>>& out) {
    for (ast::Decl* m : container.members) {
        if (auto* func = m->as<ast::FuncDecl>()) {
            if (func->body && (!inType || func->modifiers.has(ast::ModifierKind::Static)))
                out.push_back({prefix + std::string(func->name.text()), func});
        } else if (auto* ns = m->as<ast::NamespaceDecl>()) {
            collectCallables(*ns, prefix + std::string(ns->name.text()) + ".", false, out);
        } else if (auto* type = m->as<ast::StructDecl>(); type && !type->generics) {
            collectCallables(*type, prefix + std::string(type->name.text()) + ".", true, out);
        }
    }
}

}  // namespace

std::vector<EntryPointRef> Session::entryPoints(const Module& module) const {
    std::vector<EntryPointRef> entries;
    for (ast::ModuleDecl* file : m_impl->finder->filesOf(*module.decl())) {
        std::vector<std::pair<std::string, ast::FuncDecl*>> callables;
        collectCallables(*file, "", false, callables);
        for (auto& [name, func] : callables) {
            Stage stage;
            if (!shaderStageOf(*func, stage)) continue;
            EntryPointRef ref = entryRef(module, *func, stage);
            ref.name = name;  // `Kernels.fill` for a static method
            entries.push_back(ref);
        }
    }
    return entries;
}

Result<EntryPointRef> Session::findEntryPoint(const Module& module, std::string_view name, Stage stage) {
    const std::string wanted = dottedName(name);
    for (ast::ModuleDecl* file : m_impl->entrySearchOrder(module)) {
        std::vector<std::pair<std::string, ast::FuncDecl*>> callables;
        collectCallables(*file, "", false, callables);
        for (auto& [qualified, func] : callables) {
            if (qualified != wanted) continue;
            EntryPointRef ref = entryRef(module, *func, stage);
            ref.name = qualified;
            return ref;
        }
    }
    return makeError(module.path() + ": error " + diagCodeName(DiagCode::NoSuchEntryPoint) + ": module '" +
                     module.name() + "' has no function named '" + std::string(name) + "'");
}

Result<EntryPointRef> Session::findEntryPoint(const Module& module, std::string_view name) {
    const std::string wanted = dottedName(name);
    for (ast::ModuleDecl* file : m_impl->entrySearchOrder(module)) {
        std::vector<std::pair<std::string, ast::FuncDecl*>> callables;
        collectCallables(*file, "", false, callables);
        for (auto& [qualified, func] : callables) {
            Stage stage;
            if (qualified != wanted || !shaderStageOf(*func, stage)) continue;
            EntryPointRef ref = entryRef(module, *func, stage);
            ref.name = qualified;
            return ref;
        }
    }
    return makeError(module.path() + ": error " + diagCodeName(DiagCode::NoSuchEntryPoint) + ": module '" +
                     module.name() + "' has no entry point named '" + std::string(name) +
                     "' (a function with [shader(\"...\")] or [numthreads]; give -stage for another function)");
}

Result<TypeRef> Session::findType(const Module& module, std::string_view typeExpression) {
    const std::string cacheKey = module.path() + "\n" + std::string(typeExpression);
    auto known = m_impl->typesByExpression.find(cacheKey);
    if (known != m_impl->typesByExpression.end()) return known->second;
    // The expression is checked as an alias in a small module of its own that imports `module` and everything
    // it imports, so names resolve as they do inside it and a bad name is reported with a location. The query
    // module is not a program source: lowering never sees it.
    std::string text;
    for (ast::ModuleDecl* dep : m_impl->programFiles(*module.decl())) {
        if (m_impl->finder->isPart(dep)) continue;  // parts are reached through their module
        const SourceFile* file = m_impl->sources.fileOf(dep->span.begin);
        if (!file) continue;
        // Files on disk by absolute path (the query's folder is not theirs); in-memory modules by the path
        // they were registered under, which is how the module finder knows them.
        std::string path = fs::is_regular_file(file->path) ? fs::absolute(file->path).string() : file->path;
        if (quotable(path)) text += "import \"" + path + "\";\n";
    }
    // The expression alone on line 2, the imports after it: a problem in it is reported at its own column, in a
    // source named after it.
    text = "typealias __facet_type_query =\n" + std::string(typeExpression) + "\n;\n" + text;
    std::string name = "<type '" + std::string(typeExpression) + "' in " + module.name() + ">";
    ast::ModuleDecl* query = m_impl->finder->loadSource(name, text);
    if (!query) return m_impl->failure("cannot parse the type '" + std::string(typeExpression) + "'");
    m_impl->typeQueries.insert(query);
    m_impl->checker->ignoreAccessIn(*query);  // names resolve as inside the module: its internal types too
    m_impl->checker->checkModule(*query);
    if (m_impl->diagnostics.hasErrors()) return m_impl->failure("unknown type '" + std::string(typeExpression) + "'");
    m_impl->keepWarnings();
    for (ast::Decl* d : query->members) {
        if (!d->is<ast::TypeAliasDecl>() || !d->checked || !d->checked->type) continue;
        ast::Type* type = d->checked->type;
        if (type->kind == ast::TypeKind::TypeOf) type = type->element;
        TypeRef result{m_impl->checker->normalize(type)};
        m_impl->typesByExpression.emplace(cacheKey, result);
        return result;
    }
    return m_impl->failure("'" + std::string(typeExpression) + "' is not a type");
}

Result<TypeRef> Session::specializeType(const Module& module, std::string_view genericName,
                                        const std::vector<SpecializationArg>& args) {
    std::string expression(genericName);
    expression += "<";
    for (size_t i = 0; i < args.size(); ++i) {
        if (i) expression += ", ";
        expression += args[i].isValue ? std::to_string(args[i].value) : args[i].type.name();
    }
    expression += ">";
    return findType(module, expression);
}

Result<const layout::BlockBindingLayout*> Session::parameterBlockLayout(TypeRef type) {
    if (!type) return makeError("parameterBlockLayout: no type");
    const layout::TextureSamplerUses& uses = m_impl->textureSamplerUses();
    std::string key = m_impl->typeKey(type.type);
    // The GL pairing depends on the (texture, sampler) pairs the loaded code uses: part of the key, so a
    // layout fetched before more code was loaded stays what it was, and one fetched after reflects the new uses.
    for (const layout::TextureSamplerUse& use : uses)
        key += "\n" + (use.owner ? m_impl->typeKey(use.owner) : std::string("$Globals")) + ":" + use.texture + "[" +
               std::to_string(use.textureElement) + "]," + use.sampler + "[" + std::to_string(use.samplerElement) + "]";
    auto cached = m_impl->blockLayouts.find(key);
    if (cached != m_impl->blockLayouts.end()) return cached->second.get();
    layout::TypeLayoutBuilder builder(*m_impl->checker, layout::LayoutOptions{layoutMatrixLayout(m_impl->desc.defaultMatrixLayout)});
    auto block = layout::layoutParameterBlock(type.type, builder, uses);
    if (!block.ok()) return makeError(block.message());
    auto stored = std::make_unique<layout::BlockBindingLayout>(std::move(block.value()));
    const layout::BlockBindingLayout* result = stored.get();
    m_impl->blockLayouts.emplace(std::move(key), std::move(stored));
    return result;
}

Result<std::string> Session::loweredIrText() {
    auto lowered = m_impl->loweredIr();
    if (!lowered.ok()) return lowered.error();
    for (const std::string& problem : ir::validateModule(*lowered.value(), {}))
        m_impl->diagnostics.report(DiagCode::InternalError, SourceSpan{}, "invalid IR after lowering: " + problem);
    if (m_impl->diagnostics.hasErrors()) return m_impl->failure("invalid IR after lowering");
    return ir::printModule(*lowered.value());
}

std::string Session::takeWarnings() {
    m_impl->keepWarnings();
    return std::exchange(m_impl->warnings, std::string());
}

std::vector<std::string> Session::sourceFiles() const {
    std::vector<std::string> files;
    for (size_t id = 0; id < m_impl->sources.fileCount(); ++id) {
        const SourceFile& file = m_impl->sources.file(FileId(id));
        if (file.fromDisk) files.push_back(file.path);
    }
    return files;
}

}  // namespace facet::compiler
