// The builtin library: type names, the intrinsic patterns, resource methods, and HLSL's conversions.
#include <gtest/gtest.h>

#include "facet/compiler/sema/Builtins.h"
#include "facet/compiler/sema/Conversions.h"

namespace facet::compiler::sema {
namespace {

using ast::IntVal;
using ast::typeName;

TEST(Builtins, TypeNames) {
    TypeContext t;
    EXPECT_EQ(builtinTypeNamed(t, "float"), t.floatType());
    EXPECT_EQ(builtinTypeNamed(t, "float3"), t.vector(ScalarKind::Float, 3));
    EXPECT_EQ(builtinTypeNamed(t, "uint2"), t.vector(ScalarKind::UInt, 2));
    EXPECT_EQ(builtinTypeNamed(t, "half4x4"), t.matrix(ScalarKind::Half, 4, 4));
    EXPECT_EQ(builtinTypeNamed(t, "double"), t.scalar(ScalarKind::Double));
    EXPECT_EQ(builtinTypeNamed(t, "bool2"), t.vector(ScalarKind::Bool, 2));
    EXPECT_EQ(builtinTypeNamed(t, "uint64_t"), t.scalar(ScalarKind::UInt64));
    EXPECT_EQ(builtinTypeNamed(t, "float5"), nullptr);
    EXPECT_EQ(builtinTypeNamed(t, "float3x"), nullptr);
    EXPECT_EQ(builtinTypeNamed(t, "floaty"), nullptr);
    EXPECT_EQ(typeName(builtinTypeNamed(t, "Texture2D")), "Texture2D<float4>");
    EXPECT_EQ(typeName(builtinTypeNamed(t, "SamplerComparisonState")), "SamplerComparisonState");
    EXPECT_EQ(builtinTypeNamed(t, "ParameterBlock"), nullptr);  // needs its <T>
    ResourceKind rk{};
    EXPECT_EQ(builtinGenericNamed("ParameterBlock", rk), BuiltinGeneric::Resource);
    EXPECT_EQ(rk, ResourceKind::ParameterBlock);
    EXPECT_EQ(builtinGenericNamed("vector", rk), BuiltinGeneric::Vector);
    EXPECT_EQ(builtinGenericNamed("Light", rk), BuiltinGeneric::None);
}

Type* call(TypeContext& t, std::string_view name, std::vector<Type*> args) {
    const Intrinsic* in = findIntrinsic(name);
    EXPECT_NE(in, nullptr) << name;
    if (!in) return nullptr;
    std::vector<Type*> params;
    return resolveIntrinsic(t, *in, args, params);
}

TEST(Builtins, IntrinsicPatterns) {
    TypeContext t;
    Type* f = t.floatType();
    Type* f2 = t.vector(ScalarKind::Float, 2);
    Type* f3 = t.vector(ScalarKind::Float, 3);
    Type* f4 = t.vector(ScalarKind::Float, 4);
    Type* i3 = t.vector(ScalarKind::Int, 3);
    Type* m44 = t.matrix(ScalarKind::Float, 4, 4);
    Type* m34 = t.matrix(ScalarKind::Float, 3, 4);
    EXPECT_EQ(call(t, "sin", {f3}), f3);
    EXPECT_EQ(call(t, "sin", {i3}), f3);  // integers promote to float for float functions
    EXPECT_EQ(call(t, "dot", {f3, f3}), f);
    EXPECT_EQ(call(t, "cross", {f3, f3}), f3);
    EXPECT_EQ(call(t, "length", {f4}), f);
    EXPECT_EQ(call(t, "normalize", {f3}), f3);
    EXPECT_EQ(call(t, "lerp", {f3, f3, f}), f3);  // the scalar splats
    EXPECT_EQ(call(t, "clamp", {t.intType(), t.intType(), t.intType()}), t.intType());
    EXPECT_EQ(call(t, "max", {f, f3}), f3);
    EXPECT_EQ(call(t, "any", {t.vector(ScalarKind::Bool, 3)}), t.boolType());
    EXPECT_EQ(call(t, "sign", {f2}), t.vector(ScalarKind::Int, 2));
    EXPECT_EQ(call(t, "asuint", {f3}), t.vector(ScalarKind::UInt, 3));
    EXPECT_EQ(call(t, "mul", {m44, f4}), f4);
    EXPECT_EQ(call(t, "mul", {f4, m44}), f4);
    EXPECT_EQ(call(t, "mul", {m34, f4}), f3);
    EXPECT_EQ(call(t, "mul", {m34, f3}), nullptr);  // inner dimensions disagree
    EXPECT_EQ(call(t, "transpose", {m34}), t.matrix(ScalarKind::Float, 4, 3));
    EXPECT_EQ(call(t, "determinant", {m44}), f);
    EXPECT_EQ(call(t, "determinant", {m34}), nullptr);
    EXPECT_EQ(call(t, "dot", {f3}), nullptr);  // arity
    EXPECT_EQ(call(t, "countbits", {f}), nullptr);  // integer only
    EXPECT_EQ(call(t, "countbits", {t.uintType()}), t.uintType());
    EXPECT_EQ(call(t, "GroupMemoryBarrierWithGroupSync", {}), t.voidType());
    EXPECT_EQ(call(t, "InterlockedAdd", {t.uintType(), t.uintType()}), t.voidType());
    EXPECT_EQ(call(t, "InterlockedAdd", {f, f}), nullptr);
    EXPECT_EQ(findIntrinsic("noSuchIntrinsic"), nullptr);
}

TEST(Builtins, ResourceMethods) {
    TypeContext t;
    Type* tex = t.resource(ResourceKind::Texture2D, t.vector(ScalarKind::Float, 4));
    Type* samp = t.resource(ResourceKind::SamplerState, nullptr);
    Type* uv = t.vector(ScalarKind::Float, 2);
    std::vector<Type*> params;
    bool known = false;
    EXPECT_EQ(resolveResourceMethod(t, tex, "Sample", {samp, uv}, params, known), tex->element);
    EXPECT_TRUE(known);
    ASSERT_EQ(params.size(), 2u);
    EXPECT_EQ(params[1], uv);
    EXPECT_EQ(resolveResourceMethod(t, tex, "SampleLevel", {samp, uv, t.floatType()}, params, known), tex->element);
    EXPECT_EQ(resolveResourceMethod(t, tex, "SampleCmp", {samp, uv, t.floatType()}, params, known), t.floatType());
    EXPECT_EQ(params[0], t.resource(ResourceKind::SamplerComparisonState, nullptr));
    EXPECT_EQ(resolveResourceMethod(t, tex, "Load", {t.vector(ScalarKind::Int, 3)}, params, known), tex->element);
    EXPECT_EQ(params[0], t.vector(ScalarKind::Int, 3));
    EXPECT_EQ(resolveResourceMethod(t, tex, "Sample", {samp}, params, known), nullptr);
    EXPECT_TRUE(known);
    EXPECT_EQ(resolveResourceMethod(t, tex, "Fly", {}, params, known), nullptr);
    EXPECT_FALSE(known);
    Type* rw = t.resource(ResourceKind::RWStructuredBuffer, t.uintType());
    Type* index = nullptr;
    EXPECT_EQ(resourceIndexResult(t, rw, index), t.uintType());
    EXPECT_EQ(index, t.uintType());
    EXPECT_TRUE(isRWResource(ResourceKind::RWTexture2D));
    EXPECT_FALSE(isRWResource(ResourceKind::Texture2D));
}

TEST(Conversions, HlslRules) {
    TypeContext t;
    Type* f = t.floatType();
    Type* i = t.intType();
    Type* f3 = t.vector(ScalarKind::Float, 3);
    Type* f4 = t.vector(ScalarKind::Float, 4);
    EXPECT_EQ(conversionCost(f3, f3), 0);
    EXPECT_TRUE(convertible(i, f));
    EXPECT_TRUE(convertible(f, i));  // HLSL allows narrowing implicitly
    EXPECT_LT(conversionCost(i, f), conversionCost(f, i));  // but widening is preferred
    EXPECT_LT(conversionCost(i, t.uintType()), conversionCost(i, f));  // the nearest wider type wins
    EXPECT_TRUE(convertible(f, f3));   // scalar-to-vector promotion
    EXPECT_TRUE(convertible(f4, f3));  // truncation
    EXPECT_FALSE(convertible(f3, f4));
    EXPECT_FALSE(convertible(t.matrix(ScalarKind::Float, 3, 3), t.matrix(ScalarKind::Float, 4, 4)));
    EXPECT_TRUE(convertible(t.errorType(), f4));
    EXPECT_EQ(commonNumericType(t, f3, f, true), f3);
    EXPECT_EQ(commonNumericType(t, i, t.uintType(), true), t.uintType());
    EXPECT_EQ(commonNumericType(t, t.vector(ScalarKind::Int, 3), f, true), f3);
    EXPECT_EQ(commonNumericType(t, t.boolType(), t.boolType(), true), i);
    EXPECT_EQ(commonNumericType(t, f3, t.matrix(ScalarKind::Float, 3, 3), true), nullptr);
}

}  // namespace
}  // namespace facet::compiler::sema
