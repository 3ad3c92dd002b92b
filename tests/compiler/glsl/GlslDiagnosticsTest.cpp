// What the GLSL targets cannot express yet is an E0002 diagnostic at the construct, never a crash or wrong code.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "Facetc.h"

namespace facet::compiler::driver {
namespace {

FacetcResult emit(const std::string& name, const std::string& source, const std::string& target,
                    std::vector<std::string> extra) {
    const std::filesystem::path dir = std::filesystem::path(FACET_TEST_OUTPUT_DIR) / "glsl-diagnostics";
    std::filesystem::create_directories(dir);
    const std::filesystem::path file = dir / (name + ".slang");
    std::ofstream(file, std::ios::binary) << source;
    extra.insert(extra.begin(), {file.string(), "-target", target});
    auto options = parseOptions(extra);
    EXPECT_TRUE(options.ok());
    return runFacetc(options.value());
}

TEST(GlslDiagnostics, ResourceHoldingValueReturned) {
    FacetcResult r = emit("returned", R"(
struct M {
    Texture2D t; SamplerState s;
    M self() { return this; }
};
ParameterBlock<M> gA;
[shader("fragment")] float4 fs(float2 uv : TEXCOORD0) : SV_Target {
    M m = gA.self();
    return m.t.Sample(m.s, uv);
}
)",
                            "glsl-vk", {"-entry", "fs", "-stage", "fragment"});
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("returned.slang:8:11: error E0002"), std::string::npos) << r.diagnostics;
    EXPECT_EQ(r.diagnostics.find("E0999"), std::string::npos) << r.diagnostics;
}

TEST(GlslDiagnostics, BoolVarying) {
    FacetcResult r = emit("boolvarying", R"(
[shader("fragment")] float4 fs(bool b : FLAG) : SV_Target { return b ? 1 : 0; }
)",
                            "glsl-gl", {"-entry", "fs"});
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("error E0002"), std::string::npos) << r.diagnostics;
    EXPECT_NE(r.diagnostics.find("bool"), std::string::npos) << r.diagnostics;
}

TEST(GlslDiagnostics, LayoutRefusalsAreLocatedAtTheParameter) {
    // Shader parameters the binding layout cannot express: E0002 at the parameter's name, on both targets.
    const std::pair<const char*, const char*> cases[] = {
        {"unsized-resources", "Texture2D textures[];\nSamplerState s;\n"
                              "[numthreads(1,1,1)] void main() { outputBuffer[0] = textures[1].SampleLevel(s, float2(0), 0).x; }\n"},
        {"cbuffer-resources", "cbuffer Constants { float4 k; Texture2D t; SamplerState s; };\n"
                              "[numthreads(1,1,1)] void main() { outputBuffer[0] = k.x + t.SampleLevel(s, float2(0), 0).x; }\n"},
        {"parameter-block-array", "struct M { float4 c; }; ParameterBlock<M> blocks[2];\n"
                                  "[numthreads(1,1,1)] void main() { outputBuffer[0] = blocks[1].c.x; }\n"},
    };
    for (const auto& [name, body] : cases)
        for (const char* target : {"glsl-vk", "glsl-gl"}) {
            FacetcResult r = emit(name, std::string("RWStructuredBuffer<float> outputBuffer;\n") + body, target,
                                  {"-entry", "main", "-stage", "compute"});
            EXPECT_FALSE(r.succeeded()) << name;
            EXPECT_NE(r.diagnostics.find(std::string(name) + ".slang:2:"), std::string::npos) << r.diagnostics;
            EXPECT_NE(r.diagnostics.find("error E0002"), std::string::npos) << r.diagnostics;
            EXPECT_NE(r.diagnostics.find("not supported"), std::string::npos) << r.diagnostics;
        }
}

TEST(GlslDiagnostics, UnknownSystemValue) {
    FacetcResult r = emit("sv", R"(
[shader("fragment")] float4 fs(uint c : SV_InnerCoverage) : SV_Target { return c; }
)",
                            "glsl-vk", {"-entry", "fs"});
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("SV_InnerCoverage"), std::string::npos) << r.diagnostics;
}

TEST(GlslDiagnostics, SpirvNeedsAnOutputFile) {
    FacetcResult r = emit("spirv", "[numthreads(1,1,1)] void cs() {}\n", "spirv", {"-entry", "cs"});
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("-o"), std::string::npos) << r.diagnostics;
}

TEST(GlslDiagnostics, SpirvAndSpirvAsm) {
    const std::string out = (std::filesystem::path(FACET_TEST_OUTPUT_DIR) / "glsl-diagnostics" / "cs.spv").string();
    FacetcResult bin = emit(
        "cs",
        "RWStructuredBuffer<uint> b; [numthreads(4,1,1)] void cs(uint3 id : SV_DispatchThreadID) { b[id.x] = id.x; }\n",
        "spirv", {"-entry", "cs", "-o", out});
    ASSERT_TRUE(bin.succeeded()) << bin.diagnostics;
    EXPECT_GT(std::filesystem::file_size(out), 100u);
    FacetcResult text = emit(
        "cs",
        "RWStructuredBuffer<uint> b; [numthreads(4,1,1)] void cs(uint3 id : SV_DispatchThreadID) { b[id.x] = id.x; }\n",
        "spirv-asm", {"-entry", "cs"});
    ASSERT_TRUE(text.succeeded()) << text.diagnostics;
    EXPECT_NE(text.output.find("OpEntryPoint GLCompute"), std::string::npos) << text.output;
}

TEST(GlslDiagnostics, SeveralEntriesWriteOneFileEach) {
    const std::filesystem::path dir = std::filesystem::path(FACET_TEST_OUTPUT_DIR) / "glsl-diagnostics";
    const std::string out = (dir / "pair.glsl").string();
    FacetcResult r =
        emit("pair", R"(
[shader("vertex")] float4 vs(float3 p : POSITION) : SV_Position { return float4(p, 1); }
[shader("fragment")] float4 fs() : SV_Target { return 1; }
)",
             "glsl-gl", {"-o", out});
    // Without -entry every [shader] function is compiled; one -o for the program names a file per entry.
    ASSERT_TRUE(r.succeeded()) << r.diagnostics;
    EXPECT_TRUE(std::filesystem::exists(dir / "pair.vs.glsl"));
    EXPECT_TRUE(std::filesystem::exists(dir / "pair.fs.glsl"));
    EXPECT_EQ(r.output, "");
}

}  // namespace
}  // namespace facet::compiler::driver
