#pragma once
// Lowering: checked AST modules -> one IR module (facet/compiler/ir/Ir.h). After it, every function with a
// body is an IR function (member functions with an explicit `this`), every struct has its field list, every
// conformance its witness table, and generic code is still generic (specialization comes next). Constructs
// the back ends cannot express yet are reported as E0002 at their location, never lowered wrongly.
#include <memory>
#include <vector>

#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/ir/Ir.h"
#include "facet/compiler/sema/SemanticChecker.h"

namespace facet::compiler {

/// Lowers `modules` (checked by `checker`, imports before importers) into one IR module.
std::unique_ptr<ir::Module> lowerToIr(const std::vector<ast::ModuleDecl*>& modules, SemanticChecker& checker,
                                      DiagnosticSink& diagnostics);

}  // namespace facet::compiler
