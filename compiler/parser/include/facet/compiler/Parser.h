#pragma once
// The parser: a token vector (the lexer's or the preprocessor's output, ending with EndOfFile) to one module's
// AST. It recovers from syntax errors (one diagnostic, then resynchronisation at `;`, `}` or the next
// declaration), so one run reports several, and always returns a module holding what it could parse.
// Nesting deeper than a limit (256 by default) is diagnosed instead of recursing further, so no input can
// overflow the stack. Names are resolved later: the parser decides between a declaration and an expression
// the way Slang does, from the shape of the tokens (speculating, and backtracking where needed), never from
// a symbol table.
#include <cstdint>
#include <memory>
#include <vector>

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/Token.h"
#include "facet/compiler/ast/AstContext.h"

namespace facet::compiler {

namespace detail {
class ParserImpl;
}

class Parser {
public:
    static constexpr uint32_t kDefaultMaxNestingDepth = 256;

    /// Parses `tokens` (kept by reference until parsing is done); nodes go into `context`, diagnostics into
    /// `diagnostics`. `sources` resolves locations; it and the token texts must outlive the AST.
    Parser(const std::vector<Token>& tokens, const SourceManager& sources, DiagnosticSink& diagnostics,
           ast::AstContext& context);
    ~Parser();
    Parser(const Parser&) = delete;
    Parser& operator=(const Parser&) = delete;

    /// How many expressions, statements and declarations may nest inside each other.
    void setMaxNestingDepth(uint32_t depth);

    /// The whole token vector as a module; never null.
    ast::ModuleDecl* parseModule();
    /// The token vector as one expression (for tools and tests); never null (an ErrorExpr on failure).
    ast::Expr* parseExpression();

private:
    std::unique_ptr<detail::ParserImpl> m_impl;
};

}  // namespace facet::compiler
