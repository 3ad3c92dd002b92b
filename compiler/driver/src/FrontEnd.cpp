#include "FrontEnd.h"

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/Parser.h"
#include "facet/compiler/Preprocessor.h"
#include "facet/compiler/ast/AstPrinter.h"
#include "facet/compiler/ir/IrPrinter.h"
#include "facet/compiler/ir/IrValidator.h"
#include "facet/compiler/lower/LowerToIr.h"
#include "facet/compiler/passes/Specialize.h"
#include "facet/compiler/sema/SemanticChecker.h"

#include <filesystem>
#include <map>

namespace facet::compiler::driver {

namespace {

std::string printTokens(const SourceManager& sources, const std::vector<Token>& tokens) {
    std::string out;
    for (const Token& token : tokens) {
        if (token.is(TokenKind::EndOfFile)) break;
        PresumedLoc where = sources.presume(token.loc);
        out += std::to_string(where.line) + ":" + std::to_string(where.column) + " " +
               std::string(tokenKindName(token.kind)) + " " + std::string(token.text) + "\n";
    }
    return out;
}

/// The token stream as text: a line break where a source line started, single spaces elsewhere.
std::string printPreprocessed(const std::vector<Token>& tokens) {
    std::string out;
    for (const Token& token : tokens) {
        if (token.is(TokenKind::EndOfFile)) break;
        if (!out.empty()) out += token.atStartOfLine() ? "\n" : " ";
        out += token.text;
    }
    if (!out.empty()) out += "\n";
    return out;
}

/// `import a.b;` -> a/b.slang, looked up next to the main file, then in each -I folder (Slang's rule for
/// dotted module names); `__include "part.slang";` next to the including file, then the same folders. Each
/// file is preprocessed and parsed once into the shared AST context.
class ModuleFinder {
public:
    ModuleFinder(SourceManager& sources, DiagnosticSink& diagnostics, ast::AstContext& context,
                 const PreprocessorOptions& preprocessorOptions, const std::string& mainFile)
        : m_sources(sources), m_diagnostics(diagnostics), m_context(context), m_options(preprocessorOptions) {
        m_searchPath.push_back(std::filesystem::path(mainFile).parent_path());
        for (const std::string& dir : preprocessorOptions.includePaths) m_searchPath.emplace_back(dir);
    }

    ast::ModuleDecl* load(std::string_view name) {
        auto cached = m_modules.find(std::string(name));
        if (cached != m_modules.end()) return cached->second;
        std::string relative(name);
        if (relative.find(".slang") == std::string::npos) {
            for (char& c : relative)
                if (c == '.') c = '/';
            relative += ".slang";
        }
        ast::ModuleDecl* module = nullptr;
        for (const std::filesystem::path& dir : m_searchPath) {
            std::filesystem::path candidate = dir / relative;
            if (!std::filesystem::is_regular_file(candidate)) continue;
            // `import noise;` and `import modules.noise;` may name one file: it is one module, parsed once.
            std::string key = std::filesystem::weakly_canonical(candidate).string();
            auto same = m_byPath.find(key);
            module = same != m_byPath.end() ? same->second : parseFile(candidate);
            m_byPath.emplace(key, module);
            break;
        }
        m_modules.emplace(std::string(name), module);  // null is remembered too: one "not found" per name
        return module;
    }

    /// `__include "path";`: the file next to the including one, then in the search path (as #include).
    ast::ModuleDecl* loadPart(std::string_view path, SourceLoc from) {
        std::vector<std::filesystem::path> candidates;
        if (const SourceFile* includer = m_sources.fileOf(from))
            candidates.push_back(std::filesystem::path(includer->path).parent_path() / path);
        for (const std::filesystem::path& dir : m_searchPath) candidates.push_back(dir / path);
        for (const std::filesystem::path& candidate : candidates) {
            if (!std::filesystem::is_regular_file(candidate)) continue;
            // The same file reached by two spellings is one part (the checker collects each part once).
            std::string key = std::filesystem::weakly_canonical(candidate).string();
            auto cached = m_parts.find(key);
            if (cached != m_parts.end()) return cached->second;
            ast::ModuleDecl* part = parseFile(candidate);
            m_parts.emplace(key, part);
            return part;
        }
        return nullptr;
    }

    /// Every module and module file parsed so far (imports and `__include`d parts), in load order.
    const std::vector<ast::ModuleDecl*>& loaded() const { return m_loadOrder; }

private:
    ast::ModuleDecl* parseFile(const std::filesystem::path& path) {
        auto file = m_sources.loadFile(path.string());
        if (!file.ok()) return nullptr;
        Preprocessor preprocessor(m_sources, m_diagnostics, m_options);
        m_tokens.push_back(std::make_unique<std::vector<Token>>(preprocessor.preprocess(file.value())));
        ast::ModuleDecl* module = Parser(*m_tokens.back(), m_sources, m_diagnostics, m_context).parseModule();
        if (module) m_loadOrder.push_back(module);
        return module;
    }

    SourceManager& m_sources;
    DiagnosticSink& m_diagnostics;
    ast::AstContext& m_context;
    PreprocessorOptions m_options;
    std::vector<std::filesystem::path> m_searchPath;
    std::map<std::string, ast::ModuleDecl*> m_modules;
    std::map<std::string, ast::ModuleDecl*> m_parts;   // by canonical path
    std::map<std::string, ast::ModuleDecl*> m_byPath;  // imported modules by canonical path
    std::vector<ast::ModuleDecl*> m_loadOrder;
    std::vector<std::unique_ptr<std::vector<Token>>> m_tokens;  // the ASTs view their token texts' storage
};

std::string specializationArgName(size_t index) { return "__facet_specialize_arg" + std::to_string(index); }

/// The -specialize arguments, read back from the declarations added for them.
std::vector<ast::GenericArg> specializationArgs(const ast::ModuleDecl& module, size_t count) {
    std::vector<ast::GenericArg> args(count);
    for (ast::Decl* d : module.members) {
        for (size_t i = 0; i < count; ++i) {
            if (d->name.text() != specializationArgName(i) || !d->checked) continue;
            if (d->is<ast::TypeAliasDecl>()) {
                args[i].type = d->checked->type;
                if (args[i].type && args[i].type->kind == ast::TypeKind::TypeOf) args[i].type = args[i].type->element;
            } else {
                args[i].value = d->checked->value;
            }
        }
    }
    return args;
}

/// --emit=ir: the lowered module, or with -entry the specialized kernel of each entry point.
std::string emitIr(const Options& options, std::vector<ast::ModuleDecl*> modules, ast::ModuleDecl& main,
                   SemanticChecker& checker, DiagnosticSink& diagnostics) {
    modules.push_back(&main);  // imports first, the main module last
    std::unique_ptr<ir::Module> lowered = lowerToIr(modules, checker, diagnostics);
    auto validate = [&](const ir::Module& module, bool specialized, const std::string& what) {
        ir::ValidateOptions check;
        check.requireSpecialized = specialized;
        for (const std::string& problem : ir::validateModule(module, check))
            diagnostics.report(DiagCode::InternalError, SourceSpan{}, "invalid IR after " + what + ": " + problem);
    };
    validate(*lowered, false, "lowering");
    if (options.entryPoints.empty() || diagnostics.hasErrors()) return ir::printModule(*lowered);
    std::string out;
    const std::vector<ast::GenericArg> args = specializationArgs(main, options.specializationArguments.size());
    for (const EntryPointRequest& request : options.entryPoints) {
        ir::Function* entry = lowered->findFunction(request.name);
        if (!entry) {
            diagnostics.report(DiagCode::InternalError, SourceSpan{}, "no entry point named '" + request.name + "'");
            continue;
        }
        auto kernel = specializeEntryPoint(*lowered, *entry, entry->generics.empty() ? std::vector<ast::GenericArg>{} : args,
                                           checker, diagnostics);
        if (!kernel.ok()) continue;
        validate(*kernel.value(), true, "specialization");
        out += "// kernel " + request.name + "\n" + ir::printModule(*kernel.value());
    }
    return out;
}

}  // namespace

FrontEndResult runFrontEnd(const Options& options) {
    FrontEndResult result;
    SourceManager sources;
    DiagnosticSink diagnostics;
    auto file = sources.loadFile(options.inputFile);
    if (!file.ok()) {
        result.diagnostics = options.inputFile + ": error " + diagCodeName(DiagCode::CannotOpenFile) + ": " +
                             file.message() + "\n";
        return result;
    }
    PreprocessorOptions preprocessorOptions;
    preprocessorOptions.includePaths = options.includePaths;
    preprocessorOptions.defines = options.defines;
    Preprocessor preprocessor(sources, diagnostics, preprocessorOptions);
    std::vector<Token> tokens = preprocessor.preprocess(file.value());
    if (options.emit == EmitKind::Tokens) result.output = printTokens(sources, tokens);
    if (options.emit == EmitKind::Preprocessed) result.output = printPreprocessed(tokens);

    // -specialize: each argument becomes a declaration after the main module's own, so the checker resolves
    // it in the module's scope and reports a bad one with a location ("<-specialize>:1:20").
    const std::vector<std::string>& specialize = options.specializationArguments;
    if (!specialize.empty()) {
        std::string text;
        for (size_t i = 0; i < specialize.size(); ++i) {
            const std::string& arg = specialize[i];
            const bool isInteger = !arg.empty() && arg.find_first_not_of("0123456789") == std::string::npos;
            text += isInteger ? "static const int " + specializationArgName(i) + " = " + arg + ";\n"
                              : "typealias " + specializationArgName(i) + " = " + arg + ";\n";
        }
        FileId argsFile = sources.addFile("<-specialize>", text);
        Preprocessor argsPreprocessor(sources, diagnostics, preprocessorOptions);
        std::vector<Token> argTokens = argsPreprocessor.preprocess(argsFile);
        tokens.pop_back();  // the main file's end: the arguments follow its declarations
        tokens.insert(tokens.end(), argTokens.begin(), argTokens.end());
    }

    ast::AstContext context;
    if (options.emit == EmitKind::None || options.emit == EmitKind::Ast || options.emit == EmitKind::Ir) {
        ast::ModuleDecl* module = Parser(tokens, sources, diagnostics, context).parseModule();
        ModuleFinder modules(sources, diagnostics, context, preprocessorOptions, options.inputFile);
        SemanticChecker checker(context, sources, diagnostics);
        checker.setModuleLoader([&modules](std::string_view name) { return modules.load(name); });
        checker.setIncludeLoader([&modules](std::string_view path, SourceLoc from) { return modules.loadPart(path, from); });
        checker.checkModule(*module);
        if (options.emit == EmitKind::Ast) {
            ast::AstPrintOptions print;
            print.typePrinter = [](const ast::Type& type) { return ast::typeName(&type); };
            result.output = printAst(*module, print);
        }
        if (options.emit == EmitKind::Ir && !diagnostics.hasErrors()) result.output = emitIr(options, modules.loaded(), *module, checker, diagnostics);
    }
    if (options.target && !diagnostics.hasErrors()) {
        diagnostics.report(DiagCode::NotAvailableYet, SourceSpan{},
                           "code generation (-target) is not implemented yet: this facetc checks sources only");
    }
    result.diagnostics = formatDiagnostics(sources, diagnostics);
    result.succeeded = !diagnostics.hasErrors();
    return result;
}

}  // namespace facet::compiler::driver
