// The quad light on every backend: tests/quad-light/shaders/quad_eval.slang evaluates every case of
// quadTestCases() in a compute shader, through QuadLight.illuminate (the BxDF's extension) and through the
// free function the uber design calls. On each backend the two must agree, match the double-precision
// replica of the algorithm (the GPU's float error), the closed form for squares straight above, and Monte
// Carlo of the BRDFs (exact for Lambertian up to noise; the LTC's approximation error for GGX and the
// metallic-roughness mix). The forward pass with a quad light also becomes a program on each device.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

#include "GpuHarness.h"
#include "QuadLibrary.h"
#include "QuadReference.h"
#include "facet/rhi/reflect/ReflectedProgram.h"

namespace facet::test {
namespace {

using namespace rhi;
namespace fc = compiler;

constexpr uint32_t kCaseFloat4s = 8;

/// Relative tolerances (of the reference, plus 1e-4 absolute), stated in docs/quad-light.md.
constexpr double kFloatTolerance = 2e-3;    // GPU float against the double replica of the same algorithm
constexpr double kClosedFormTolerance = 1e-3;
constexpr double kLambertMcTolerance = 4e-3;  // exact integral against 2^18-sample Monte Carlo
constexpr double kLtcTolerance = 0.08;      // the LTC approximation (largest measured: 6.4%)

std::vector<float> packCases(const std::vector<QuadCase>& cases, uint32_t padded) {
    std::vector<float> data(size_t(padded) * kCaseFloat4s * 4, 0.0f);
    for (size_t i = 0; i < cases.size(); ++i) {
        const QuadCase& c = cases[i];
        float* f = &data[i * kCaseFloat4s * 4];
        auto put = [&](int slot, Vec3 v, double w) {
            f[slot * 4 + 0] = float(v.x), f[slot * 4 + 1] = float(v.y), f[slot * 4 + 2] = float(v.z);
            f[slot * 4 + 3] = float(w);
        };
        for (int k = 0; k < 4; ++k) put(k, c.corners[k], 1.0);
        put(4, c.position, double(int(c.bxdf)));
        put(5, c.normal, c.roughness);
        put(6, c.wo, c.metallic);
        put(7, Vec3{1, 1, 1}, c.radiance);
    }
    return data;
}

/// Compiles quad_eval for the backend, runs every case, returns the result float4s (2 per case).
Result<std::vector<float>> runCases(Device& device, Backend backend, const std::vector<QuadCase>& cases) {
    fc::SessionDesc desc = librarySessionDesc();
    desc.searchPaths.insert(desc.searchPaths.begin(), std::string(FACET_SOURCE_DIR) + "/tests/quad-light/shaders");
    fc::Session session(desc);
    auto module = session.loadModule("quad_eval");
    if (!module.ok()) return module.error();
    auto entry = session.findEntryPoint(*module.value(), "quadEval");
    if (!entry.ok()) return entry.error();
    fc::ProgramRequest request;
    request.entryPoints = {entry.value()};
    request.target = backend == Backend::Vulkan ? fc::Target::Spirv : fc::Target::GlslOpenGL;
    auto compiled = session.compileProgram(request);
    if (!compiled.ok()) return compiled.error();
    const fc::CompiledProgram& program = *compiled.value();
    if (program.bindings.blocks.size() != 1) return makeError("quad_eval should have one (loose) block");

    auto shader = reflect::createProgram(device, program, "quad_eval");
    if (!shader.ok()) return shader.error();
    auto pipeline = device.createComputePipeline({shader.value().program, "quad_eval"});
    if (!pipeline.ok()) return pipeline.error();

    const uint32_t groupSize = shader.value().threadGroupSize[0];  // quad_eval's [numthreads(64, 1, 1)]
    uint32_t groups = uint32_t((cases.size() + groupSize - 1) / groupSize);
    uint32_t padded = groups * groupSize;
    std::vector<float> input = packCases(cases, padded);
    auto in = device.createBuffer({input.size() * 4, BufferUsage::Storage, MemoryLocation::DeviceLocal, "cases"},
                                  input.data());
    if (!in.ok()) return in.error();
    uint64_t outBytes = uint64_t(padded) * 2 * 16;
    auto out = device.createBuffer(
        {outBytes, BufferUsage::Storage | BufferUsage::CopySource, MemoryLocation::DeviceLocal, "results"});
    if (!out.ok()) return out.error();
    auto block = device.createParameterBlock(shader.value().blockLayouts[0]);
    if (!block.ok()) return block.error();
    const std::vector<fc::layout::SlotLayout>& slots = program.bindings.blocks[0].layout.slots;
    for (uint32_t s = 0; s < slots.size(); ++s) {
        if (slots[s].name == "gCases") FACET_TRY(block.value()->setStorageBuffer(s, in.value()));
        else if (slots[s].name == "gResults") FACET_TRY(block.value()->setStorageBuffer(s, out.value()));
        else return makeError("unexpected slot " + slots[s].name);
    }
    FACET_TRY(block.value()->commit());

    auto encoder = device.createCommandEncoder();
    encoder->setPipeline(pipeline.value());
    encoder->setBlock(0, block.value());
    encoder->dispatch(groups);
    auto list = encoder->finish();
    if (!list.ok()) return list.error();
    auto submitted = device.submit(list.value());
    if (!submitted.ok()) return submitted.error();
    FACET_TRY(device.waitIdle());
    auto bytes = device.readBuffer(out.value(), 0, outBytes);
    if (!bytes.ok()) return bytes.error();
    std::vector<float> results(outBytes / 4);
    std::memcpy(results.data(), bytes.value().data(), outBytes);
    return results;
}

/// The forward pass with a quad light as a program on the device (SPIR-V on Vulkan, GLSL on GL).
Status createForwardProgram(Device& device, Backend backend) {
    fc::Session session(librarySessionDesc());
    auto compiled = compileForward(session, true, kQuadLights,
                                   backend == Backend::Vulkan ? fc::Target::Spirv : fc::Target::GlslOpenGL);
    if (!compiled.ok()) return compiled.error();
    auto program = reflect::createProgram(device, *compiled.value(), "forward with a quad light");
    if (!program.ok()) return program.error();
    GraphicsPipelineDesc pipelineDesc;
    pipelineDesc.program = program.value().program;
    pipelineDesc.label = "forward with a quad light";
    // forward.slang's VertexInput: one interleaved buffer, stride 48 (docs/shaderlib.md).
    pipelineDesc.vertexBuffers = {{48, false}};
    auto attributes = reflect::vertexAttributes(program.value(), {{"POSITION", 0, VertexFormat::Float3, 0},
                                                                  {"NORMAL", 0, VertexFormat::Float3, 12},
                                                                  {"TEXCOORD0", 0, VertexFormat::Float2, 24},
                                                                  {"TANGENT", 0, VertexFormat::Float4, 32}});
    if (!attributes.ok()) return attributes.error();
    pipelineDesc.attributes = attributes.value();
    auto pipeline = device.createGraphicsPipeline(pipelineDesc);
    if (!pipeline.ok()) return pipeline.error();
    return Status();
}

/// Monte Carlo references, computed once for all backends.
const std::vector<std::array<double, 3>>& monteCarloReferences(const std::vector<QuadCase>& cases) {
    static std::vector<std::array<double, 3>> references;
    if (references.empty())
        for (const QuadCase& c : cases) references.push_back(monteCarlo(c, 1 << 18));
    return references;
}

void expectClose(double actual, double expected, double relative, const std::string& what) {
    EXPECT_NEAR(actual, expected, relative * std::abs(expected) + 1e-4)
        << what << ": relative error " << (actual - expected) / std::max(std::abs(expected), 1e-9);
}

TEST(QuadLightGpu, MatchesReferencesOnEveryBackend) {
    std::vector<QuadCase> cases = quadTestCases();
    Result<ltc::ShaderTable> table = ltc::parseTable(ltcTableSource());
    ASSERT_TRUE(table.ok()) << table.message();
    const auto& references = monteCarloReferences(cases);
    for (Backend backend : requestedBackends()) {
        std::string backendText(backendName(backend));
        SCOPED_TRACE(backendText);
        Result<TestDevice> device = createTestDevice(backend);
        ASSERT_TRUE(device.ok()) << "backend " << backendText << " was requested but did not start: " << device.message();
        Result<std::vector<float>> results = runCases(*device.value(), backend, cases);
        ASSERT_TRUE(results.ok()) << results.message();
        Status forward = createForwardProgram(*device.value(), backend);
        EXPECT_TRUE(forward.ok()) << forward.message();
        double worstLtc = 0;
        for (size_t i = 0; i < cases.size(); ++i) {
            const QuadCase& c = cases[i];
            const float* generic = &results.value()[i * 8];
            const float* direct = &results.value()[i * 8 + 4];
            std::array<double, 3> replica = ltcReplica(c, table.value());
            for (int k = 0; k < 3; ++k) {
                std::string what = backendText + " " + c.name + " channel " + std::to_string(k);
                EXPECT_NEAR(generic[k], direct[k], 1e-6 * std::abs(direct[k]) + 1e-7) << what << ": extension vs free function";
                expectClose(generic[k], replica[k], kFloatTolerance, what + " against the double replica");
                bool lambert = c.bxdf == QuadBxdf::Lambertian;
                expectClose(generic[k], references[i][k], lambert ? kLambertMcTolerance : kLtcTolerance,
                            what + " against Monte Carlo");
                if (!lambert && references[i][k] > 1e-3)
                    worstLtc = std::max(worstLtc, std::abs(generic[k] - references[i][k]) / references[i][k]);
            }
            if (c.name.rfind("lambert_square_above", 0) == 0) {
                double half = std::abs(c.corners[1].x - c.corners[0].x) / 2, height = c.corners[0].y;
                expectClose(generic[0], c.radiance * squareFormFactor(half, height), kClosedFormTolerance,
                            backendText + " " + c.name + " against the closed form");
            }
            if (c.name == "lambert_behind_light") {
                EXPECT_EQ(generic[0], 0.0f) << "a one-sided light lit a point behind it";
            } else {
                EXPECT_GT(generic[0], 1e-3f) << c.name << " is dark";
            }
        }
        std::printf("[%s] largest LTC error against Monte Carlo (GGX, metallic-roughness): %.2f%%\n",
                    backendText.c_str(), 100.0 * worstLtc);
        device.value().device.reset();
        EXPECT_EQ(device.value().problems(), "") << "the backend reported problems";
    }
}

}  // namespace
}  // namespace facet::test
