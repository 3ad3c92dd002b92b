#include "FrontEnd.h"

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/Lexer.h"

namespace facet::compiler::driver {

FrontEndResult runFrontEnd(const Options& options) {
    FrontEndResult result;
    SourceManager sources;
    DiagnosticSink diagnostics;
    auto file = sources.loadFile(options.inputFile);
    if (!file.ok()) {
        result.diagnostics = "facetc: error E0001: " + file.message() + "\n";
        return result;
    }
    std::vector<Token> tokens = Lexer(sources, file.value(), diagnostics).lexAll();
    if (options.emit == EmitKind::Tokens) {
        for (const Token& token : tokens) {
            if (token.is(TokenKind::EndOfFile)) break;
            PresumedLoc where = sources.presume(token.loc);
            result.output += std::to_string(where.line) + ":" + std::to_string(where.column) + " " +
                             std::string(tokenKindName(token.kind)) + " " + std::string(token.text) + "\n";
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
