// Statements: block scopes for locals, conditions convertible to bool, return values against the function's
// result type, break and continue only where a loop (or a switch, for break) encloses them.
#include <algorithm>

#include "CheckerImpl.h"

namespace facet::compiler::sema {

void Checker::checkCondition(Expr* condition) {
    if (condition == nullptr) return;
    validateCondition(condition, checkValue(condition));
}

void Checker::validateCondition(Expr* condition, Type* t) {
    if (t->isError()) return;
    // HLSL takes any scalar (or a one-component vector) as a condition.
    bool ok = (t->kind == TypeKind::Scalar) || (t->kind == TypeKind::Vector && t->cols == 1) || t->kind == TypeKind::Enum;
    if (!ok)
        error(DiagCode::TypeMismatch, *condition, "a condition must be a scalar, not '" + typeName(t) + "'");
}

void Checker::checkStmt(Stmt* stmt) {
    if (stmt == nullptr) return;
    checkAttributes(stmt->attributes);
    // `outer: for ...`: the label is in force for the statement's body (the parser allows it only on loops
    // and switches).
    const bool labeled = !stmt->label.empty();
    if (labeled) breakLabels.push_back(stmt->label.text());
    checkStmtBody(stmt);
    if (labeled) breakLabels.pop_back();
}

void Checker::checkStmtBody(Stmt* stmt) {
    switch (stmt->kind) {
        case NodeKind::BlockStmt:
            pushScope();
            for (Stmt* s : static_cast<BlockStmt*>(stmt)->stmts) checkStmt(s);
            popScope();
            break;
        case NodeKind::DeclStmt:
            for (Decl* d : static_cast<DeclStmt*>(stmt)->decls) {
                // A local is visible from its own initialiser on (C's rule); local types likewise.
                if (auto* v = d->as<VarDecl>()) {
                    info(v).headerScope = scope;
                    checkVarDecl(v);
                    declare(scope, v);
                    info(v).bodyChecked = true;
                } else {
                    declare(scope, d);
                    info(d).headerScope = scope;
                    if (auto* agg = d->as<AggregateDecl>()) {
                        // A local type (or, after a syntax error, an extension the parser put here).
                        size_t firstExtension = m_allExtensions.size();
                        ScopeGuard g(*this, scope);
                        if (agg->generics) collectGenerics(agg->generics, pushScope());
                        Scope* body = pushScope(selfTypeOf(agg));
                        if (auto* ext = agg->as<ExtensionDecl>()) m_allExtensions.push_back(ext);
                        collect(agg, body);
                        attachExtensions(firstExtension);
                    }
                    checkDecl(d);
                }
            }
            break;
        case NodeKind::ExprStmt: checkExpr(static_cast<ExprStmt*>(stmt)->expr); break;
        case NodeKind::IfStmt: {
            auto* s = static_cast<IfStmt*>(stmt);
            if (s->binding) {
                checkIfLet(s);
                break;
            }
            checkCondition(s->condition);
            checkStmt(s->thenStmt);
            checkStmt(s->elseStmt);
            break;
        }
        case NodeKind::ForStmt: {
            auto* s = static_cast<ForStmt*>(stmt);
            pushScope();  // the init's variables belong to the loop
            checkStmt(s->init);
            checkCondition(s->condition);
            if (s->step) checkExpr(s->step);
            ++loopDepth;
            checkStmt(s->body);
            --loopDepth;
            popScope();
            break;
        }
        case NodeKind::WhileStmt: {
            auto* s = static_cast<WhileStmt*>(stmt);
            checkCondition(s->condition);
            ++loopDepth;
            checkStmt(s->body);
            --loopDepth;
            break;
        }
        case NodeKind::DoWhileStmt: {
            auto* s = static_cast<DoWhileStmt*>(stmt);
            ++loopDepth;
            checkStmt(s->body);
            --loopDepth;
            checkCondition(s->condition);
            break;
        }
        case NodeKind::SwitchStmt: {
            auto* s = static_cast<SwitchStmt*>(stmt);
            Type* t = checkValue(s->condition);
            if (!t->isError() && t->kind != TypeKind::Enum && !(t->kind == TypeKind::Scalar && isIntegerScalar(t->scalar)))
                error(DiagCode::TypeMismatch, *s->condition, "a switch needs an integer or enum value, not '" + typeName(t) + "'");
            ++switchDepth;
            pushScope();
            for (CaseStmt* c : s->cases) {
                if (c->value) {
                    IntVal v;
                    if (!evalInt(c->value, v, false)) checkValue(c->value);  // enum cases are constants too
                }
                for (Stmt* b : c->body) checkStmt(b);
            }
            popScope();
            --switchDepth;
            break;
        }
        case NodeKind::CaseStmt:
            for (Stmt* b : static_cast<CaseStmt*>(stmt)->body) checkStmt(b);
            break;
        case NodeKind::BreakStmt: {
            auto* b = static_cast<BreakStmt*>(stmt);
            if (loopDepth == 0 && switchDepth == 0) {
                error(DiagCode::BreakOutsideLoop, *stmt, "'break' outside a loop or switch");
            } else if (!b->target.empty() &&
                       std::find(breakLabels.begin(), breakLabels.end(), b->target.text()) == breakLabels.end()) {
                error(DiagCode::UnknownBreakLabel, SourceSpan{b->target.loc, uint32_t(b->target.text().size())},
                      "no enclosing loop or switch is labeled '" + std::string(b->target.text()) + "'");
            }
            break;
        }
        case NodeKind::ContinueStmt:
            if (loopDepth == 0) error(DiagCode::BreakOutsideLoop, *stmt, "'continue' outside a loop");
            break;
        case NodeKind::ReturnStmt: {
            auto* s = static_cast<ReturnStmt*>(stmt);
            Type* want = currentReturnType ? currentReturnType : types.voidType();
            if (s->value == nullptr) {
                if (want->kind != TypeKind::Void && !want->isError())
                    error(DiagCode::MissingReturnValue, *stmt, "this function must return a value of type '" + typeName(want) + "'");
            } else if (want->kind == TypeKind::Void) {
                Type* t = checkValue(s->value);
                if (!t->isError() && t->kind != TypeKind::Void)
                    error(DiagCode::MissingReturnValue, *s->value, "a void function cannot return a value");
            } else {
                checkExprAs(s->value, want, "return value");
            }
            break;
        }
        default: break;  // discard, empty
    }
}

}  // namespace facet::compiler::sema
