#include "FrontEnd.h"

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/Parser.h"
#include "facet/compiler/Preprocessor.h"
#include "facet/compiler/ast/AstPrinter.h"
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
/// dotted module names). Each module is preprocessed and parsed once into the shared AST context.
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
            auto file = m_sources.loadFile(candidate.string());
            if (!file.ok()) break;
            Preprocessor preprocessor(m_sources, m_diagnostics, m_options);
            m_tokens.push_back(std::make_unique<std::vector<Token>>(preprocessor.preprocess(file.value())));
            module = Parser(*m_tokens.back(), m_sources, m_diagnostics, m_context).parseModule();
            break;
        }
        m_modules.emplace(std::string(name), module);  // null is remembered too: one "not found" per name
        return module;
    }

private:
    SourceManager& m_sources;
    DiagnosticSink& m_diagnostics;
    ast::AstContext& m_context;
    PreprocessorOptions m_options;
    std::vector<std::filesystem::path> m_searchPath;
    std::map<std::string, ast::ModuleDecl*> m_modules;
    std::vector<std::unique_ptr<std::vector<Token>>> m_tokens;  // the ASTs view their token texts' storage
};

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

    ast::AstContext context;
    if (options.emit == EmitKind::None || options.emit == EmitKind::Ast) {
        ast::ModuleDecl* module = Parser(tokens, sources, diagnostics, context).parseModule();
        ModuleFinder modules(sources, diagnostics, context, preprocessorOptions, options.inputFile);
        SemanticChecker checker(context, sources, diagnostics);
        checker.setModuleLoader([&modules](std::string_view name) { return modules.load(name); });
        checker.checkModule(*module);
        if (options.emit == EmitKind::Ast) {
            ast::AstPrintOptions print;
            print.typePrinter = [](const ast::Type& type) { return ast::typeName(&type); };
            result.output = printAst(*module, print);
        }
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
