#pragma once
// Everything of the AST: node classes, the owning context, traversal and the printer.
#include "facet/compiler/ast/AstContext.h"
#include "facet/compiler/ast/AstPrinter.h"
#include "facet/compiler/ast/AstWalk.h"
#include "facet/compiler/ast/Decl.h"
#include "facet/compiler/ast/Expr.h"
#include "facet/compiler/ast/Modifiers.h"
#include "facet/compiler/ast/Node.h"
#include "facet/compiler/ast/Stmt.h"
