// Lowering of the core interfaces' requirement methods called as methods (sema/CoreMethodCalls.cpp):
// `a.add(b)` is the builtin `a + b`, `a.lessThan(b)` a comparison (of the first elements of vectors and
// matrices, as Slang's core module defines it; `equals` of all of them), `i.toInt()` a conversion of the
// (first element's) value, `x.and(y)` a logical operation through bool. On a type parameter the same IR
// is typed T, and specialization makes it the operation on the concrete type.
#include "LowererImpl.h"

#include "facet/compiler/sema/CoreMethods.h"

namespace facet::compiler::lower {

namespace {

using M = sema::CoreMethod;

bool isGeneric(const Type* t) {
    return t->kind == TypeKind::GenericParam || t->kind == TypeKind::Associated || t->kind == TypeKind::This;
}

BinaryOp binaryOf(M m) {
    switch (m) {
        case M::Sub: return BinaryOp::Sub;
        case M::Mul:
        case M::Scale: return BinaryOp::Mul;
        case M::Div: return BinaryOp::Div;
        case M::Mod: return BinaryOp::Mod;
        case M::Equals: return BinaryOp::Equal;
        case M::LessThan: return BinaryOp::Less;
        case M::LessThanOrEquals: return BinaryOp::LessEqual;
        case M::Shl: return BinaryOp::Shl;
        case M::Shr: return BinaryOp::Shr;
        case M::BitAnd: return BinaryOp::BitAnd;
        case M::BitOr: return BinaryOp::BitOr;
        case M::BitXor: return BinaryOp::BitXor;
        case M::And: return BinaryOp::LogicalAnd;
        case M::Or: return BinaryOp::LogicalOr;
        default: return BinaryOp::Add;
    }
}

}  // namespace

ir::Expr* Lowerer::lowerCoreMethod(CallExpr* call, sema::CoreMethod method) {
    auto* member = stripParensOf(call->callee)->as<MemberExpr>();
    if (!member) return unsupported(*call, "this core interface method call", call->type);
    ir::Expr* self = lowerExpr(member->base);
    ir::Expr* arg = call->args.empty() ? nullptr : lowerExpr(call->args[0]);
    Type* selfType = member->base->type;
    const SourceLoc loc = call->span.begin;
    auto binary = [&](BinaryOp op, ir::Expr* a, ir::Expr* b, Type* type) {
        ir::Expr* e = m_module->newExpr(ExprOp::Binary, type, loc);
        e->binaryOp = op;
        e->operands = {a, b};
        return e;
    };
    auto unary = [&](UnaryOp op, ir::Expr* a, Type* type) {
        ir::Expr* e = m_module->newExpr(ExprOp::Unary, type, loc);
        e->unaryOp = op;
        e->operands = {a};
        return e;
    };
    // The first element of a vector (or matrix): what Slang's lessThan and toFloat read.
    auto firstElement = [&](ir::Expr* e) {
        while (e->type->kind == TypeKind::Vector || e->type->kind == TypeKind::Matrix) {
            Type* element = e->type->kind == TypeKind::Matrix ? m_types.vector(e->type->scalar, e->type->cols)
                                                               : m_types.scalar(e->type->scalar);
            ir::Expr* index = m_module->newExpr(ExprOp::Index, element, loc);
            index->operands = {e, constInt(0, m_types.scalar(ScalarKind::Int), loc)};
            e = index;
        }
        return e;
    };
    switch (method) {
        case M::Add:
        case M::Sub:
        case M::Mul:
        case M::Div:
        case M::Mod:
        case M::BitAnd:
        case M::BitOr:
        case M::BitXor:
        case M::Shl:
        case M::Shr:
        case M::Scale: return binary(binaryOf(method), coerce(self, call->type), coerce(arg, call->type), call->type);
        case M::Neg: return unary(UnaryOp::Minus, coerce(self, call->type), call->type);
        case M::BitNot: return unary(UnaryOp::BitNot, coerce(self, call->type), call->type);
        case M::Equals:
        case M::LessThan:
        case M::LessThanOrEquals: {
            ir::Expr* other = coerce(arg, selfType);
            if (isGeneric(selfType)) {
                // Typed T: specialization reads it as Slang does once T is known (Ir.h).
                ir::Expr* e = binary(binaryOf(method), self, other, call->type);
                e->index = method == M::Equals ? ir::kCompareAllElements : ir::kCompareFirstElements;
                return e;
            }
            if (selfType->kind == TypeKind::Vector && method == M::Equals) {
                ir::Expr* all = m_module->newExpr(ExprOp::Intrinsic, call->type, loc);
                all->name = "all";
                all->operands = {binary(BinaryOp::Equal, self, other, m_types.withElement(selfType, ScalarKind::Bool))};
                return all;
            }
            return binary(binaryOf(method), firstElement(self), firstElement(other), call->type);
        }
        case M::And:
        case M::Or:
        case M::Not: {
            // Through bool of the same shape, then back: `x.and(y)` on ints is `int(bool(x) && bool(y))`.
            Type* boolShape = m_types.withElement(selfType, ScalarKind::Bool);
            ir::Expr* e = method == M::Not ? unary(UnaryOp::Not, coerce(self, boolShape), boolShape)
                                           : binary(binaryOf(method), coerce(self, boolShape), coerce(arg, boolShape), boolShape);
            return coerce(e, call->type);
        }
        case M::ToInt:
        case M::ToInt64:
        case M::ToUInt:
        case M::ToUInt64:
        case M::ToFloat:
            // A vector's first element (GLSL's `int(v)` of a generic T that became a vector reads it too).
            return coerce(isGeneric(selfType) ? self : firstElement(self), call->type);
        case M::None: break;
    }
    return unsupported(*call, "this core interface method call", call->type);
}

}  // namespace facet::compiler::lower
