#pragma once
// HLSL's implicit conversions, as costs for overload resolution: 0 for the same type, small for widening
// (int -> float, scalar -> vector splat), larger for the narrowing HLSL still allows implicitly (float -> int,
// vector truncation), small for reading a ParameterBlock<T> or ConstantBuffer<T> as its T, kNoConversion when
// there is none. The error type converts to everything at cost 0 so
// that one error is never followed by another about the same value.
#include "facet/compiler/sema/Type.h"

namespace facet::compiler::sema {

constexpr int kNoConversion = 1 << 20;

int conversionCost(const ast::Type* from, const ast::Type* to);
inline bool convertible(const ast::Type* from, const ast::Type* to) { return conversionCost(from, to) < kNoConversion; }

/// The type both operands of an arithmetic operator convert to (`float3 * float` is float3, `int + uint` is
/// uint); null when the operands have no common numeric type. Bool operands count as int when `arithmetic`.
ast::Type* commonNumericType(ast::TypeContext& types, ast::Type* a, ast::Type* b, bool arithmetic);

}  // namespace facet::compiler::sema
