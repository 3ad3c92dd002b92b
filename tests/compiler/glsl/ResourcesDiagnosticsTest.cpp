// What the GLSL targets cannot give for the resources family is a located E0002 naming the feature and the
// target: ray tracing reached by code generation (TraceRay, RayQuery methods, the system values of ray
// tracing stages), and comparison sampling through a combined Sampler2D (GLSL's
// sampler2D cannot compare). The same module without the reaching call compiles.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "Facetc.h"

namespace facet::compiler::driver {
namespace {

FacetcResult emit(const std::string& name, const std::string& source, const std::string& target) {
    const std::filesystem::path dir = std::filesystem::path(FACET_TEST_OUTPUT_DIR) / "resources-diagnostics";
    std::filesystem::create_directories(dir);
    const std::filesystem::path file = dir / (name + ".slang");
    std::ofstream(file, std::ios::binary) << source;
    auto options = parseOptions({file.string(), "-target", target, "-entry", "main", "-stage", "compute"});
    EXPECT_TRUE(options.ok());
    return runFacetc(options.value());
}

constexpr const char* kTraceRay = R"(
RaytracingAccelerationStructure scene;
RWStructuredBuffer<float> output;
struct Payload { float t; };
float trace() {
    RayDesc ray = { float3(0.0, 0.0, 0.0), 0.0, float3(0.0, 0.0, 1.0), 10.0 };
    Payload p = { 0.0 };
    TraceRay(scene, RAY_FLAG_NONE, 0xFF, 0, 1, 0, ray, p);
    return p.t;
}
[numthreads(1, 1, 1)] void main() {
    output[0] = TRACE;
}
)";

std::string withCall(const char* call) {
    std::string s = kTraceRay;
    s.replace(s.find("TRACE"), 5, call);
    return s;
}

TEST(ResourcesDiagnostics, TraceRayReachedIsLocatedOnVulkan) {
    FacetcResult r = emit("trace-ray-vk", withCall("trace()"), "glsl-vk");
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("trace-ray-vk.slang:8:5: error E0002: ray tracing ('TraceRay') is not available on "
                                 "the Vulkan target"),
              std::string::npos)
        << r.diagnostics;
}

TEST(ResourcesDiagnostics, TraceRayReachedIsLocatedOnGl) {
    FacetcResult r = emit("trace-ray-gl", withCall("trace()"), "glsl-gl");
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("trace-ray-gl.slang:8:5: error E0002: ray tracing ('TraceRay') is not available on "
                                 "the GL target"),
              std::string::npos)
        << r.diagnostics;
}

TEST(ResourcesDiagnostics, TraceRayUnreachedCompiles) {
    FacetcResult r = emit("trace-ray-unreached", withCall("1.0"), "spirv-asm");
    EXPECT_TRUE(r.succeeded()) << r.diagnostics;
    FacetcResult gl = emit("trace-ray-unreached-gl", withCall("1.0"), "glsl-gl");
    EXPECT_TRUE(gl.succeeded()) << gl.diagnostics;
}

TEST(ResourcesDiagnostics, RayQueryMethodReachedIsLocated) {
    FacetcResult r = emit("ray-query", R"(
RaytracingAccelerationStructure scene;
RWStructuredBuffer<uint> output;
[numthreads(1, 1, 1)] void main() {
    RayQuery<RAY_FLAG_NONE> q;
    RayDesc ray = { float3(0.0, 0.0, 0.0), 0.0, float3(0.0, 0.0, 1.0), 10.0 };
    q.TraceRayInline(scene, RAY_FLAG_NONE, 0xFF, ray);
    output[0] = q.CommittedStatus();
}
)",
                          "glsl-vk");
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("ray-query.slang:7:5: error E0002: ray tracing ('TraceRayInline')"), std::string::npos)
        << r.diagnostics;
}

TEST(ResourcesDiagnostics, DispatchRaysIndexReachedIsLocated) {
    FacetcResult r = emit("dispatch-rays-index", R"(
RWStructuredBuffer<uint> output;
[numthreads(1, 1, 1)] void main() {
    output[0] = DispatchRaysIndex().x;
}
)",
                          "glsl-gl");
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("dispatch-rays-index.slang:4:17: error E0002: ray tracing ('DispatchRaysIndex') is "
                                 "not available on the GL target"),
              std::string::npos)
        << r.diagnostics;
}

TEST(ResourcesDiagnostics, AccelerationStructureNeverTracedCompiles) {
    // Passed along but never traced: nothing of ray tracing reaches the target (the parameter is a resource,
    // specialized away), and the structure has no binding.
    FacetcResult r = emit("acceleration-structure", R"(
RaytracingAccelerationStructure scene;
RWStructuredBuffer<uint> output;
uint use(RaytracingAccelerationStructure s) { return 1; }
[numthreads(1, 1, 1)] void main() {
    output[0] = use(scene);
}
)",
                          "spirv-asm");
    EXPECT_TRUE(r.succeeded()) << r.diagnostics;
}

TEST(ResourcesDiagnostics, ComparisonThroughSampler2DIsLocated) {
    FacetcResult r = emit("sampler2d-compare", R"(
Sampler2D<float> shadowMap;
RWStructuredBuffer<float> output;
[numthreads(1, 1, 1)] void main() {
    output[0] = shadowMap.SampleCmpLevelZero(float2(0.5, 0.5), 0.25);
}
)",
                          "glsl-vk");
    EXPECT_FALSE(r.succeeded());
    EXPECT_NE(r.diagnostics.find("sampler2d-compare.slang:5:17: error E0002"), std::string::npos) << r.diagnostics;
    EXPECT_NE(r.diagnostics.find("comparison sampling (SampleCmpLevelZero) of Sampler2D<float>"), std::string::npos)
        << r.diagnostics;
}

}  // namespace
}  // namespace facet::compiler::driver
