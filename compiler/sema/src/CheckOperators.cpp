// Operators with HLSL semantics: arithmetic on scalars, vectors and matrices elementwise, with the operands
// converted to their common type (a scalar promotes to the other operand's vector or matrix shape);
// comparisons and logical operators yield bool of that shape; bit operators need integers.
#include "CheckerImpl.h"

namespace facet::compiler::sema {

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

BinaryOp compoundBinaryOp(AssignOp op) {
    switch (op) {
        case AssignOp::Sub: return BinaryOp::Sub;
        case AssignOp::Mul: return BinaryOp::Mul;
        case AssignOp::Div: return BinaryOp::Div;
        case AssignOp::Mod: return BinaryOp::Mod;
        case AssignOp::Shl: return BinaryOp::Shl;
        case AssignOp::Shr: return BinaryOp::Shr;
        case AssignOp::BitAnd: return BinaryOp::BitAnd;
        case AssignOp::BitOr: return BinaryOp::BitOr;
        case AssignOp::BitXor: return BinaryOp::BitXor;
        default: return BinaryOp::Add;
    }
}

bool isIntegerElement(const Type* t) { return t->isNumericShape() && (isIntegerScalar(t->scalar) || t->scalar == ScalarKind::Bool); }

}  // namespace

Type* Checker::checkBinary(BinaryExpr* expr) {
    // A left-associative chain (`a + b + c + ...`, thousands of terms long in generated code) is a left-deep
    // tree: its spine is checked bottom-up in a loop, so a chain's length costs no stack.
    std::vector<BinaryExpr*> spine{expr};
    while (auto* inner = spine.back()->lhs->as<BinaryExpr>()) spine.push_back(inner);
    Type* a = checkValue(spine.back()->lhs);
    for (size_t i = spine.size(); i-- > 0;) {
        Type* b = checkValue(spine[i]->rhs);
        BinaryExpr* e = spine[i];
        if (isOptional(a) || isOptional(b)) {  // `o == none`, `o != none`
            a = checkOptionalComparison(e, a, b);
            continue;
        }
        // An operand of struct type: the operator functions declared for it (Slang overloads every operator
        // but `&&`, `||` and `,`).
        const bool parameter = a->kind == TypeKind::GenericParam || a->kind == TypeKind::This || a->kind == TypeKind::Associated;
        if ((a->kind == TypeKind::Struct || b->kind == TypeKind::Struct || parameter) && e->op != BinaryOp::Comma &&
            e->op != BinaryOp::LogicalAnd && e->op != BinaryOp::LogicalOr)
            if (Type* t = checkOverloadedOperator(e, binaryOpSpelling(e->op), {e->lhs, e->rhs}, {a, b})) {
                a = t;
                if (i > 0) e->type = a;
                continue;
            }
        a = binaryResultType(e, a, b);
        if (i > 0) spine[i]->type = a;  // checkExpr sets the outermost one's
    }
    return a;
}

Type* Checker::binaryResultType(BinaryExpr* expr, Type* a, Type* b) {
    if (expr->op == BinaryOp::Comma) return b;
    if (a->isError() || b->isError()) return types.errorType();
    if (Type* generic = genericBinary(expr, a, b)) return generic;
    auto invalid = [&]() {
        error(DiagCode::InvalidOperands, *expr,
              "invalid operands to binary '" + std::string(binaryOpSpelling(expr->op)) + "': " + quoted(typeName(a)) +
                  " and " + quoted(typeName(b)));
        return types.errorType();
    };
    switch (expr->op) {
        case BinaryOp::LogicalAnd:
        case BinaryOp::LogicalOr: {
            Type* common = commonNumericType(types, a, b, false);
            return common ? types.withElement(common, ScalarKind::Bool) : invalid();
        }
        case BinaryOp::Less:
        case BinaryOp::Greater:
        case BinaryOp::LessEqual:
        case BinaryOp::GreaterEqual:
        case BinaryOp::Equal:
        case BinaryOp::NotEqual: {
            if (a == b && (a->kind == TypeKind::Enum)) return types.boolType();
            Type* common = commonNumericType(types, a, b, false);
            return common ? types.withElement(common, ScalarKind::Bool) : invalid();
        }
        case BinaryOp::Shl:
        case BinaryOp::Shr:
        case BinaryOp::BitAnd:
        case BinaryOp::BitOr:
        case BinaryOp::BitXor: {
            if (!isIntegerElement(a) && a->kind != TypeKind::Enum) return invalid();
            if (!isIntegerElement(b) && b->kind != TypeKind::Enum) return invalid();
            Type* common = commonNumericType(types, a, b, true);
            if (!common) return invalid();
            // Shifts keep the left operand's type (its shape may still widen by the right one's).
            return common;
        }
        default: {
            Type* common = commonNumericType(types, a, b, true);
            return common ? common : invalid();
        }
    }
}

Type* Checker::checkUnary(UnaryExpr* expr) {
    Type* t = checkValue(expr->operand);
    if (t->isError()) return t;
    auto invalid = [&]() {
        error(DiagCode::InvalidOperands, *expr,
              "invalid operand to unary '" + std::string(unaryOpSpelling(expr->op)) + "': " + quoted(typeName(t)));
        return types.errorType();
    };
    if ((t->kind == TypeKind::Struct || t->kind == TypeKind::GenericParam || t->kind == TypeKind::This ||
         t->kind == TypeKind::Associated) &&
        (expr->op == UnaryOp::Plus || expr->op == UnaryOp::Minus || expr->op == UnaryOp::Not || expr->op == UnaryOp::BitNot))
        if (Type* r = checkOverloadedOperator(expr, unaryOpSpelling(expr->op), {expr->operand}, {t})) return r;
    if (t->kind == TypeKind::Enum) t = types.scalar(enumScalar(t));
    if (Type* generic = genericUnary(expr, t)) return generic;
    if (!t->isNumericShape()) return invalid();
    switch (expr->op) {
        case UnaryOp::Not: return types.withElement(t, ScalarKind::Bool);
        case UnaryOp::BitNot: return isIntegerElement(t) ? t : invalid();
        case UnaryOp::Plus:
        case UnaryOp::Minus: return t->scalar == ScalarKind::Bool ? types.withElement(t, ScalarKind::Int) : t;
        default:  // increments and decrements
            if (!isLValue(expr->operand))
                reportNotAssignable(expr->operand,
                                    "the operand of '" + std::string(unaryOpSpelling(expr->op)) + "' must be an assignable variable");
            return t;
    }
}

Type* Checker::checkAssign(AssignExpr* expr) {
    Expr* savedTarget = assignTarget;
    Expr* lhs = expr->lhs;
    while (auto* p = lhs->as<ParenExpr>()) lhs = p->inner;
    // A plain `=` only writes its target: a write-only property is fine there.
    assignTarget = expr->op == AssignOp::Assign ? lhs : nullptr;
    Type* target = checkValue(expr->lhs);
    assignTarget = savedTarget;
    if (!isLValue(expr->lhs)) reportNotAssignable(expr->lhs, "cannot assign to this expression: it is not an assignable variable");
    if (expr->op == AssignOp::Assign) {
        checkExprAs(expr->rhs, target, "assignment");
        return target;
    }
    Type* value = checkValue(expr->rhs);
    if (target->isError() || value->isError()) return target;
    if (target->kind == TypeKind::Struct || value->kind == TypeKind::Struct) {
        // Slang's compound assignment: an `operator+=` declared for the operands, else `a = a + b` through
        // the `operator+` declared for them.
        if (Type* t = checkOverloadedOperator(expr, assignOpSpelling(expr->op), {expr->lhs, expr->rhs}, {target, value}))
            return t->isError() ? t : target;
        static constexpr BinaryOp kBinary[] = {BinaryOp::Add,    BinaryOp::Add,   BinaryOp::Sub,   BinaryOp::Mul,
                                               BinaryOp::Div,    BinaryOp::Mod,   BinaryOp::Shl,   BinaryOp::Shr,
                                               BinaryOp::BitAnd, BinaryOp::BitOr, BinaryOp::BitXor};
        std::string_view binary = binaryOpSpelling(kBinary[size_t(expr->op)]);
        if (Type* t = checkOverloadedOperator(expr, binary, {expr->lhs, expr->rhs}, {target, value})) {
            if (!t->isError()) requireConvertible(expr->rhs, t, target, "compound assignment");
            return target;
        }
    }
    if (target == value && target->kind != TypeKind::Scalar && !target->isNumericShape()) {
        // `t += u` on a generic T: the operator the bound provides (`t = t + u`).
        BinaryExpr probe;
        probe.op = compoundBinaryOp(expr->op);
        if (genericBinary(&probe, target, value) == target) return target;
    }
    bool bits = expr->op == AssignOp::Shl || expr->op == AssignOp::Shr || expr->op == AssignOp::BitAnd ||
                expr->op == AssignOp::BitOr || expr->op == AssignOp::BitXor;
    Type* common = commonNumericType(types, target, value, true);
    if (!common || (bits && (!isIntegerElement(target) || !isIntegerElement(value)))) {
        error(DiagCode::InvalidOperands, *expr,
              "invalid operands to '" + std::string(assignOpSpelling(expr->op)) + "': " + quoted(typeName(target)) +
                  " and " + quoted(typeName(value)));
        return types.errorType();
    }
    requireConvertible(expr->rhs, common, target, "compound assignment");
    return target;
}

Type* Checker::checkConditional(ConditionalExpr* expr) {
    Type* condition = checkValue(expr->condition);
    Type* a = checkValue(expr->thenExpr);
    Type* b = checkValue(expr->elseExpr);
    if (condition->kind == TypeKind::Vector && condition->cols > 1) return checkComponentwiseConditional(expr, condition, a, b);
    validateCondition(expr->condition, condition);
    if (a == b || a->isError()) return b;
    if (b->isError()) return a;
    if (Type* common = commonNumericType(types, a, b, false)) return common;
    if (convertible(b, a)) return a;
    if (convertible(a, b)) return b;
    error(DiagCode::TypeMismatch, *expr,
          "the branches of '?:' have incompatible types " + quoted(typeName(a)) + " and " + quoted(typeName(b)));
    return types.errorType();
}

Type* Checker::checkCast(CastExpr* expr) {
    Type* to = resolveType(expr->targetType);
    Type* from = checkValue(expr->operand);
    if (to->isError() || from->isError() || from == to) return to;
    if (from->kind == TypeKind::Enum) from = types.scalar(enumScalar(from));
    bool ok = convertible(from, to);
    // Explicit casts also allow what implicit conversion does not: any numeric element change, truncation,
    // enums from integers, and `(S)0` zero-initialisation of a struct.
    if (from->isNumericShape() && to->isNumericShape())
        ok = ok || from->kind == TypeKind::Scalar || elementCount(from) >= elementCount(to) || elementCount(from) == elementCount(to);
    if (to->kind == TypeKind::Enum && from->kind == TypeKind::Scalar) ok = true;
    if (to->kind == TypeKind::Struct && from->kind == TypeKind::Scalar) ok = true;
    if (genericConvertible(from, to)) ok = true;
    if (!ok)
        error(DiagCode::TypeMismatch, *expr, "cannot cast " + quoted(typeName(from)) + " to " + quoted(typeName(to)));
    return to;
}

Type* Checker::checkComponentwiseConditional(ConditionalExpr* expr, Type* condition, Type* a, Type* b) {
    // `mask ? x : y` with a vector condition selects component by component (HLSL and Slang): the branches
    // are vectors of the condition's size, or scalars broadcast to it.
    if (condition->isError() || a->isError() || b->isError()) return types.errorType();
    const uint32_t n = condition->cols;
    auto shapeOk = [&](Type* t) {
        return t->kind == TypeKind::Scalar || (t->kind == TypeKind::Vector && t->cols == n && !t->hasSymbolicDims());
    };
    if (!shapeOk(a) || !shapeOk(b)) {
        error(DiagCode::TypeMismatch, *expr,
              "the branches of a componentwise '?:' with a " + quoted(typeName(condition)) + " condition must be scalars or " +
                  std::to_string(n) + "-component vectors, not " + quoted(typeName(a)) + " and " + quoted(typeName(b)));
        return types.errorType();
    }
    Type* common = a == b ? a : commonNumericType(types, a, b, false);
    if (!common) {
        error(DiagCode::TypeMismatch, *expr,
              "the branches of '?:' have incompatible types " + quoted(typeName(a)) + " and " + quoted(typeName(b)));
        return types.errorType();
    }
    return types.vector(common->scalar, n);
}

}  // namespace facet::compiler::sema
