// The located E0002s of the statement, matrix and system-value features: each construct Facet cannot
// translate exactly is reported at its place, never emitted as something else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "Facetc.h"

namespace facet::compiler::driver {
namespace {

FacetcResult compile(const std::string& name, const std::string& source, const std::string& target,
                       const std::string& entry, const std::string& stage) {
    const std::filesystem::path dir = std::filesystem::path(FACET_TEST_OUTPUT_DIR) / "glsl-stmts-diagnostics";
    std::filesystem::create_directories(dir);
    const std::filesystem::path file = dir / (name + ".slang");
    std::ofstream(file, std::ios::binary) << source;
    auto options = parseOptions({file.string(), "-target", target, "-entry", entry, "-stage", stage});
    EXPECT_TRUE(options.ok());
    return runFacetc(options.value());
}

void expectE0002(const FacetcResult& r, const std::string& where, const std::string& what) {
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find(where + ": error E0002"), std::string::npos) << r.diagnostics;
    EXPECT_NE(r.diagnostics.find(what), std::string::npos) << r.diagnostics;
    EXPECT_EQ(r.diagnostics.find("E0999"), std::string::npos) << r.diagnostics;
}

constexpr const char* kCompute = "RWStructuredBuffer<float> outputBuffer;\n";

TEST(StmtsDiagnostics, ViewIdOnGl) {
    const std::string source = R"(
float4 vs(float4 p : POSITION, uint view : SV_ViewID) : SV_Position { return p + float(view); }
)";
    expectE0002(compile("view-id", source, "glsl-gl", "vs", "vertex"), "view-id.slang:2:1", "multiview");
    EXPECT_TRUE(compile("view-id-vk", source, "glsl-vk", "vs", "vertex").succeeded());
}

TEST(StmtsDiagnostics, SeveralMatrixElementsOfACall) {
    expectE0002(compile("swizzle-of-call", std::string(kCompute) + R"(
float3x3 make() { return float3x3(1, 2, 3, 4, 5, 6, 7, 8, 9); }
[numthreads(1, 1, 1)] void cs() { outputBuffer[0] = make()._m00_m11.y; }
)", "glsl-vk", "cs", "compute"),
                "swizzle-of-call.slang:4:53", "several-element matrix swizzle");
}

TEST(StmtsDiagnostics, SeveralMatrixElementsAssignedInsideAnExpression) {
    expectE0002(compile("swizzle-in-expression", std::string(kCompute) + R"(
[numthreads(1, 1, 1)] void cs() {
    float2x2 m = float2x2(0, 0, 0, 0);
    float2 v = (m._m00_m11 = float2(1, 2));
    outputBuffer[0] = v.x + m[1][1];
}
)", "glsl-vk", "cs", "compute"),
                "swizzle-in-expression.slang:5:17", "several matrix elements inside an expression");
}

TEST(StmtsDiagnostics, RowOfAColumnMajorField) {
    expectE0002(compile("column-major-row", R"(
struct S { column_major float2x3 m; };
RWStructuredBuffer<S> outputBuffer;
[numthreads(1, 1, 1)] void cs() { outputBuffer[0].m[1] = float3(1, 2, 3); }
)", "glsl-gl", "cs", "compute"),
                "column-major-row.slang:4:35", "a row or a swizzle of a column_major field");
}

TEST(StmtsDiagnostics, ColumnMajorStorageWithoutAnLValue) {
    const std::string head = "struct S { column_major float2x2 m; column_major float2x2 a[2]; };\n"
                             "RWStructuredBuffer<S> outputBuffer;\nvoid bump(inout float2x2 m) { m[0][0] += 1; }\n";
    expectE0002(compile("column-major-inout", head + R"(
[numthreads(1, 1, 1)] void cs() { bump(outputBuffer[0].m); }
)", "glsl-vk", "cs", "compute"),
                "column-major-inout.slang:5:40", "to an out or inout parameter");
    expectE0002(compile("column-major-array-value", head + R"(
[numthreads(1, 1, 1)] void cs() { float2x2 copy[2] = outputBuffer[0].a; outputBuffer[0].m = copy[1]; }
)", "glsl-vk", "cs", "compute"),
                "column-major-array-value.slang:5:54", "a whole array of column_major matrices");
}

TEST(StmtsDiagnostics, LayoutQualifierFacetDoesNotFollow) {
    expectE0002(compile("layout-std430", R"(
layout(std430, binding = 0) RWStructuredBuffer<float> outputBuffer;
[numthreads(1, 1, 1)] void cs() { outputBuffer[0] = 1.0; }
)", "glsl-vk", "cs", "compute"),
                "layout-std430.slang:2:8", "the layout qualifier 'std430'");
}

TEST(StmtsDiagnostics, ImageCompoundAssignments) {
    const std::string head = "RWTexture2D<uint> img;\nRWStructuredBuffer<uint> counter;\n";
    expectE0002(compile("image-mod", head + R"(
[numthreads(1, 1, 1)] void cs() { img[uint2(0, 0)] %= 3u; }
)", "glsl-vk", "cs", "compute"),
                "image-mod.slang:4:35", "`%=` on a storage image element");
    expectE0002(compile("image-effects", head + R"(
[numthreads(1, 1, 1)] void cs() { uint i = 0; img[uint2(i++, 0)] += 3u; }
)", "glsl-vk", "cs", "compute"),
                "image-effects.slang:4:47", "a coordinate with effects");
    expectE0002(compile("image-component", "RWTexture2D<float4> img;\n" + std::string(R"(
[numthreads(1, 1, 1)] void cs() { img[uint2(0, 0)].y = 3.0; }
)"), "glsl-vk", "cs", "compute"),
                "image-component.slang:3:35", "part of a storage image element");
}

TEST(StmtsDiagnostics, ClipDistancesOverEight) {
    // SV_ClipDistance0..N share gl_ClipDistance; GL and Vulkan guarantee 8 of them.
    expectE0002(compile("clip-index", R"(
struct V { float4 p : SV_Position; float4 c0 : SV_ClipDistance0; float4 c1 : SV_ClipDistance1; float c2 : SV_ClipDistance2; };
V vs(float4 p : POSITION) { V v; v.p = p; v.c0 = p; v.c1 = p; v.c2 = p.x; return v; }
)", "glsl-vk", "vs", "vertex"),
                "clip-index.slang:3:1", "take 9 floats (at most 8)");
}

TEST(StmtsDiagnostics, ClipDistanceIndexTwice) {
    expectE0002(compile("clip-twice", R"(
struct V { float4 p : SV_Position; float c : SV_ClipDistance1; float d : SV_ClipDistance1; };
V vs(float4 p : POSITION) { V v; v.p = p; v.c = p.x; v.d = p.y; return v; }
)", "glsl-gl", "vs", "vertex"),
                "clip-twice.slang:3:1", "'SV_ClipDistance1' is given to two outputs");
}

TEST(StmtsDiagnostics, BlendIndexOnAVertexOutput) {
    expectE0002(compile("vk-index-vertex", R"(
struct V { float4 p : SV_Position; [[vk::location(2), vk::index(1)]] float4 c : COLOR; };
V vs(float4 p : POSITION) { V v; v.p = p; v.c = p; return v; }
)", "glsl-vk", "vs", "vertex"),
                "vk-index-vertex.slang:3:1", "only for fragment outputs");
}

}  // namespace
}  // namespace facet::compiler::driver
