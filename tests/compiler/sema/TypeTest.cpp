// The type representation: canonical (deduplicated) types, names in messages, substitution.
#include <gtest/gtest.h>

#include "facet/compiler/sema/SemanticChecker.h"
#include "facet/compiler/sema/Type.h"

namespace facet::compiler::ast {
namespace {

TEST(Types, AreDeduplicated) {
    TypeContext t;
    EXPECT_EQ(t.vector(ScalarKind::Float, 3), t.vector(ScalarKind::Float, 3));
    EXPECT_NE(t.vector(ScalarKind::Float, 3), t.vector(ScalarKind::Float, 4));
    EXPECT_NE(t.vector(ScalarKind::Float, 3), t.vector(ScalarKind::Half, 3));
    EXPECT_EQ(t.matrix(ScalarKind::Float, 4, 4), t.matrix(ScalarKind::Float, 4, 4));
    EXPECT_NE(t.matrix(ScalarKind::Float, 3, 4), t.matrix(ScalarKind::Float, 4, 3));
    Type* f3 = t.vector(ScalarKind::Float, 3);
    EXPECT_EQ(t.array(f3, IntVal::constant(4)), t.array(f3, IntVal::constant(4)));
    EXPECT_NE(t.array(f3, IntVal::constant(4)), t.array(f3, IntVal::constant(5)));
    EXPECT_NE(t.array(f3, IntVal::constant(4)), t.array(f3, IntVal{}));
    EXPECT_EQ(t.resource(ResourceKind::Texture2D, t.vector(ScalarKind::Float, 4)),
              t.resource(ResourceKind::Texture2D, t.vector(ScalarKind::Float, 4)));
    EXPECT_EQ(t.scalar(ScalarKind::Float), t.floatType());
    size_t before = t.typeCount();
    t.vector(ScalarKind::Float, 3);
    EXPECT_EQ(t.typeCount(), before);
}

TEST(Types, GenericArgumentsDistinguishDeclTypes) {
    TypeContext t;
    StructDecl decl;
    decl.kind = NodeKind::StructDecl;
    decl.name = Identifier("LightArray", {});
    GenericValueParamDecl n;
    n.kind = NodeKind::GenericValueParamDecl;
    n.name = Identifier("N", {});
    GenericArg four{nullptr, IntVal::constant(4)};
    GenericArg param{nullptr, IntVal::ofParam(&n)};
    Type* a = t.declType(TypeKind::Struct, &decl, {GenericArg{t.floatType(), {}}, four});
    Type* b = t.declType(TypeKind::Struct, &decl, {GenericArg{t.floatType(), {}}, four});
    Type* c = t.declType(TypeKind::Struct, &decl, {GenericArg{t.floatType(), {}}, param});
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    EXPECT_EQ(typeName(a), "LightArray<float,4>");
    EXPECT_EQ(typeName(c), "LightArray<float,N>");
}

TEST(Types, Names) {
    TypeContext t;
    EXPECT_EQ(typeName(t.vector(ScalarKind::Float, 3)), "float3");
    EXPECT_EQ(typeName(t.matrix(ScalarKind::Half, 3, 4)), "half3x4");
    EXPECT_EQ(typeName(t.array(t.uintType(), IntVal::constant(8))), "uint[8]");
    EXPECT_EQ(typeName(t.resource(ResourceKind::StructuredBuffer, t.intType())), "StructuredBuffer<int>");
    EXPECT_EQ(typeName(t.resource(ResourceKind::SamplerState, nullptr)), "SamplerState");
    EXPECT_EQ(typeName(t.errorType()), "<error>");
}

TEST(Types, SubstitutionReplacesParametersInsideStructures) {
    TypeContext t;
    GenericTypeParamDecl tp;
    tp.kind = NodeKind::GenericTypeParamDecl;
    tp.name = Identifier("L", {});
    GenericValueParamDecl np;
    np.kind = NodeKind::GenericValueParamDecl;
    np.name = Identifier("N", {});
    Type* arr = t.array(t.genericParam(&tp), IntVal::ofParam(&np));
    Substitution s;
    s.map.push_back({&tp, GenericArg{t.floatType(), {}}});
    s.map.push_back({&np, GenericArg{nullptr, IntVal::constant(16)}});
    EXPECT_EQ(t.substitute(arr, s), t.array(t.floatType(), IntVal::constant(16)));
    Type* block = t.resource(ResourceKind::ParameterBlock, t.genericParam(&tp));
    EXPECT_EQ(t.substitute(block, s), t.resource(ResourceKind::ParameterBlock, t.floatType()));
    EXPECT_EQ(t.substitute(t.intType(), s), t.intType());
}

}  // namespace
}  // namespace facet::compiler::ast
