// The std140 / std430 (and scalar) rules on concrete types, each offset also checked against a host C++ struct
// written with explicit padding the way an application would mirror the shader's data.
#include <cstddef>

#include "LayoutTestUtil.h"

namespace facet::compiler::testing {
namespace {

using layout::LayoutKind;
using layout::LayoutRules;
using layout::MatrixLayout;
using layout::TypeLayout;

const LayoutRules& k140 = LayoutRules::std140();
const LayoutRules& k430 = LayoutRules::std430();

// float3 is aligned like a float4 but 12 bytes long: a float packs into its last 4 bytes, another float3 does not.
struct HostVec3 {
    float a[3];
    float b;
    float c[3];
    float pad0;
    float d[2];
    float pad1[2];
    float e[3];
    float pad2;
};
static_assert(offsetof(HostVec3, b) == 12 && offsetof(HostVec3, c) == 16 && offsetof(HostVec3, d) == 32 &&
              offsetof(HostVec3, e) == 48 && sizeof(HostVec3) == 64);

TEST(LayoutRules, Vec3PaddingIsTheSameInStd140AndStd430) {
    auto f = checkForLayout("struct V { float3 a; float b; float3 c; float2 d; float3 e; };\ntypealias T = V;\n");
    for (const LayoutRules* rules : {&k140, &k430}) {
        TypeLayout l = f.layout("T", *rules);
        SCOPED_TRACE(rules->name());
        EXPECT_EQ(offsetOf(l, "a"), offsetof(HostVec3, a));
        EXPECT_EQ(offsetOf(l, "b"), offsetof(HostVec3, b));
        EXPECT_EQ(offsetOf(l, "c"), offsetof(HostVec3, c));
        EXPECT_EQ(offsetOf(l, "d"), offsetof(HostVec3, d));
        EXPECT_EQ(offsetOf(l, "e"), offsetof(HostVec3, e));
        EXPECT_EQ(l.findField("a")->size, 12u);
        EXPECT_EQ(l.findField("a")->alignment, 16u);
        EXPECT_EQ(l.size, sizeof(HostVec3));
        EXPECT_EQ(l.alignment, 16u);
    }
    // The scalar rule has no vec3 padding.
    TypeLayout s = f.layout("T", LayoutRules::scalar());
    EXPECT_EQ(offsetOf(s, "c"), 16u);
    EXPECT_EQ(offsetOf(s, "d"), 28u);
    EXPECT_EQ(offsetOf(s, "e"), 36u);
    EXPECT_EQ(s.size, 48u);
}

struct Host140Float {  // std140: every array element takes 16 bytes
    struct Element {
        float v;
        float pad[3];
    } x[4];
    float y;
    float pad[3];
};
struct Host430Float {
    float x[4];
    float y;
};
static_assert(offsetof(Host140Float, y) == 64 && sizeof(Host140Float) == 80);
static_assert(offsetof(Host430Float, y) == 16 && sizeof(Host430Float) == 20);

TEST(LayoutRules, ScalarArraysHaveStride16InStd140And4InStd430) {
    auto f = checkForLayout("struct A { float x[4]; float y; };\ntypealias T = A;\n");
    TypeLayout l140 = f.layout("T", k140);
    const TypeLayout* x = l140.findField("x");
    ASSERT_NE(x, nullptr);
    EXPECT_EQ(x->kind, LayoutKind::Array);
    EXPECT_EQ(x->arrayCount, 4u);
    EXPECT_EQ(x->arrayStride, sizeof(Host140Float::Element));
    EXPECT_EQ(x->size, 64u);
    EXPECT_EQ(offsetOf(l140, "y"), offsetof(Host140Float, y));
    EXPECT_EQ(l140.size, sizeof(Host140Float));

    TypeLayout l430 = f.layout("T", k430);
    EXPECT_EQ(l430.findField("x")->arrayStride, sizeof(float));
    EXPECT_EQ(offsetOf(l430, "y"), offsetof(Host430Float, y));
    EXPECT_EQ(l430.size, sizeof(Host430Float));
    EXPECT_EQ(l430.alignment, alignof(Host430Float));
}

struct Host140Nested {
    float x;
    float pad0[3];
    struct {
        float a;
        float pad[3];
    } i;  // std140 rounds a struct's alignment and size to 16
    float y;
    float pad1[3];
};
struct Host430Nested {
    float x;
    struct {
        float a;
    } i;
    float y;
};
static_assert(offsetof(Host140Nested, i) == 16 && offsetof(Host140Nested, y) == 32 && sizeof(Host140Nested) == 48);
static_assert(offsetof(Host430Nested, i) == 4 && offsetof(Host430Nested, y) == 8 && sizeof(Host430Nested) == 12);

TEST(LayoutRules, NestedStructsAndTheMemberAfterThem) {
    auto f = checkForLayout(
        "struct Inner { float a; };\nstruct Outer { float x; Inner i; float y; };\ntypealias T = Outer;\n");
    TypeLayout l140 = f.layout("T", k140);
    EXPECT_EQ(offsetOf(l140, "i"), offsetof(Host140Nested, i));
    EXPECT_EQ(offsetOf(l140, "i.a"), offsetof(Host140Nested, i));
    EXPECT_EQ(l140.findField("i")->size, 16u);
    EXPECT_EQ(offsetOf(l140, "y"), offsetof(Host140Nested, y));
    EXPECT_EQ(l140.size, sizeof(Host140Nested));
    TypeLayout l430 = f.layout("T", k430);
    EXPECT_EQ(offsetOf(l430, "i"), offsetof(Host430Nested, i));
    EXPECT_EQ(offsetOf(l430, "y"), offsetof(Host430Nested, y));
    EXPECT_EQ(l430.size, sizeof(Host430Nested));
}

struct Host430StructArray {
    struct P {
        float a, b;
    } ps[3];
    float t[2];
};
static_assert(offsetof(Host430StructArray, t) == 24 && sizeof(Host430StructArray) == 32);

TEST(LayoutRules, ArraysOfStructs) {
    auto f = checkForLayout("struct P { float a; float b; };\nstruct L { P ps[3]; float2 t; };\ntypealias T = L;\n");
    TypeLayout l140 = f.layout("T", k140);
    EXPECT_EQ(l140.findField("ps")->arrayStride, 16u);  // P is 8 bytes of data, rounded to 16
    EXPECT_EQ(offsetOf(l140, "t"), 48u);
    EXPECT_EQ(l140.size, 64u);
    TypeLayout l430 = f.layout("T", k430);
    EXPECT_EQ(l430.findField("ps")->arrayStride, sizeof(Host430StructArray::P));
    EXPECT_EQ(offsetOf(l430, "t"), offsetof(Host430StructArray, t));
    EXPECT_EQ(l430.size, sizeof(Host430StructArray));
    const TypeLayout& elem = l430.findField("ps")->element.at(0);
    EXPECT_EQ(elem.kind, LayoutKind::Struct);
    EXPECT_EQ(offsetOf(elem, "b"), offsetof(Host430StructArray::P, b));
}

// Facet's default: row-major, so the host mirror of a float3x4 is `float m[3][4]`, indexed as the shader does.
struct HostRowMajor {
    float m[3][4];  // float3x4: 3 rows of float4
    float n[4][4];  // float4x3: 4 rows of float3, each padded to 16
};
static_assert(offsetof(HostRowMajor, n) == 48 && sizeof(HostRowMajor) == 112);

TEST(LayoutRules, MatricesAreRowMajorByDefault) {
    auto f = checkForLayout("struct M { float3x4 m; float4x3 n; };\ntypealias T = M;\n");
    for (const LayoutRules* rules : {&k140, &k430}) {
        SCOPED_TRACE(rules->name());
        TypeLayout l = f.layout("T", *rules);
        const TypeLayout* m = l.findField("m");
        EXPECT_EQ(m->kind, LayoutKind::Matrix);
        EXPECT_EQ(m->matrixLayout, MatrixLayout::RowMajor);
        EXPECT_EQ(m->matrixStride, sizeof(HostRowMajor::m[0]));
        EXPECT_EQ(m->size, sizeof(HostRowMajor::m));
        EXPECT_EQ(offsetOf(l, "n"), offsetof(HostRowMajor, n));
        EXPECT_EQ(l.findField("n")->matrixStride, 16u);  // a float3 row padded like a vec3 array element
        EXPECT_EQ(l.size, sizeof(HostRowMajor));
    }
}

TEST(LayoutRules, MatrixModifiersChooseTheStoredVectors) {
    auto f = checkForLayout(
        "struct M { row_major float2x3 r; column_major float2x3 c; float2x2 d; column_major float4x3 e[2]; };\n"
        "typealias T = M;\n");
    TypeLayout l140 = f.layout("T", k140);
    const TypeLayout* r = l140.findField("r");
    const TypeLayout* c = l140.findField("c");
    EXPECT_EQ(r->matrixLayout, MatrixLayout::RowMajor);
    EXPECT_EQ(r->matrixStride, 16u);
    EXPECT_EQ(r->size, 32u);  // 2 rows of float3
    EXPECT_EQ(c->matrixLayout, MatrixLayout::ColumnMajor);
    EXPECT_EQ(c->matrixStride, 16u);
    EXPECT_EQ(c->size, 48u);  // 3 columns of float2, each rounded to 16 in std140
    EXPECT_EQ(offsetOf(l140, "c"), 32u);
    EXPECT_EQ(l140.findField("d")->size, 32u);
    EXPECT_EQ(offsetOf(l140, "d"), 80u);
    const TypeLayout* e = l140.findField("e");
    EXPECT_EQ(e->arrayStride, 48u);  // 3 columns of float4
    EXPECT_EQ(e->element.at(0).matrixLayout, MatrixLayout::ColumnMajor);
    EXPECT_EQ(offsetOf(l140, "e"), 112u);
    EXPECT_EQ(l140.size, 208u);

    TypeLayout l430 = f.layout("T", k430);
    EXPECT_EQ(l430.findField("c")->matrixStride, 8u);  // float2 columns are 8 bytes apart in std430
    EXPECT_EQ(l430.findField("c")->size, 24u);
    EXPECT_EQ(offsetOf(l430, "c"), 32u);
    EXPECT_EQ(l430.findField("d")->size, sizeof(float[2][2]));
    EXPECT_EQ(offsetOf(l430, "d"), 56u);
    EXPECT_EQ(offsetOf(l430, "e"), 80u);
    EXPECT_EQ(l430.size, 176u);
}

struct HostBool {
    uint32_t a;  // bool is 32 bits in a block
    uint32_t b;
    uint32_t pad[2];
    uint32_t c[3];
    uint32_t pad1;
};
static_assert(offsetof(HostBool, c) == 16 && sizeof(HostBool) == 32);

TEST(LayoutRules, BoolIsFourBytes) {
    auto f = checkForLayout("struct B { bool a; bool b; bool3 c; };\ntypealias T = B;\n");
    for (const LayoutRules* rules : {&k140, &k430}) {
        TypeLayout l = f.layout("T", *rules);
        EXPECT_EQ(l.findField("a")->size, 4u);
        EXPECT_EQ(offsetOf(l, "b"), offsetof(HostBool, b));
        EXPECT_EQ(offsetOf(l, "c"), offsetof(HostBool, c));
        EXPECT_EQ(l.size, sizeof(HostBool));
    }
}

struct alignas(32) HostHalfDouble {
    uint16_t a, b;  // half
    uint16_t pad0[2];
    uint16_t c[3];  // half3: 6 bytes, aligned to 8
    uint16_t pad1;
    double d;
    double pad2;
    double e[3];  // double3: 24 bytes, aligned to 32
};
static_assert(offsetof(HostHalfDouble, c) == 8 && offsetof(HostHalfDouble, d) == 16 &&
              offsetof(HostHalfDouble, e) == 32 && sizeof(HostHalfDouble) == 64);

TEST(LayoutRules, HalfAndDouble) {
    auto f = checkForLayout(
        "struct H { half a; half b; half3 c; double d; double3 e; };\n"
        "struct D { double x[2]; half2 y; };\ntypealias T = H;\ntypealias U = D;\n");
    for (const LayoutRules* rules : {&k140, &k430}) {
        TypeLayout l = f.layout("T", *rules);
        EXPECT_EQ(l.findField("a")->size, 2u);
        EXPECT_EQ(offsetOf(l, "b"), offsetof(HostHalfDouble, b));
        EXPECT_EQ(offsetOf(l, "c"), offsetof(HostHalfDouble, c));
        EXPECT_EQ(l.findField("c")->alignment, 8u);
        EXPECT_EQ(offsetOf(l, "d"), offsetof(HostHalfDouble, d));
        EXPECT_EQ(offsetOf(l, "e"), offsetof(HostHalfDouble, e));
        EXPECT_EQ(l.alignment, alignof(HostHalfDouble));
        EXPECT_EQ(l.size, sizeof(HostHalfDouble));
    }
    TypeLayout d140 = f.layout("U", k140);
    EXPECT_EQ(d140.findField("x")->arrayStride, 16u);
    EXPECT_EQ(offsetOf(d140, "y"), 32u);
    TypeLayout d430 = f.layout("U", k430);
    EXPECT_EQ(d430.findField("x")->arrayStride, 8u);
    EXPECT_EQ(offsetOf(d430, "y"), 16u);
    EXPECT_EQ(d430.size, 24u);  // rounded to the double's alignment
}

TEST(LayoutRules, ResourcesTakeNoBytes) {
    auto f = checkForLayout(
        "struct Mat { Texture2D t; SamplerState s; };\n"
        "struct S { float a; Mat m; Texture2D maps[3]; float b; };\ntypealias T = S;\n");
    TypeLayout l = f.layout("T", k140);
    EXPECT_EQ(offsetOf(l, "b"), 4u);  // a struct without data moves nothing, as the emitted GLSL drops it
    EXPECT_EQ(l.size, 16u);
    EXPECT_FALSE(l.findField("m")->hasData);
    EXPECT_TRUE(l.findField("m")->hasResources);
    const TypeLayout* maps = l.findField("maps");
    EXPECT_EQ(maps->arrayCount, 3u);
    EXPECT_EQ(maps->element.at(0).resourceClass, layout::ResourceClass::SampledTexture);
}

}  // namespace
}  // namespace facet::compiler::testing
