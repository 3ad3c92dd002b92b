// The core interfaces' requirement methods called as methods: `a.add(b)`, `x.lessThan(y)`, `i.toInt()`,
// `v.scale(0.5)` on a builtin scalar, vector or matrix, or on a type parameter whose bounds are core
// interfaces. Slang's core module declares them (IComparable, IArithmetic, ILogical, IInteger, IFloat) and
// implements them on the builtin types with the builtin operators; here the checker recognizes the call once
// member lookup found nothing (a user extension's method of the same name wins), types it as the requirement
// says, and records which one it is so the lowering emits the operator itself (LowerCoreMethods.cpp).
#include <string>

#include "CheckerImpl.h"

namespace facet::compiler::sema {

namespace {

using M = CoreMethod;

struct CoreMethodEntry {
    std::string_view name;
    CoreMethod method;
    CoreInterface iface;  // the interface that declares it
};

constexpr CoreMethodEntry kMethods[] = {
    {"equals", M::Equals, CoreInterface::IComparable},
    {"lessThan", M::LessThan, CoreInterface::IComparable},
    {"lessThanOrEquals", M::LessThanOrEquals, CoreInterface::IComparable},
    {"add", M::Add, CoreInterface::IArithmetic},
    {"sub", M::Sub, CoreInterface::IArithmetic},
    {"mul", M::Mul, CoreInterface::IArithmetic},
    {"div", M::Div, CoreInterface::IArithmetic},
    {"mod", M::Mod, CoreInterface::IArithmetic},
    {"neg", M::Neg, CoreInterface::IArithmetic},
    {"shl", M::Shl, CoreInterface::ILogical},
    {"shr", M::Shr, CoreInterface::ILogical},
    {"bitAnd", M::BitAnd, CoreInterface::ILogical},
    {"bitOr", M::BitOr, CoreInterface::ILogical},
    {"bitXor", M::BitXor, CoreInterface::ILogical},
    {"bitNot", M::BitNot, CoreInterface::ILogical},
    {"and", M::And, CoreInterface::ILogical},
    {"or", M::Or, CoreInterface::ILogical},
    {"not", M::Not, CoreInterface::ILogical},
    {"toInt", M::ToInt, CoreInterface::IInteger},
    {"toInt64", M::ToInt64, CoreInterface::IInteger},
    {"toUInt", M::ToUInt, CoreInterface::IInteger},
    {"toUInt64", M::ToUInt64, CoreInterface::IInteger},
    {"toFloat", M::ToFloat, CoreInterface::IFloat},
    {"scale", M::Scale, CoreInterface::IFloat},
};

bool isGenericLike(const Type* t) {
    return t->kind == TypeKind::GenericParam || t->kind == TypeKind::Associated || t->kind == TypeKind::This;
}

enum class Operand : uint8_t { None, Self, Int, FloatScalar };

Operand operandOf(CoreMethod m) {
    switch (m) {
        case M::Neg:
        case M::BitNot:
        case M::Not:
        case M::ToInt:
        case M::ToInt64:
        case M::ToUInt:
        case M::ToUInt64:
        case M::ToFloat: return Operand::None;
        case M::Shl:
        case M::Shr: return Operand::Int;
        case M::Scale: return Operand::FloatScalar;
        default: return Operand::Self;
    }
}

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

}  // namespace

bool Checker::coreMethodCallee(Type* owner, std::string_view name, Callee& c) {
    if (!owner->isNumericShape() && !isGenericLike(owner)) return false;
    for (const CoreMethodEntry& e : kMethods) {
        if (e.name != name) continue;
        if (!(coreSetOf(owner) & coreBit(e.iface))) return false;
        c.kind = Callee::Kind::CoreMethod;
        c.type = owner;
        c.name = e.name;
        return true;
    }
    return false;
}

Type* Checker::callCoreMethod(CallExpr* expr, const Callee& callee, const std::vector<Type*>& args) {
    Type* self = callee.type;
    CoreMethod method = M::None;
    for (const CoreMethodEntry& e : kMethods)
        if (e.name == callee.name) method = e.method;
    for (Type* a : args)
        if (a->isError()) return types.errorType();
    const Operand operand = operandOf(method);
    bool ok = args.size() == (operand == Operand::None ? 0u : 1u);
    if (ok && operand == Operand::Self) ok = convertible(args[0], self);
    if (ok && operand == Operand::Int) ok = convertible(args[0], types.scalar(ScalarKind::Int));
    if (ok && operand == Operand::FloatScalar)
        ok = (args[0]->kind == TypeKind::Scalar && isFloatScalar(args[0]->scalar)) ||
             (isGenericLike(args[0]) && (coreSetOf(args[0]) & coreBit(CoreInterface::BuiltinFloatingPoint)));
    if (!ok) {
        std::string list = "(";
        for (size_t i = 0; i < args.size(); ++i) list += (i ? ", " : "") + typeName(args[i]);
        error(DiagCode::NoMatchingOverload, *expr,
              "no overload of " + quoted(typeName(self) + "." + std::string(callee.name)) + " takes the arguments " +
                  list + ")");
        return types.errorType();
    }
    // What the lowering cannot give Slang's meaning is refused here, located, rather than computed otherwise.
    const bool logical = method == M::And || method == M::Or || method == M::Not;
    if (logical && isGenericLike(self)) {
        error(DiagCode::NotAvailableYet, *expr,
              "the ILogical requirement " + quoted(callee.name) +
                  " on a type parameter is not supported yet: use it on a concrete type, or the operators");
        return types.errorType();
    }
    if (self->kind == TypeKind::Matrix && (method == M::Equals || logical)) {
        error(DiagCode::NotAvailableYet, *expr,
              "the requirement " + quoted(callee.name) + " on the matrix type " + quoted(typeName(self)) +
                  " is not supported yet");
        return types.errorType();
    }
    if (self->isNumericShape() && self->hasSymbolicDims() && method != M::Add && method != M::Sub &&
        method != M::Mul && method != M::Div && method != M::Mod && method != M::Neg) {
        error(DiagCode::NotAvailableYet, *expr,
              "the requirement " + quoted(callee.name) + " on " + quoted(typeName(self)) +
                  ", whose size is a generic value parameter, is not supported yet");
        return types.errorType();
    }
    coreMethodCalls[expr] = method;
    switch (method) {
        case M::Equals:
        case M::LessThan:
        case M::LessThanOrEquals: return types.boolType();
        case M::ToInt: return types.scalar(ScalarKind::Int);
        case M::ToInt64: return types.scalar(ScalarKind::Int64);
        case M::ToUInt: return types.scalar(ScalarKind::UInt);
        case M::ToUInt64: return types.scalar(ScalarKind::UInt64);
        case M::ToFloat: return types.scalar(ScalarKind::Float);
        default: return self;
    }
}

}  // namespace facet::compiler::sema
