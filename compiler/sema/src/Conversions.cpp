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

// Scalar to scalar: widening along bool < int < uint < int64 < uint64 < half < float < double is cheap and
// ordered so that the nearest wider type wins; narrowing is allowed (HLSL does) but costs more than any
// widening, so an exact or widening overload is always preferred.
int scalarCost(ScalarKind from, ScalarKind to) {
    if (from == to) return 0;
    int f = int(from), t = int(to);
    return t > f ? 10 + (t - f) : 100 + (f - t);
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
        if (!seen.type && seen.value.kind == ast::IntVal::Kind::Param && !argumentFor(seen.value.param, seen)) return false;
        if (!(seen == to->args[i])) return false;
    }
    return true;
}

}  // namespace

int conversionCost(const Type* from, const Type* to) {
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
            return from->cols > to->cols ? elem + 500 : kNoConversion;  // truncation only
        }
        if (from->kind == TypeKind::Vector && to->kind == TypeKind::Scalar) return from->cols == 1 ? elem + 1 : elem + 500;
        if (from->kind == TypeKind::Matrix && to->kind == TypeKind::Matrix) {
            if (from->rows == to->rows && from->cols == to->cols) return elem;
            return from->rows >= to->rows && from->cols >= to->cols ? elem + 500 : kNoConversion;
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
