// Operators with HLSL semantics: arithmetic on scalars, vectors and matrices elementwise, with the operands
// converted to their common type (a scalar promotes to the other operand's vector or matrix shape);
// comparisons and logical operators yield bool of that shape; bit operators need integers.
#include "CheckerImpl.h"

namespace facet::compiler::sema {

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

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
        a = binaryResultType(spine[i], a, b);
        if (i > 0) spine[i]->type = a;  // checkExpr sets the outermost one's
    }
    return a;
}

Type* Checker::binaryResultType(BinaryExpr* expr, Type* a, Type* b) {
    if (expr->op == BinaryOp::Comma) return b;
    if (a->isError() || b->isError()) return types.errorType();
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
    if (t->kind == TypeKind::Enum) t = types.scalar(enumScalar(t));
    if (!t->isNumericShape()) return invalid();
    switch (expr->op) {
        case UnaryOp::Not: return types.withElement(t, ScalarKind::Bool);
        case UnaryOp::BitNot: return isIntegerElement(t) ? t : invalid();
        case UnaryOp::Plus:
        case UnaryOp::Minus: return t->scalar == ScalarKind::Bool ? types.withElement(t, ScalarKind::Int) : t;
        default:  // increments and decrements
            if (!isLValue(expr->operand))
                error(DiagCode::NotAssignable, *expr->operand,
                      "the operand of '" + std::string(unaryOpSpelling(expr->op)) + "' must be an assignable variable");
            return t;
    }
}

Type* Checker::checkAssign(AssignExpr* expr) {
    Type* target = checkValue(expr->lhs);
    if (!isLValue(expr->lhs))
        error(DiagCode::NotAssignable, *expr->lhs, "cannot assign to this expression: it is not an assignable variable");
    if (expr->op == AssignOp::Assign) {
        checkExprAs(expr->rhs, target, "assignment");
        return target;
    }
    Type* value = checkValue(expr->rhs);
    if (target->isError() || value->isError()) return target;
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
    checkCondition(expr->condition);
    Type* a = checkValue(expr->thenExpr);
    Type* b = checkValue(expr->elseExpr);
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
    if (!ok)
        error(DiagCode::TypeMismatch, *expr, "cannot cast " + quoted(typeName(from)) + " to " + quoted(typeName(to)));
    return to;
}

}  // namespace facet::compiler::sema
