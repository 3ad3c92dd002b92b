// Whether control may reach the end of a function body without a return: a conservative walk over the
// statements (no constant folding beyond literal `true` conditions), like Slang's "control flow may reach
// the end of a non-void function" warning. A body that loops forever or discards on every path is fine.
#include "CheckerImpl.h"

namespace facet::compiler::sema {

namespace {

struct Flow {
    bool fallsThrough = true;  // control may reach the statement after this one
    bool breaks = false;       // a `break` may leave the innermost enclosing loop or switch
    bool continues = false;    // a `continue` may go to the innermost enclosing loop's next iteration
};

bool alwaysTrue(const Expr* condition) {
    if (condition == nullptr) return true;  // `for (;;)`
    if (auto* b = condition->as<BoolLiteralExpr>()) return b->value;
    if (auto* i = condition->as<IntLiteralExpr>()) return i->value != 0;
    return false;
}

Flow flowOf(const Stmt* stmt);

Flow flowOfSequence(ArenaSpan<Stmt*> stmts) {
    Flow out;
    for (const Stmt* s : stmts) {
        if (!out.fallsThrough) break;  // what follows is unreachable
        Flow f = flowOf(s);
        out.breaks |= f.breaks;
        out.continues |= f.continues;
        out.fallsThrough = f.fallsThrough;
    }
    return out;
}

Flow flowOf(const Stmt* stmt) {
    Flow f;
    if (stmt == nullptr) return f;
    switch (stmt->kind) {
        case NodeKind::ReturnStmt:
        case NodeKind::DiscardStmt: f.fallsThrough = false; return f;
        case NodeKind::BreakStmt: f.fallsThrough = false; f.breaks = true; return f;
        case NodeKind::ContinueStmt: f.fallsThrough = false; f.continues = true; return f;
        case NodeKind::BlockStmt: return flowOfSequence(static_cast<const BlockStmt*>(stmt)->stmts);
        case NodeKind::IfStmt: {
            auto* s = static_cast<const IfStmt*>(stmt);
            Flow t = flowOf(s->thenStmt);
            Flow e = s->elseStmt ? flowOf(s->elseStmt) : Flow{};
            f.fallsThrough = t.fallsThrough || e.fallsThrough;
            f.breaks = t.breaks || e.breaks;
            f.continues = t.continues || e.continues;
            return f;
        }
        case NodeKind::WhileStmt:
        case NodeKind::ForStmt: {
            const Expr* cond = stmt->kind == NodeKind::WhileStmt ? static_cast<const WhileStmt*>(stmt)->condition
                                                                 : static_cast<const ForStmt*>(stmt)->condition;
            const Stmt* body = stmt->kind == NodeKind::WhileStmt ? static_cast<const WhileStmt*>(stmt)->body
                                                                 : static_cast<const ForStmt*>(stmt)->body;
            Flow b = flowOf(body);
            f.fallsThrough = !alwaysTrue(cond) || b.breaks;
            return f;
        }
        case NodeKind::DoWhileStmt: {
            auto* s = static_cast<const DoWhileStmt*>(stmt);
            Flow b = flowOf(s->body);
            // The condition is reached when the body falls through or continues.
            f.fallsThrough = b.breaks || (!alwaysTrue(s->condition) && (b.fallsThrough || b.continues));
            return f;
        }
        case NodeKind::SwitchStmt: {
            auto* s = static_cast<const SwitchStmt*>(stmt);
            bool hasDefault = false;
            Flow last;
            bool anyBreak = false;
            for (const CaseStmt* c : s->cases) {
                if (c->isDefault()) hasDefault = true;
                // An empty label falls into the next one's statements.
                if (c->body.empty()) continue;
                last = flowOfSequence(c->body);
                anyBreak |= last.breaks;
                f.continues |= last.continues;
            }
            f.fallsThrough = !hasDefault || anyBreak || last.fallsThrough;
            return f;
        }
        default: return f;  // expressions, declarations, empty statements
    }
}

}  // namespace

void Checker::checkReachesEnd(CallableDecl* fn, Type* resultType) {
    if (fn->body == nullptr || resultType == nullptr || resultType->isError() || resultType->kind == TypeKind::Void) return;
    if (!flowOf(fn->body).fallsThrough) return;
    // At the closing brace, where control would leave the function.
    SourceSpan body = fn->body->span;
    SourceSpan end = body.begin.valid() && body.length > 0 ? SourceSpan{body.begin.advanced(body.length - 1), 1} : nameSpan(fn);
    m_diagnostics.report(DiagCode::MissingReturn, end,
                         "control flow may reach the end of non-void function '" + std::string(fn->name.text()) + "'");
}

}  // namespace facet::compiler::sema
