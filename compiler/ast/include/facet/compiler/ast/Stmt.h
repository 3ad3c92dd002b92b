#pragma once
// Statement nodes. Attributes written before a statement (`[unroll] for ...`) are kept on it.
#include "facet/compiler/ast/Expr.h"

namespace facet::compiler::ast {

class Attribute;
class Decl;
class VarDecl;

class Stmt : public Node {
public:
    FACET_AST_FAMILY(BlockStmt, EmptyStmt)
    ArenaSpan<Attribute*> attributes;
    Identifier label;  // `name:` written before a loop or switch, the target of `break name;` (empty when none)
};

class BlockStmt : public Stmt {
public:
    FACET_AST_CONCRETE(BlockStmt)
    ArenaSpan<Stmt*> stmts;
};

/// A local declaration: the declarators of one statement (`float a, b[2] = {1, 2};`), or a local struct,
/// typedef ...
class DeclStmt : public Stmt {
public:
    FACET_AST_CONCRETE(DeclStmt)
    ArenaSpan<Decl*> decls;
};

class ExprStmt : public Stmt {
public:
    FACET_AST_CONCRETE(ExprStmt)
    Expr* expr = nullptr;
};

class IfStmt : public Stmt {
public:
    FACET_AST_CONCRETE(IfStmt)
    Expr* condition = nullptr;  // null for `if (let x = o)`
    Stmt* thenStmt = nullptr;
    Stmt* elseStmt = nullptr;  // null without `else`
    /// `if (let x = o)` (Slang's if-let): x, initialized with the Optional o, is o's value inside `then`.
    VarDecl* binding = nullptr;
};

class ForStmt : public Stmt {
public:
    FACET_AST_CONCRETE(ForStmt)
    Stmt* init = nullptr;       // a DeclStmt or ExprStmt; null when empty
    Expr* condition = nullptr;  // null when empty
    Expr* step = nullptr;       // null when empty
    Stmt* body = nullptr;
};

class WhileStmt : public Stmt {
public:
    FACET_AST_CONCRETE(WhileStmt)
    Expr* condition = nullptr;
    Stmt* body = nullptr;
};

class DoWhileStmt : public Stmt {
public:
    FACET_AST_CONCRETE(DoWhileStmt)
    Stmt* body = nullptr;
    Expr* condition = nullptr;
};

class CaseStmt;

/// `switch (cond) { case ...: ... default: ... }`, its body split at the labels: each label starts a CaseStmt
/// holding the statements up to the next label (empty for labels that fall through to the next).
class SwitchStmt : public Stmt {
public:
    FACET_AST_CONCRETE(SwitchStmt)
    Expr* condition = nullptr;
    ArenaSpan<CaseStmt*> cases;
};

/// `case value:` (or `default:` when value is null) and the statements after it.
class CaseStmt : public Stmt {
public:
    FACET_AST_CONCRETE(CaseStmt)
    Expr* value = nullptr;
    ArenaSpan<Stmt*> body;
    bool isDefault() const { return value == nullptr; }
};

class BreakStmt : public Stmt {
public:
    FACET_AST_CONCRETE(BreakStmt)
    Identifier target;  // `break outer;`: the label of the statement it leaves (empty: the innermost)
};

class ContinueStmt : public Stmt {
public:
    FACET_AST_CONCRETE(ContinueStmt)
};

class ReturnStmt : public Stmt {
public:
    FACET_AST_CONCRETE(ReturnStmt)
    Expr* value = nullptr;  // null for `return;`
};

class DiscardStmt : public Stmt {
public:
    FACET_AST_CONCRETE(DiscardStmt)
};

/// `;` alone (also what stands for a statement that could not be parsed at all).
class EmptyStmt : public Stmt {
public:
    FACET_AST_CONCRETE(EmptyStmt)
};

}  // namespace facet::compiler::ast
