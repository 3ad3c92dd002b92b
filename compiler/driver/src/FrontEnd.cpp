#include "FrontEnd.h"


#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/Parser.h"
#include "facet/compiler/Preprocessor.h"
#include "facet/compiler/api/ModuleFinder.h"
#include "facet/compiler/ast/AstPrinter.h"
#include "facet/compiler/sema/SemanticChecker.h"

#include <filesystem>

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

}  // namespace

FrontEndResult runFrontEnd(const Options& options) {
    FrontEndResult result;
    const std::string& input = options.inputFiles.at(0);
    SourceManager sources;
    DiagnosticSink diagnostics;
    WarningControl warnings;
    warnings.allAsErrors = options.warningsAsErrors;
    for (int code : options.warningsAsErrorsCodes) warnings.asErrors.push_back(uint16_t(code));
    for (int code : options.disabledWarnings) warnings.disabled.push_back(uint16_t(code));
    diagnostics.setWarningControl(std::move(warnings));
    auto file = sources.loadFile(input);
    if (!file.ok()) {
        result.diagnostics = input + ": error " + diagCodeName(DiagCode::CannotOpenFile) + ": " + file.message() + "\n";
        return result;
    }
    PreprocessorOptions preprocessorOptions;
    preprocessorOptions.includePaths = options.includePaths;
    preprocessorOptions.defines = options.defines;
    Preprocessor preprocessor(sources, diagnostics, preprocessorOptions);
    std::vector<Token> tokens = preprocessor.preprocess(file.value());
    if (options.emit == EmitKind::Tokens) result.output = printTokens(sources, tokens);
    if (options.emit == EmitKind::Preprocessed) result.output = printPreprocessed(tokens);

    if (options.emit == EmitKind::Ast) {
        ast::AstContext context;
        ast::ModuleDecl* module = Parser(tokens, sources, diagnostics, context).parseModule();
        std::vector<std::filesystem::path> searchPath{std::filesystem::path(input).parent_path()};
        searchPath.insert(searchPath.end(), options.includePaths.begin(), options.includePaths.end());
        ModuleFinder modules(sources, diagnostics, context, preprocessorOptions, std::move(searchPath));
        SemanticChecker checker(context, sources, diagnostics);
        checker.setModuleLocator([&modules](const ModuleRequest& request) { return modules.locate(request); });
        checker.setIncludeLoader([&modules](std::string_view path, SourceLoc from) { return modules.loadPart(path, from); });
        checker.checkModule(*module);
        ast::AstPrintOptions print;
        print.typePrinter = [](const ast::Type& type) { return ast::typeName(&type); };
        result.output = printAst(*module, print);
    }
    result.diagnostics = formatDiagnostics(sources, diagnostics);
    result.succeeded = !diagnostics.hasErrors();
    return result;
}

}  // namespace facet::compiler::driver
