// What the GLSL targets cannot give for the core family's features (types of other widths on GL, double
// transcendental functions, wave reads of bools on GL) is a located E0002 naming the feature and the target,
// and the Vulkan flavour of the same code passes glslang.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "Facetc.h"

namespace facet::compiler::driver {
namespace {

FacetcResult emit(const std::string& name, const std::string& source, const std::string& target) {
    const std::filesystem::path dir = std::filesystem::path(FACET_TEST_OUTPUT_DIR) / "core-types-diagnostics";
    std::filesystem::create_directories(dir);
    const std::filesystem::path file = dir / (name + ".slang");
    std::ofstream(file, std::ios::binary) << source;
    auto options = parseOptions({file.string(), "-target", target, "-entry", "main", "-stage", "compute"});
    EXPECT_TRUE(options.ok());
    return runFacetc(options.value());
}

constexpr const char* kHalf = R"(
RWStructuredBuffer<float> output;
[numthreads(1, 1, 1)] void main() {
    half h = 1.5h;
    int16_t s = int16_t(3);
    output[0] = h * float(s);
}
)";

TEST(CoreTypesDiagnostics, HalfAndInt16OnGlNameTheTypeAndTheTarget) {
    FacetcResult r = emit("half-gl", kHalf, "glsl-gl");
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("half-gl.slang:4:5: error E0002: the type 'half' is not available on the GL target"),
              std::string::npos)
        << r.diagnostics;
    EXPECT_NE(r.diagnostics.find("'int16_t' is not available on the GL target"), std::string::npos) << r.diagnostics;
}

TEST(CoreTypesDiagnostics, HalfAndInt16OnVulkanCompile) {
    FacetcResult r = emit("half-vk", kHalf, "spirv-asm");
    EXPECT_TRUE(r.succeeded()) << r.diagnostics;
}

TEST(CoreTypesDiagnostics, DoubleSineIsLocated) {
    FacetcResult r = emit("double-sin", R"(
RWStructuredBuffer<float> output;
[numthreads(1, 1, 1)] void main() {
    double d = 0.5l;
    output[0] = float(sin(d));
}
)",
                            "glsl-vk");
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("double-sin.slang:5:23: error E0002"), std::string::npos) << r.diagnostics;
    EXPECT_NE(r.diagnostics.find("sin of double"), std::string::npos) << r.diagnostics;
}

TEST(CoreTypesDiagnostics, WaveReadOfBoolOnGlIsLocated) {
    FacetcResult r = emit("wave-bool", R"(
RWStructuredBuffer<uint> output;
[numthreads(4, 1, 1)] void main() {
    bool first = WaveReadLaneFirst(WaveGetLaneIndex() == 0);
    output[0] = first ? 1 : 0;
}
)",
                            "glsl-gl");
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("wave-bool.slang:4:18: error E0002"), std::string::npos) << r.diagnostics;
}

TEST(CoreTypesDiagnostics, GenericComparisonOfVectorsIsLocated) {
    FacetcResult r = emit("vector-compare", R"(
RWStructuredBuffer<uint> output;
bool before<T : IComparable>(T a, T b) { return a < b; }
[numthreads(1, 1, 1)] void main() {
    output[0] = before(float3(1, 2, 3), float3(3, 2, 1)) ? 1 : 0;
}
)",
                             "glsl-vk");
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("vector-compare.slang:3:49: error E0002: comparing 'float3' values through IComparable"),
              std::string::npos)
        << r.diagnostics;
}

TEST(CoreTypesDiagnostics, WaveOpsOnBothTargetsCompile) {
    const char* source = R"(
RWStructuredBuffer<uint> output;
[numthreads(8, 1, 1)] void main(uint3 id : SV_DispatchThreadID) {
    output[id.x] = WaveActiveSum(id.x) + WavePrefixSum(1u) + WaveActiveCountBits(id.x > 2) + WaveReadLaneAt(id.x, 1);
}
)";
    EXPECT_TRUE(emit("wave-vk", source, "spirv-asm").succeeded());
    EXPECT_TRUE(emit("wave-gl", source, "glsl-gl").succeeded());
}

}  // namespace
}  // namespace facet::compiler::driver
