#pragma once
// The IR as text (`facetc --emit=ir`), for golden tests and for reading what lowering and specialization did.
// Expressions print as prefix forms (`(+ %a (convert float %i))`), statements one per line, indented.
#include <string>

#include "facet/compiler/ir/Ir.h"

namespace facet::compiler::ir {

std::string printModule(const Module& module);
std::string printFunction(const Function& function);
std::string printExpr(const Expr& expr, const Function* function);

}  // namespace facet::compiler::ir
