#pragma once
// Generic traversal: the direct children of any node, in source order. Passes that only need to reach every
// node (counting, finding, checking invariants) use this instead of a switch over every kind.
#include <functional>

#include "facet/compiler/ast/Decl.h"

namespace facet::compiler::ast {

/// Calls `visit` once for each non-null direct child of `node`, in source order, with the child's role in its
/// parent ("type", "init", "body" ...; empty for the elements of a plain list such as members or statements).
void forEachChildWithRole(const Node& node, const std::function<void(std::string_view role, const Node&)>& visit);

/// Calls `visit` once for each non-null direct child of `node`, in source order.
void forEachChild(Node& node, const std::function<void(Node&)>& visit);
void forEachChild(const Node& node, const std::function<void(const Node&)>& visit);

/// Calls `visit` for `node` and every node below it, parents before children (iteratively, so deep trees
/// do not grow the stack).
void walkPreorder(const Node& node, const std::function<void(const Node&)>& visit);

}  // namespace facet::compiler::ast
