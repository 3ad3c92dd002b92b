// Implicit conversions and the common type of binary operators, with HLSL's rules.
#include "facet/compiler/sema/Conversions.h"

#include <algorithm>

#include "facet/compiler/sema/Builtins.h"
#include "facet/compiler/ast/Decl.h"
#include "facet/compiler/sema/SemanticChecker.h"

namespace facet::compiler::sema {

using ast::ScalarKind;
using ast::Type;
using ast::TypeKind;

namespace {

// Scalar to scalar, ranked as Slang ranks its builtin conversions (its kConversionCost table): a promotion
// within a kind (int -> int64, half -> float) is cheapest, then unsigned -> wider signed, signed -> unsigned,
// same-size unsigned -> signed, then integer -> float and integer -> half; every narrowing (float -> int,
// int64 -> int, double -> float) is allowed, as HLSL does, but dearer than any of these, so an exact or
// lossless overload always wins, and `uint` picks an `int` overload over a `float` one. Within a class the
// nearer type wins by a few points.
enum class NumberKind : uint8_t { Bool, Signed, Unsigned, Float };

NumberKind numberKind(ScalarKind k) {
    switch (k) {
        case ScalarKind::Bool: return NumberKind::Bool;
        case ScalarKind::Int8:
        case ScalarKind::Int16:
        case ScalarKind::Int:
        case ScalarKind::Int64: return NumberKind::Signed;
        case ScalarKind::UInt8:
        case ScalarKind::UInt16:
        case ScalarKind::UInt:
        case ScalarKind::UInt64: return NumberKind::Unsigned;
        default: return NumberKind::Float;
    }
}

int scalarBits(ScalarKind k) {
    switch (k) {
        case ScalarKind::Bool: return 1;
        case ScalarKind::Int8:
        case ScalarKind::UInt8: return 8;
        case ScalarKind::Int16:
        case ScalarKind::UInt16:
        case ScalarKind::Half: return 16;
        case ScalarKind::Int64:
        case ScalarKind::UInt64:
        case ScalarKind::Double: return 64;
        default: return 32;
    }
}

int scalarCost(ScalarKind from, ScalarKind to) {
    if (from == to) return 0;
    constexpr int kNarrowing = 900;
    const NumberKind fk = numberKind(from), tk = numberKind(to);
    const int fb = scalarBits(from), tb = scalarBits(to);
    const int step = (tb > fb ? tb - fb : fb - tb) / 8;  // the nearer of two wider types wins
    if (fk == NumberKind::Bool) return (tk == NumberKind::Float ? 400 : 120) + step;
    if (tk == NumberKind::Bool) return kNarrowing;
    if (fk == NumberKind::Float) return tk == NumberKind::Float && tb > fb ? 150 + step : kNarrowing + step;
    if (tk == NumberKind::Float) return (tb >= 32 ? 400 : 500) + step;
    if (fk == tk) return tb > fb ? 150 + step : kNarrowing + step;
    if (fk == NumberKind::Unsigned) return tb > fb ? 200 + step : tb == fb ? 300 : kNarrowing + step;
    return tb >= fb ? 250 + step : kNarrowing + step;  // signed -> unsigned
}

// True when `base`, the base struct of `derived`'s declaration (written with its generic parameters: the
// `B<T>` of `struct D<T> : B<T>`), seen with `derived`'s arguments is `to`. Compared argument by argument, so
// no substituted type has to be made.
bool isBaseSeenAs(const Type* base, const Type* derived, const Type* to) {
    if (base == to) return true;
    if (base->decl != to->decl || base->args.size() != to->args.size()) return false;
    const ast::GenericParamList* generics = static_cast<const ast::AggregateDecl*>(derived->decl)->generics;
    auto argumentFor = [&](const ast::Decl* param, ast::GenericArg& out) {
        for (uint32_t j = 0; generics && j < generics->params.size() && j < derived->args.size(); ++j)
            if (generics->params[j] == param) return out = derived->args[j], true;
        return false;
    };
    for (size_t i = 0; i < base->args.size(); ++i) {
        ast::GenericArg seen = base->args[i];
        if (seen.type && seen.type->kind == TypeKind::GenericParam && !argumentFor(seen.type->decl, seen)) return false;
        if (!seen.type && seen.value.kind == ast::IntVal::Kind::Expr) return false;  // not followed: no conversion
        if (!seen.type && seen.value.kind == ast::IntVal::Kind::Param && !argumentFor(seen.value.param, seen)) return false;
        if (!(seen == to->args[i])) return false;
    }
    return true;
}

}  // namespace

int conversionCost(const Type* from, const Type* to) {
    // Dropping vector or matrix elements costs more than any element conversion, narrowing included.
    constexpr int kTruncation = 2000;
    if (from == to) return 0;
    if (from->isError() || to->isError()) return 0;
    if (from->isNumericShape() && to->isNumericShape()) {
        int elem = scalarCost(from->scalar, to->scalar);
        // A dimension known only at specialization (`vector<float, N>`) converts to the same shape only.
        if ((from->hasSymbolicDims() || to->hasSymbolicDims()) && from->kind != TypeKind::Scalar)
            return from->sameShape(to) ? elem : kNoConversion;
        if (from->kind == TypeKind::Scalar) return to->kind == TypeKind::Scalar ? elem : elem + 20;  // splat
        if (from->kind == TypeKind::Vector && to->kind == TypeKind::Vector) {
            if (from->cols == to->cols) return elem;
            return from->cols > to->cols ? elem + kTruncation : kNoConversion;  // truncation only
        }
        if (from->kind == TypeKind::Vector && to->kind == TypeKind::Scalar) return from->cols == 1 ? elem + 1 : elem + kTruncation;
        if (from->kind == TypeKind::Matrix && to->kind == TypeKind::Matrix) {
            if (from->rows == to->rows && from->cols == to->cols) return elem;
            return from->rows >= to->rows && from->cols >= to->cols ? elem + kTruncation : kNoConversion;
        }
        return kNoConversion;
    }
    // A ParameterBlock<T> or ConstantBuffer<T> is a T wherever a T value is wanted (as in Slang): reading the
    // whole block. Dearer than the same type, so an overload taking the block itself wins.
    if (from->kind == TypeKind::Resource && isBlockResource(from->resource) && from->element == to) return 1;
    // An enum converts to its integers (HLSL enums are weakly typed).
    if (from->kind == TypeKind::Enum && to->kind == TypeKind::Scalar && ast::isIntegerScalar(to->scalar)) return 30;
    // A struct converts to the struct it inherits from (and that one's base ...), dearer with each level so that
    // an overload taking the nearest type wins. Past a generic base seen through the derived type's arguments
    // the chain is not followed (no conversion: an error, never a wrong one).
    if (from->kind == TypeKind::Struct && to->kind == TypeKind::Struct) {
        const Type* t = from;
        int cost = 0;
        for (int depth = 0; depth < 32 && t && t->decl->checked; ++depth) {
            const Type* base = nullptr;
            for (const Type* b : t->decl->checked->bases)
                if (b->kind == TypeKind::Struct && b->decl != t->decl) {
                    base = b;
                    break;
                }
            if (base == nullptr) break;
            cost += 2;
            if (isBaseSeenAs(base, t, to)) return cost;
            // Further up only through a base written without the derived type's parameters (a concrete one).
            if (!t->args.empty() && !base->args.empty()) break;
            t = base;
        }
        return kNoConversion;
    }
    if (from->kind == TypeKind::Array && to->kind == TypeKind::Array && from->element == to->element &&
        to->count.kind == ast::IntVal::Kind::None)
        return 1;  // a sized array passes to an unsized parameter
    return kNoConversion;
}

Type* commonNumericType(ast::TypeContext& types, Type* a, Type* b, bool arithmetic) {
    if (a->isError() || b->isError()) return types.errorType();
    if (a->kind == TypeKind::Enum) a = types.scalar(ast::enumScalar(a));
    if (b->kind == TypeKind::Enum) b = types.scalar(ast::enumScalar(b));
    if (!a->isNumericShape() || !b->isNumericShape()) return nullptr;
    ScalarKind ea = a->scalar, eb = b->scalar;
    if (arithmetic) {
        if (ea == ScalarKind::Bool) ea = ScalarKind::Int;
        if (eb == ScalarKind::Bool) eb = ScalarKind::Int;
    }
    ScalarKind elem = ScalarKind(std::max(int(ea), int(eb)));
    // The shape: a scalar takes the other's; two vectors truncate to the smaller; matrices must agree.
    const Type* shape = a;
    if (a->kind == TypeKind::Scalar) shape = b;
    else if (b->kind != TypeKind::Scalar) {
        if (a->hasSymbolicDims() || b->hasSymbolicDims()) {
            if (!a->sameShape(b)) return nullptr;
        } else if (a->kind != b->kind) {
            // vector1 mixes with anything like a scalar
            if (a->kind == TypeKind::Vector && a->cols == 1) shape = b;
            else if (b->kind == TypeKind::Vector && b->cols == 1) shape = a;
            else return nullptr;
        } else if (a->kind == TypeKind::Matrix) {
            if (a->rows != b->rows || a->cols != b->cols) return nullptr;
        } else if (b->cols < a->cols) {
            shape = b;
        }
    }
    return types.withElement(const_cast<Type*>(shape), elem);
}

}  // namespace facet::compiler::sema
