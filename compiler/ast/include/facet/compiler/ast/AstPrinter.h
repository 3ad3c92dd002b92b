#pragma once
// The AST as text, one node per line, indented by depth (two spaces):
//   [role: ]Kind [name or operator] [flags] [modifiers] <line:col>[ : type][ => checked]
// Single-valued children are prefixed with their role (`type:`, `init:`, `body:` ...); list children are
// not, except where a list's meaning would be ambiguous (`base:`, `arg:`). Deeper than 100 levels, a line
// carries its depth in brackets (`[123] `) after the deepest indentation, so output stays linear in size.
// The output is deterministic; the golden tests and `facetc --emit=ast` use it. An expression's type is
// printed once the checker has set it (through typePrinter), so the same printer serves the checked AST.
#include <functional>
#include <string>

#include "facet/compiler/ast/Decl.h"

namespace facet::compiler::ast {

struct AstPrintOptions {
    /// How to print a checker type (e.g. "float3"); without it a set type prints as "<type>".
    std::function<std::string(const Type&)> typePrinter;
    /// How to print a declaration's checked form; nothing is printed for it without one.
    std::function<std::string(const DeclInfo&)> declInfoPrinter;
    /// Print `<line:col>` on every line (off for compact structural comparisons in tests).
    bool showLocations = true;
};

/// The AST below `node` (a whole module, or any node of it).
std::string printAst(const Node& node, const AstPrintOptions& options = {});

}  // namespace facet::compiler::ast

namespace facet::compiler {
using ast::printAst;
}  // namespace facet::compiler
