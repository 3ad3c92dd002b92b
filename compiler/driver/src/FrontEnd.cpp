#include "FrontEnd.h"

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/Parser.h"
#include "facet/compiler/Preprocessor.h"
#include "facet/compiler/ast/AstPrinter.h"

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
        if (options.emit == EmitKind::Ast) result.output = printAst(*module);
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
