// Labeled breaks (`outer: for (...) { ... break outer; }`). GLSL only breaks the innermost loop or switch, so
// a break that leaves several sets a flag of its target and breaks, and each loop or switch it leaves on the
// way is followed by `if (flag) break;`, which leaves the next one out, up to the target. The flag is declared
// (false) right before the labeled statement, so each entry into it starts clear.
#include <algorithm>

#include "LowererImpl.h"

namespace facet::compiler::lower {

ir::Stmt* Lowerer::lowerBreakable(Stmt* stmt) {
    m_breakables.push_back(Breakable{stmt, nullptr, {}});
    ir::Stmt* lowered = lowerStmtKind(stmt);
    Breakable done = std::move(m_breakables.back());
    m_breakables.pop_back();
    SourceLoc loc = stmt->span.begin;
    if (!done.checks.empty()) {
        ir::Stmt* block = m_module->newStmt(StmtOp::Block, loc);
        block->children.push_back(lowered);
        for (ir::Local* flag : done.checks) {
            ir::Stmt* check = m_module->newStmt(StmtOp::If, loc);
            check->expr = newExpr(ExprOp::LocalRef, flag->type, *stmt);
            check->expr->local = flag;
            check->body = m_module->newStmt(StmtOp::Break, loc);
            block->children.push_back(check);
        }
        lowered = block;
    }
    if (done.flag) {
        ir::Stmt* block = m_module->newStmt(StmtOp::Block, loc);
        ir::Stmt* var = m_module->newStmt(StmtOp::Var, loc);
        var->local = done.flag;
        var->expr = constInt(0, m_types.boolType(), loc);
        block->children.push_back(var);
        block->children.push_back(lowered);
        lowered = block;
    }
    return lowered;
}

ir::Stmt* Lowerer::lowerBreak(BreakStmt* stmt) {
    SourceLoc loc = stmt->span.begin;
    size_t target = m_breakables.size();
    if (!stmt->target.empty())
        for (size_t i = m_breakables.size(); i-- > 0;)
            if (m_breakables[i].stmt->label.text() == stmt->target.text()) {
                target = i;
                break;
            }
    // Unlabeled, or labeled with the innermost breakable: GLSL's own break.
    if (target + 1 >= m_breakables.size()) return m_module->newStmt(StmtOp::Break, loc);
    Breakable& goal = m_breakables[target];
    if (!goal.flag)
        goal.flag = m_module->newLocal(*m_function, "break_" + std::string(stmt->target.text()), m_types.boolType(), nullptr);
    for (size_t i = target + 1; i < m_breakables.size(); ++i) {
        std::vector<ir::Local*>& checks = m_breakables[i].checks;
        if (std::find(checks.begin(), checks.end(), goal.flag) == checks.end()) checks.push_back(goal.flag);
    }
    ir::Stmt* block = m_module->newStmt(StmtOp::Block, loc);
    ir::Expr* flag = newExpr(ExprOp::LocalRef, goal.flag->type, *stmt);
    flag->local = goal.flag;
    ir::Expr* set = newExpr(ExprOp::Assign, goal.flag->type, *stmt);
    set->operands = {flag, constInt(1, m_types.boolType(), loc)};
    ir::Stmt* eval = m_module->newStmt(StmtOp::Eval, loc);
    eval->expr = set;
    block->children.push_back(eval);
    block->children.push_back(m_module->newStmt(StmtOp::Break, loc));
    return block;
}

}  // namespace facet::compiler::lower
