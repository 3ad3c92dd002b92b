#pragma once
// The builtin library, declared in one place: the builtin type names (scalars, vectors, matrices, the
// resource types), the intrinsic functions as a compact table of signature patterns, and the methods of the
// resource types. Intrinsics are patterns rather than one entry per overload (HLSL's `sin` alone has 16
// overloads): a pattern says how the result's shape follows from the arguments' (scalar, vector or matrix).
#include <string_view>
#include <vector>

#include "facet/compiler/sema/Type.h"

namespace facet::compiler::sema {

using ast::ResourceKind;
using ast::ScalarKind;
using ast::Type;
using ast::TypeContext;

/// A builtin type written without generic arguments: `float`, `float3`, `half4x4`, `uint2`, `SamplerState`,
/// `Texture2D` (its element defaults to float4). Null when `name` is none.
Type* builtinTypeNamed(TypeContext& types, std::string_view name);

/// The builtin generic types: `vector<T, N>`, `matrix<T, R, C>` and the resources taking `<T>`.
enum class BuiltinGeneric : uint8_t { None, Vector, Matrix, Resource };
BuiltinGeneric builtinGenericNamed(std::string_view name, ResourceKind& resource);
/// True for ConstantBuffer<T> and ParameterBlock<T>: their members are T's (an implicit dereference).
bool isBlockResource(ResourceKind kind);
bool isRWResource(ResourceKind kind);

/// How an intrinsic's result follows from its arguments.
enum class IntrinsicPattern : uint8_t {
    Map1,         // (G) -> G, elementwise (sin, abs, saturate, ddx ...)
    Map2,         // (G, G) -> G (pow, fmod, step, min, max, atan2)
    Map3,         // (G, G, G) -> G (lerp, clamp, smoothstep, mad)
    ToBool1,      // (G) -> bool (any, all)
    ToBoolMap1,   // (G) -> bool shape of G (isnan, isinf)
    ToIntMap1,    // (G) -> int shape (sign)
    Reinterpret,  // (G) -> G with the element replaced (asfloat, asint, asuint); and
                  // asuint(double value, out uint low, out uint high) -> void
    VecToScalar,  // (V) -> S (length)
    Vec2ToScalar, // (V, V) -> S (dot, distance)
    VecToVec,     // (V) -> V (normalize)
    Vec2ToVec,    // (V, V) -> V (reflect)
    Refract,      // (V, V, S) -> V
    Cross,        // (float3, float3) -> float3
    Transpose,    // (matrix<T,R,C>) -> matrix<T,C,R>
    Determinant,  // (matrix<T,N,N>) -> T
    Mul,          // mul's nine combinations of scalar, vector and matrix
    Interlocked,  // (inout I dest, I value [, out I original]) -> void
    Interlocked3, // InterlockedCompareExchange (inout I dest, I compare, I value, out I original) -> void
    Barrier,      // () -> void
    Clip,         // (G) -> void
    Select,       // (bool-shaped C, G, G) -> G (select: elementwise, both sides evaluated)
    LaneUInt,     // () -> uint (WaveGetLaneCount, WaveGetLaneIndex)
    LaneBool,     // () -> bool (WaveIsFirstLane)
    BoolToBool,   // (bool) -> bool (WaveActiveAllTrue, WaveActiveAnyTrue)
    BoolToUInt,   // (bool) -> uint (WaveActiveCountBits, WavePrefixCountBits)
    Ballot,       // (bool) -> uint4 (WaveActiveBallot)
    ScalarToBool, // (scalar S) -> bool (WaveActiveAllEqual)
    ReadLane,     // (G, uint lane) -> G (WaveReadLaneAt, QuadReadLaneAt)
    AsDouble,     // (uint lo, uint hi) -> double, elementwise
    Dst,          // (float4, float4) -> float4
    Lit,          // (float, float, float) -> float4
    SinCos,       // (G x, out G s, out G c) -> void
    OutMap2,      // (G x, out G part) -> G (modf, frexp)
    Msad4,        // (uint reference, uint2 source, uint4 accum) -> uint4
    ColorToUByte4,// D3DCOLORtoUBYTE4(float4) -> int4
    Logical2,     // (bool-shaped G, G) -> G, elementwise (HLSL 2021 and/or)
    Dot4Packed,   // (uint a, uint b, I accum) -> I (dot4add_u8packed: uint, dot4add_i8packed: int)
    Unavailable,  // known to HLSL, with no translation on these targets: a located error (noise, printf ...)
};

/// True for the arguments of `intrinsic` (called with `argCount` arguments) that are references: the
/// destination and original value of atomics, the `out` results of sincos, modf, frexp and asuint. They are
/// never converted: the argument must have the parameter's type exactly.
bool isIntrinsicReference(const struct Intrinsic& intrinsic, size_t index, size_t argCount);

/// Why an Unavailable intrinsic has no translation on the SPIR-V and GLSL targets (for its E0002).
std::string_view unavailableIntrinsicReason(std::string_view name);

/// Which element types a pattern accepts (and so how mixed arguments are unified).
enum class ElementClass : uint8_t { Float, Numeric, Integer, Any };

struct Intrinsic {
    std::string_view name;
    IntrinsicPattern pattern;
    ElementClass elements;
    ScalarKind reinterpretAs = ScalarKind::Float;  // Reinterpret only
};

/// The table entry for an intrinsic function name; null when there is none.
const Intrinsic* findIntrinsic(std::string_view name);

/// The result of calling `intrinsic` with `args`, and the parameter types the arguments convert to (for
/// overload costs and diagnostics); null when the arguments do not fit the pattern.
Type* resolveIntrinsic(TypeContext& types, const Intrinsic& intrinsic, const std::vector<Type*>& args,
                       std::vector<Type*>& paramTypes);

/// The result of `resource.method(args)` (Sample, SampleLevel, Load, GetDimensions ...): null with `known`
/// false when the resource has no such method, null with `known` true when the arguments do not fit.
/// `paramTypes` receives what each argument converts to.
Type* resolveResourceMethod(TypeContext& types, Type* resource, std::string_view method,
                            const std::vector<Type*>& args, std::vector<Type*>& paramTypes, bool& known);

/// The element type `resource[index]` yields and the index type it takes; null when it cannot be indexed.
Type* resourceIndexResult(TypeContext& types, Type* resource, Type*& indexType);

}  // namespace facet::compiler::sema
