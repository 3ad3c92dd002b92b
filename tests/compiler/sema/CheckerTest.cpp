// The checker on source text: the HLSL base (names, scopes, expressions, conversions, overloads, intrinsics,
// resources, statements). Each accept test also asserts a type the checker computed, and each reject test the
// exact code, so a checker that accepts or rejects everything fails them.
#include <gtest/gtest.h>

#include "SemaTestUtil.h"
#include "facet/compiler/sema/Builtins.h"

namespace facet::compiler::testing {
namespace {

// The type the checker gave the initializer of the local or global variable named `name`.
std::string initType(Checked& c, std::string_view name) {
    std::string found = "<not found>";
    std::function<void(const ast::Node&)> visit = [&](const ast::Node& n) {
        if (auto* v = n.as<ast::VarDecl>(); v && v->name.text() == name && v->init && v->init->type)
            found = ast::typeName(v->init->type);
    };
    ast::walkPreorder(*c.module, visit);
    return found;
}

TEST(Checker, SmokeAcceptsHlslBase) {
    auto c = checkSource(R"(
struct Light { float3 dir; float intensity; };
cbuffer PerFrame { float4x4 viewProj; Light sun; };
Texture2D albedoTex;
SamplerState samp;
float4 shade(float2 uv, float3 n) {
    float3 l = normalize(-sun.dir);
    float ndl = saturate(dot(n, l));
    float4 c = albedoTex.Sample(samp, uv);
    return float4(c.rgb * ndl * sun.intensity, c.a);
}
)");
    EXPECT_EQ(c->diagnostics(), "");
}

#define EXPECT_CLEAN(src)                               \
    do {                                                \
        auto c_ = checkSource(src);                     \
        EXPECT_EQ(c_->diagnostics(), "");               \
        size_t total_ = 0;                              \
        EXPECT_EQ(c_->untypedExprs(&total_), 0u);       \
        EXPECT_GT(total_, 0u);                          \
    } while (0)
#define EXPECT_CODES(src, codes_)                       \
    do {                                                \
        auto c_ = checkSource(src);                     \
        EXPECT_EQ(c_->codes(), codes_) << c_->diagnostics(); \
    } while (0)

TEST(Checker, InitializerTypesFollowHlslRules) {
    auto c = checkSource(R"(
static float3 v = float3(1, 2, 3);
static float4 a = v.xyzz;
static float b = v.x;
static float3 c = v * 2;
static int3 d = int3(1, 2, 3) + 1;
static float3 e = int3(1, 2, 3) * 0.5;
static uint f = 3u + 1;
static bool3 g = v > 1.0;
static float4x4 m;
static float4 h = mul(m, a);
static half k = 1.0h;
static double l = 1.0l;
static float2 q = m[0].zw;
static float r = m._m00 + m._11;
)");
    EXPECT_EQ(c->diagnostics(), "");
    EXPECT_EQ(initType(*c, "a"), "float4");
    EXPECT_EQ(initType(*c, "b"), "float");
    EXPECT_EQ(initType(*c, "c"), "float3");
    EXPECT_EQ(initType(*c, "d"), "int3");
    EXPECT_EQ(initType(*c, "e"), "float3");
    EXPECT_EQ(initType(*c, "f"), "uint");
    EXPECT_EQ(initType(*c, "g"), "bool3");
    EXPECT_EQ(initType(*c, "h"), "float4");
    EXPECT_EQ(initType(*c, "k"), "half");
    EXPECT_EQ(initType(*c, "l"), "double");
    EXPECT_EQ(initType(*c, "q"), "float2");
    EXPECT_EQ(initType(*c, "r"), "float");
}

TEST(Checker, ScopesAndShadowing) {
    EXPECT_CLEAN(R"(
static float x = 1;
float f(float y) {
    float x = y;           // shadows the global
    { int x = 2; x += 1; } // and this shadows the local
    for (int i = 0; i < 4; ++i) x += i;
    return x;
}
)");
    // A local is not visible after its block, nor a loop variable after its loop.
    EXPECT_CODES("float f() { { float t = 1; } return t; }", "E0301");
    EXPECT_CODES("float f() { for (int i = 0; i < 2; i++) {} return i; }", "E0301");
    // Use before declaration is fine at module level (Slang's rule).
    EXPECT_CLEAN("float f() { return g(); }\nfloat g() { return 1; }");
}

TEST(Checker, RedefinitionButOverloadingAndForwardDeclarations) {
    EXPECT_CLEAN("float f(float a) { return a; }\nfloat f(float2 a) { return a.x; }\nstruct S;\nstruct S { float x; };");
    EXPECT_CODES("static float a = 1;\nstatic int a = 2;", "E0303");
    EXPECT_CODES("float f() { float a = 1; float a = 2; return a; }", "E0303");
}

TEST(Checker, OverloadResolutionPicksTheCheapestConversion) {
    auto c = checkSource(R"(
int pick(int x) { return 1; }
float pick(float x) { return 2; }
float3 pick(float3 x) { return x; }
static int a = pick(1);
static float b = pick(1.0);
static float3 d = pick(float3(1, 1, 1));
static float e = pick(1u);
)");
    EXPECT_EQ(c->diagnostics(), "");
    EXPECT_EQ(initType(*c, "a"), "int");
    EXPECT_EQ(initType(*c, "b"), "float");
    EXPECT_EQ(initType(*c, "d"), "float3");
    EXPECT_EQ(initType(*c, "e"), "int");  // as Slang: same-size uint -> int (300) is cheaper than int -> float (400)
}

TEST(Checker, OverloadTiesAreAmbiguousUnlessOneIsMoreSpecific) {
    EXPECT_CODES("float f(float2 v) { return v.x; }\nfloat f(float3 v) { return v.x; }\nfloat g() { return f(1.0); }", "E0317");
    // A prototype and its definition are one function; a non-generic overload beats a generic one.
    EXPECT_CLEAN("float f(float x);\nfloat f(float x) { return x; }\nfloat g() { return f(1.0); }");
    EXPECT_CLEAN("T f<T>(T x) { return x; }\nfloat f(float x) { return x; }\nfloat g() { return f(1.0); }");
}

TEST(Checker, DefaultArgumentsAndOutParameters) {
    EXPECT_CLEAN(R"(
float scale(float x, float k = 2.0) { return x * k; }
void split(float3 v, out float x, inout float y) { x = v.x; y += v.y; }
float use() {
    float a, b = 0;
    split(float3(1, 2, 3), a, b);
    return scale(a) + scale(b, 3);
}
)");
    EXPECT_CODES("void set(out float x) { x = 1; }\nvoid use() { set(2.0); }", "E0310");
    EXPECT_CODES("float scale(float x, float k = 2.0) { return x * k; }\nfloat use() { return scale(); }", "E0306");
}

TEST(Checker, StructsMethodsStaticsConstructorsAndInitLists) {
    auto c = checkSource(R"(
struct Ray {
    float3 origin;
    float3 dir;
    static const int kBounces = 4;
    float3 at(float t) { return origin + dir * t; }
    static Ray make(float3 o) { Ray r; r.origin = o; r.dir = float3(0, 0, 1); return r; }
};
struct Counter {
    int n;
    __init(int start) { n = start; }
};
static Ray r0 = { float3(0, 0, 0), float3(1, 0, 0) };
static float3 p = r0.at(2.0);
static Ray r1 = Ray::make(float3(1, 1, 1));
static Ray r2 = Ray.make(float3(1, 1, 1));
static int b = Ray::kBounces;
static Counter k = Counter(3);
static float arr[3] = { 1, 2, 3 };
static Ray rays[2];
static float3 d = rays[1].dir;
)");
    EXPECT_EQ(c->diagnostics(), "");
    EXPECT_EQ(initType(*c, "p"), "float3");
    EXPECT_EQ(initType(*c, "r1"), "Ray");
    EXPECT_EQ(initType(*c, "b"), "int");
    EXPECT_EQ(initType(*c, "k"), "Counter");
    EXPECT_EQ(initType(*c, "d"), "float3");
    EXPECT_CODES("struct C { int n; __init(int s) { n = s; } };\nstatic C c = C(float3(1, 2, 3), 2);", "E0306");
}

TEST(Checker, TypedefsEnumsNamespacesCbuffers) {
    auto c = checkSource(R"(
typedef float3 Color;
typealias Vec2 = float2;
enum Mode { Opaque, Masked = 4, Blended };
enum class Filter : uint { Point, Linear };
namespace util { float half_(float x) { return x * 0.5; } struct Box { float3 lo; }; }
cbuffer Frame : register(b0) { float4x4 viewProj; float time; };
static Color tint = Color(1, 0, 0);
static Vec2 uv = Vec2(0, 1);
static int m = Masked;
static Mode mode = Mode.Blended;
static Filter fil = Filter.Linear;
static float h = util::half_(time);
static util::Box box;
static int arr[Blended];
)");
    EXPECT_EQ(c->diagnostics(), "");
    EXPECT_EQ(initType(*c, "tint"), "float3");
    EXPECT_EQ(initType(*c, "mode"), "Mode");
    EXPECT_EQ(initType(*c, "h"), "float");
    // Masked = 4, so Blended = 5: the array size evaluates the enum.
    std::string arrType;
    ast::walkPreorder(*c->module, [&](const ast::Node& n) {
        if (auto* v = n.as<ast::VarDecl>(); v && v->name.text() == "arr") arrType = ast::typeName(v->checked->type);
    });
    EXPECT_EQ(arrType, "int[5]");
    EXPECT_CODES("enum class F { A };\nstatic F f = A;", "E0301");  // scoped cases need their enum
}

TEST(Checker, ResourcesAndIntrinsics) {
    EXPECT_CLEAN(R"(
Texture2D<float4> albedo;
Texture2DArray layers;
TextureCube sky;
Texture3D<float> volume;
SamplerState samp;
SamplerComparisonState shadowSamp;
Texture2D<float> shadowMap;
StructuredBuffer<float4> lights;
RWStructuredBuffer<uint> counters;
ByteAddressBuffer raw;
RWByteAddressBuffer rawOut;
RWTexture2D<float4> target;
groupshared uint shared[64];

[numthreads(8, 8, 1)]
void main(uint3 id : SV_DispatchThreadID, uint3 gtid : SV_GroupThreadID) {
    float2 uv = float2(id.xy) / 512.0;
    float4 c = albedo.Sample(samp, uv) + albedo.SampleLevel(samp, uv, 0) + albedo.SampleGrad(samp, uv, ddx(uv), ddy(uv));
    c += layers.Sample(samp, float3(uv, 1)) + sky.Sample(samp, normalize(float3(uv, 1)));
    float s = shadowMap.SampleCmp(shadowSamp, uv, 0.5) + volume.Sample(samp, float3(uv, 0));
    float4 texel = albedo.Load(int3(id.xy, 0));
    uint w, h;
    albedo.GetDimensions(w, h);
    uint old;
    InterlockedAdd(counters[id.x], 1, old);
    InterlockedMax(shared[gtid.x], id.x);
    GroupMemoryBarrierWithGroupSync();
    uint bits = raw.Load(id.x * 4) + countbits(id.x) + asuint(s);
    rawOut.Store2(0, uint2(bits, old));
    float3 n = normalize(cross(float3(1, 0, 0), float3(0, 1, 0)));
    float v = pow(saturate(dot(n, n)), 2) + length(n) + distance(n, n) + smoothstep(0, 1, s) + fmod(s, 2.0);
    float3 r = reflect(n, n) + refract(n, n, 1.5) + lerp(n, n, 0.5) + abs(n) + sign(n) + frac(n) + floor(n) + ceil(n);
    float3x3 m = transpose(float3x3(1, 0, 0, 0, 1, 0, 0, 0, 1));
    v += determinant(m) + exp(v) + exp2(v) + log(v) + log2(v) + sqrt(v) + rsqrt(v) + sin(v) + cos(v) + atan2(v, v);
    bool any3 = any(n > 0) && all(n >= 0);
    target[id.xy] = c * v + texel + lights[0] + float4(r, 1) + asfloat(bits) + step(0.5, s) + clamp(v, 0, 1) + min(v, 1) + max(v, 0);
    counters[0] = uint(any3);
}
)");
    EXPECT_CODES("Texture2D t; SamplerState s; float4 f() { return t.Sample(s, 1, 2, 3, 4); }", "E0306");
    EXPECT_CODES("Texture2D t; float4 f() { return t.Fly(); }", "E0305");
    EXPECT_CODES("float f(float3 a) { return dot(a); }", "E0306");
    EXPECT_CODES("StructuredBuffer<uint> b; void f() { b[0] = 1; }", "E0310");
    EXPECT_CODES("float4 f(float3x4 m, float3 v) { return mul(m, v); }", "E0306");
}

TEST(Checker, CallsRecordTheIntrinsicTheyResolvedTo) {
    auto c = checkSource("float f(float3 a) { return dot(a, a) + length(a); }\nfloat g(float3 a) { return f(a); }\n");
    ASSERT_EQ(c->diagnostics(), "");
    std::string names;
    ast::walkPreorder(*c->module, [&](const ast::Node& n) {
        if (auto* call = n.as<ast::CallExpr>()) {
            const sema::Intrinsic* in = c->checker->resolvedIntrinsic(call);
            names += in ? std::string(in->name) + " " : "user ";
        }
    });
    EXPECT_EQ(names, "dot length user ");
}

TEST(Checker, StatementsAndControlFlow) {
    EXPECT_CLEAN(R"(
float4 main(float4 pos : SV_Position, uint vid : SV_VertexID) : SV_Target {
    float acc = 0;
    [unroll] for (int i = 0; i < 4; i++) { if (i == 2) continue; acc += i; }
    int k = 0;
    while (k < 10) { k++; if (k > 5) break; }
    do { k--; } while (k > 0);
    switch (vid) {
    case 0: acc += 1; break;
    case 1:
    case 2: acc += 2; break;
    default: break;
    }
    if (acc < 0) discard;
    return acc > 1 ? float4(1, 1, 1, 1) : pos;
}
)");
    EXPECT_CODES("void f() { continue; }", "E0311");
    EXPECT_CODES("void f() { return 1; }", "E0312");
    EXPECT_CODES("struct S { float x; };\nvoid f(S s) { if (s) {} }", "E0304");
    EXPECT_CODES("float f(float3 v) { if (v) return 1; return 0; }", "E0304");
    EXPECT_CODES("struct S { float x; };\nfloat f(S s) { return s; }", "E0304");
}

TEST(Checker, ErrorsAreRecoveredWithoutCascades) {
    // One undeclared name yields one error, though its value flows through operators, calls and members.
    EXPECT_CODES(R"(
float f() {
    float3 v = normalize(missing * 2 + float3(1, 2, 3)).xyz;
    float w = v.x + missing2.y.z;
    return w;
}
)", "E0301 E0301");
}

TEST(Checker, OperatorsRejectWhatHlslRejects) {
    EXPECT_CODES("struct S { float x; };\nfloat f(S a, S b) { return a + b; }", "E0309");
    EXPECT_CODES("float3 f(float3 a) { return ~a; }", "E0309");
    EXPECT_CODES("float f(float a) { a <<= 1; return a; }", "E0309");
    EXPECT_CODES("float3 f(float3x3 m, float3 v) { return m + v; }", "E0309");
    EXPECT_CODES("void f() { 1 = 2; }", "E0310");
    EXPECT_CODES("float4 f(float4 v) { v.xx = float2(1, 2); return v; }", "E0310");
    EXPECT_CLEAN("float4 f(float4 v) { v.xy = float2(1, 2); v.w++; return v; }");
    EXPECT_CODES("float4 g; void f() { g = 1; }", "E0310");  // globals are uniform
    EXPECT_CLEAN("static float4 g; groupshared float s; void f() { g = 1; s = 2; }");
}

TEST(Checker, PropertiesSubscriptsAndTypeTests) {
    auto c = checkSource(R"(
struct Packed {
    uint flag;
    property uint high { get { return flag >> 16; } set { flag = (flag & 0xFFFF) | (newValue << 16); } }
    property low : uint { get { return flag & 0xFFFF; } }
    int val[12];
    __subscript(int i) -> int { get { return val[i]; } set { val[i] = newValue; } }
};
interface IShape { property float area { get; } };
struct Square : IShape { float side; property float area { get { return side * side; } } };
static Packed p;
static uint h = p.high;
static int e = p[3];
void set() { p.high = 2; p[1] = 4; }
bool isSquare(IShape s) { return s is Square; }
)");
    EXPECT_EQ(c->diagnostics(), "");
    EXPECT_EQ(initType(*c, "h"), "uint");
    EXPECT_EQ(initType(*c, "e"), "int");
    EXPECT_CODES("struct P { uint f; property uint low { get { return f; } } };\nstatic P p;\nvoid g() { p.low = 1; }", "E0336");
    EXPECT_CODES("struct P { property uint low { get { return missing; } } };", "E0301");
    EXPECT_CODES("interface IShape { property float area { get; } };\nstruct Blob : IShape { float volume; };", "E0401");
}

TEST(Checker, CastsAndConstructors) {
    EXPECT_CLEAN(R"(
struct S { float x; float y; };
float4 f(float3 v, int i) {
    float a = (float)i;
    int3 b = (int3)v;
    S s = (S)0;
    S t = S(1, 2);
    float2 c = (float2)v;
    float4 d = float4(v, 1) + float4(c, c) + float4(1);
    return d + a + b.x + s.x + t.y;
}
)");
    EXPECT_CODES("struct S { float x; float y; };\nstatic S s = S(1, 2, 3);", "E0315");
    EXPECT_CODES("static float3x3 m = float3x3(1, 2);", "E0315");
    EXPECT_CODES("Texture2D t; static float3 v = (float3)t;", "E0304");
}

}  // namespace
}  // namespace facet::compiler::testing
