// Matrix element swizzles: `m._m01` (zero-based) and `m._12` (one-based), one to four elements. One element is
// the l-value `m[r][c]`. Several are read as a vector built from the elements, and written (as a statement,
// `m._m00_m11 = v;` or with a compound operator) through a temporary, one element at a time. Both evaluate the
// matrix once per element, so the matrix must be a plain variable path (no calls, no increments in indices).
#include "LowererImpl.h"

namespace facet::compiler::lower {

namespace {

/// The (row, column) pairs of a swizzle the checker accepted.
std::vector<std::pair<uint32_t, uint32_t>> matrixElements(std::string_view s) {
    std::vector<std::pair<uint32_t, uint32_t>> out;
    for (size_t i = 0; i < s.size();) {
        const bool zeroBased = s.substr(i, 2) == "_m";
        const size_t digits = i + (zeroBased ? 2 : 1);
        if (digits + 2 > s.size()) break;
        const int offset = zeroBased ? 0 : 1;
        out.push_back({uint32_t(s[digits] - '0' - offset), uint32_t(s[digits + 1] - '0' - offset)});
        i = digits + 2;
    }
    return out;
}

/// A path whose evaluation has no effects and gives the same place each time.
bool isPlainPath(const ir::Expr* e) {
    switch (e->op) {
        case ExprOp::LocalRef:
        case ExprOp::ParamRef:
        case ExprOp::GlobalRef:
        case ExprOp::ConstInt:
        case ExprOp::GenericValue: return true;
        case ExprOp::Field:
        case ExprOp::Deref:
        case ExprOp::Swizzle: return isPlainPath(e->operands[0]);
        case ExprOp::Index: return isPlainPath(e->operands[0]) && isPlainPath(e->operands[1]);
        case ExprOp::Convert: return isPlainPath(e->operands[0]);
        default: return false;
    }
}

}  // namespace

bool Lowerer::isMatrixSwizzle(Expr* expr) {
    auto* m = expr->as<MemberExpr>();
    return m && m->base->type && m->base->type->kind == TypeKind::Matrix && !m->member.text().empty() &&
           m->member.text()[0] == '_';
}

ir::Expr* Lowerer::matrixElement(MemberExpr* expr, ir::Expr* matrix, uint32_t row, uint32_t col) {
    Type* m = matrix->type;
    ir::Expr* r = newExpr(ExprOp::Index, m_types.vector(m->scalar, m->cols), *expr);
    r->operands = {matrix, constInt(row, m_types.intType(), expr->span.begin)};
    ir::Expr* e = newExpr(ExprOp::Index, m_types.scalar(m->scalar), *expr);
    e->operands = {r, constInt(col, m_types.intType(), expr->span.begin)};
    return e;
}

ir::Expr* Lowerer::lowerMatrixSwizzle(MemberExpr* expr) {
    auto elements = matrixElements(expr->member.text());
    ir::Expr* matrix = lowerExpr(expr->base);
    if (elements.size() == 1) return matrixElement(expr, matrix, elements[0].first, elements[0].second);
    if (!isPlainPath(matrix))
        return unsupported(*expr, "a several-element matrix swizzle of a matrix that is not a variable", expr->type);
    ir::Expr* v = newExpr(ExprOp::Construct, expr->type, *expr);
    for (size_t i = 0; i < elements.size(); ++i)
        v->operands.push_back(matrixElement(expr, i == 0 ? matrix : lowerExpr(expr->base), elements[i].first,
                                            elements[i].second));
    return v;
}

ir::Stmt* Lowerer::lowerMatrixSwizzleStore(AssignExpr* assign) {
    auto* target = static_cast<MemberExpr*>(stripParensOf(assign->lhs));
    auto elements = matrixElements(target->member.text());
    SourceLoc loc = assign->span.begin;
    ir::Expr* matrix = lowerExpr(target->base);
    if (!isPlainPath(matrix)) {
        unsupported(*target, "a several-element matrix swizzle of a matrix that is not a variable", nullptr);
        return m_module->newStmt(StmtOp::Block, loc);
    }
    // tmp = m._m00_m11 (for a compound operator); tmp op= value; then each element from tmp.
    Type* vectorType = target->type;
    ir::Local* tmp = m_module->newLocal(*m_function, "swizzled", vectorType, nullptr);
    ir::Stmt* block = m_module->newStmt(StmtOp::Block, loc);
    ir::Stmt* var = m_module->newStmt(StmtOp::Var, loc);
    var->local = tmp;
    if (assign->op != AssignOp::Assign) var->expr = lowerMatrixSwizzle(target);
    block->children.push_back(var);
    auto tmpRef = [&] {
        ir::Expr* e = newExpr(ExprOp::LocalRef, vectorType, *assign);
        e->local = tmp;
        return e;
    };
    auto eval = [&](ir::Expr* e) {
        ir::Stmt* s = m_module->newStmt(StmtOp::Eval, loc);
        s->expr = e;
        block->children.push_back(s);
    };
    ir::Expr* update = newExpr(ExprOp::Assign, vectorType, *assign);
    update->assignOp = assign->op;
    update->operands = {tmpRef(), lowerAs(assign->rhs, vectorType)};
    eval(update);
    for (size_t i = 0; i < elements.size(); ++i) {
        ir::Expr* component = newExpr(ExprOp::Swizzle, m_types.scalar(vectorType->scalar), *assign);
        component->index = 1;
        component->swizzle[0] = uint8_t(i);
        component->operands.push_back(tmpRef());
        ir::Expr* store = newExpr(ExprOp::Assign, component->type, *assign);
        store->operands = {matrixElement(target, i == 0 ? matrix : lowerExpr(target->base), elements[i].first,
                                         elements[i].second),
                           component};
        eval(store);
    }
    return block;
}

}  // namespace facet::compiler::lower
