// The cursor against the shaders: a compute kernel compiled through the Session reads a generic block
// (EnvPair<ProbeArray<Probe, 4>, Sky>: float4x4 in both layouts, float3x3, int arrays, a bool, textures in an
// array of structs, a sampled texture) filled only through BlockCursor, and writes every value it read to a
// buffer. The values must come back exactly on every backend: the cursor writes where each backend's code reads.
#include <cstring>

#include "GpuTest.h"
#include "facet/compiler/Session.h"
#include "facet/rhi/reflect/BlockCursor.h"
#include "facet/rhi/reflect/ReflectedProgram.h"

namespace facet::test {
namespace {

using namespace rhi;
using reflect::BlockCursor;
namespace fc = compiler;

const char* kKernel = R"(
interface IEnv { float energy(); };
struct Probe : IEnv {
    float3 position; float weight; Texture2D tex;
    float energy() { return weight; }
};
struct ProbeArray<P : IEnv, let N : int> : IEnv {
    int count; P probes[N];
    float energy() { return float(count); }
};
struct Sky : IEnv {
    float4x4 m4;
    float3x3 m3;
    column_major float4x4 c4;
    int ints[3];
    uint flags;
    bool on;
    float2 v2;
    Texture2D skyTex;
    SamplerState skySampler;
    float energy() { return 1.0; }
};
struct EnvPair<H : IEnv, T : IEnv> : IEnv {
    H head; T tail;
    float energy() { return head.energy() + tail.energy(); }
};

ParameterBlock<EnvPair<ProbeArray<Probe, 4>, Sky> > gEnv;
RWStructuredBuffer<float> gResult;

int put(int k, float v) { gResult[k] = v; return k + 1; }
int put4(int k, float4 v) { gResult[k] = v.x; gResult[k + 1] = v.y; gResult[k + 2] = v.z; gResult[k + 3] = v.w; return k + 4; }

[shader("compute")]
[numthreads(1, 1, 1)]
void readBack(uint3 id : SV_DispatchThreadID) {
    int k = 0;
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) k = put(k, gEnv.tail.m4[r][c]);
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) k = put(k, gEnv.tail.m3[r][c]);
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) k = put(k, gEnv.tail.c4[r][c]);
    float3 m3v = mul(gEnv.tail.m3, float3(1.0, 2.0, 3.0));
    k = put(k, m3v.x); k = put(k, m3v.y); k = put(k, m3v.z);
    for (int i = 0; i < 3; i++) k = put(k, float(gEnv.tail.ints[i]));
    k = put(k, float(gEnv.tail.flags));
    k = put(k, gEnv.tail.on ? 1.0 : 0.0);
    k = put(k, gEnv.tail.v2.x); k = put(k, gEnv.tail.v2.y);
    k = put(k, float(gEnv.head.count));
    for (int i = 0; i < 4; i++) {
        k = put(k, gEnv.head.probes[i].position.x); k = put(k, gEnv.head.probes[i].position.y);
        k = put(k, gEnv.head.probes[i].position.z); k = put(k, gEnv.head.probes[i].weight);
    }
    k = put4(k, gEnv.head.probes[0].tex.Load(int3(0, 0, 0)));
    k = put4(k, gEnv.head.probes[1].tex.Load(int3(0, 0, 0)));
    k = put4(k, gEnv.head.probes[2].tex.Load(int3(0, 0, 0)));
    k = put4(k, gEnv.head.probes[3].tex.Load(int3(0, 0, 0)));
    k = put4(k, gEnv.tail.skyTex.SampleLevel(gEnv.tail.skySampler, float2(0.5, 0.5), 0.0));
    k = put(k, gEnv.energy());
}
)";

constexpr uint32_t kResultCount = 16 + 9 + 16 + 3 + 3 + 1 + 1 + 2 + 1 + 16 + 16 + 4 + 1;

/// A 1x1 RGBA8 texture of one color.
Result<Ref<Texture>> solidTexture(Device& device, uint32_t rgba, const std::string& label) {
    TextureDesc desc;
    desc.usage = TextureUsage::Sampled | TextureUsage::CopyDestination;
    desc.label = label;
    auto texture = device.createTexture(desc);
    if (!texture.ok()) return texture;
    FACET_TRY(device.writeTexture(texture.value(), 0, 0, &rgba, 4));
    return texture;
}

/// The four channels of a packed RGBA8 color as the shader reads them.
void unpack(uint32_t rgba, std::vector<float>& out) {
    for (int c = 0; c < 4; ++c) out.push_back(float((rgba >> (8 * c)) & 0xff) / 255.0f);
}

class BlockCursorGpu : public GpuTest {};

TEST_P(BlockCursorGpu, KernelReadsWhatTheCursorWrote) {
    const Backend backend = GetParam();
    fc::Session session;
    auto module = session.loadModuleFromSource("cursor_gpu.slang", kKernel);
    ASSERT_TRUE(module.ok()) << module.message();
    auto entry = session.findEntryPoint(*module.value(), "readBack");
    ASSERT_TRUE(entry.ok()) << entry.message();
    fc::ProgramRequest request;
    request.entryPoints = {entry.value()};
    request.target = backend == Backend::Vulkan ? fc::Target::Spirv : fc::Target::GlslOpenGL;
    auto compiled = session.compileProgram(request);
    ASSERT_TRUE(compiled.ok()) << compiled.message();
    const fc::CompiledProgram& program = *compiled.value();

    auto shaderProgram = reflect::createProgram(device(), program, "cursor readBack");
    FACET_ASSERT_OK(shaderProgram);
    auto pipeline = device().createComputePipeline({shaderProgram.value().program, "cursor readBack"});
    FACET_ASSERT_OK(pipeline);

    auto result = device().createBuffer({kResultCount * 4, BufferUsage::Storage | BufferUsage::CopySource,
                                         MemoryLocation::DeviceLocal, "result"});
    FACET_ASSERT_OK(result);
    const uint32_t probeColors[4] = {0xff102030u, 0x80405060u, 0x00a0b0c0u, 0xfffefdfcu};
    const uint32_t skyColor = 0xff336699u;
    std::vector<Ref<Texture>> probeTextures;
    for (int i = 0; i < 4; ++i) {
        auto t = solidTexture(device(), probeColors[i], "probe " + std::to_string(i));
        FACET_ASSERT_OK(t);
        probeTextures.push_back(t.value());
    }
    auto skyTexture = solidTexture(device(), skyColor, "sky");
    FACET_ASSERT_OK(skyTexture);
    SamplerDesc samplerDesc;
    samplerDesc.minFilter = samplerDesc.magFilter = samplerDesc.mipFilter = Filter::Nearest;
    auto sampler = device().createSampler(samplerDesc);
    FACET_ASSERT_OK(sampler);

    // Fill every block through cursors only, and keep what the kernel should read back.
    std::vector<float> expected;
    std::vector<Ref<ParameterBlock>> blocks;
    for (size_t b = 0; b < program.bindings.blocks.size(); ++b) {
        const fc::layout::ProgramBlock& reflected = program.bindings.blocks[b];
        auto block = device().createParameterBlock(shaderProgram.value().blockLayouts[b]);
        FACET_ASSERT_OK(block);
        BlockCursor root(*block.value(), reflected.layout);
        if (reflected.loose) {
            FACET_ASSERT_OK(root["gResult"].setStorageBuffer(result.value()));
        } else {
            ASSERT_EQ(reflected.parameterName, "gEnv");
            BlockCursor sky = root["tail"];
            float m4[16], m3[9], c4[16];
            for (int i = 0; i < 16; ++i) m4[i] = float(i + 1) * 0.5f;
            for (int i = 0; i < 9; ++i) m3[i] = float(i + 1) * 0.25f - 1.0f;
            for (int i = 0; i < 16; ++i) c4[i] = float(100 + i);
            FACET_ASSERT_OK(sky["m4"].setFloats(m4, 16));
            FACET_ASSERT_OK(sky["m3"].setFloats(m3, 9));
            FACET_ASSERT_OK(sky["c4"].setFloats(c4, 16));
            const int32_t ints[3] = {-7, 11, 123456};
            FACET_ASSERT_OK(sky["ints"].setInts(ints, 3));
            FACET_ASSERT_OK(sky["flags"].set(0x5u));
            FACET_ASSERT_OK(sky["on"].set(true));
            const float v2[2] = {3.5f, -4.25f};
            FACET_ASSERT_OK(sky["v2"].setFloats(v2, 2));
            FACET_ASSERT_OK(sky["skyTex"].setTexture(skyTexture.value()));
            FACET_ASSERT_OK(sky["skySampler"].setSampler(sampler.value()));
            FACET_ASSERT_OK(root["head"]["count"].set(3));
            float probes[4][4];
            for (int i = 0; i < 4; ++i) {
                BlockCursor probe = root["head"]["probes"][i];
                const float position[3] = {float(i), float(i) + 0.5f, -float(i)};
                FACET_ASSERT_OK(probe["position"].setFloats(position, 3));
                FACET_ASSERT_OK(probe["weight"].set(0.125f * float(i + 1)));
                FACET_ASSERT_OK(probe["tex"].setTexture(probeTextures[i]));
                std::memcpy(probes[i], position, 12);
                probes[i][3] = 0.125f * float(i + 1);
            }
            expected.assign(m4, m4 + 16);
            expected.insert(expected.end(), m3, m3 + 9);
            expected.insert(expected.end(), c4, c4 + 16);
            for (int r = 0; r < 3; ++r) expected.push_back(m3[3 * r] * 1 + m3[3 * r + 1] * 2 + m3[3 * r + 2] * 3);
            for (int32_t v : ints) expected.push_back(float(v));
            expected.push_back(5.0f);
            expected.push_back(1.0f);
            expected.insert(expected.end(), v2, v2 + 2);
            expected.push_back(3.0f);
            for (auto& p : probes) expected.insert(expected.end(), p, p + 4);
            for (uint32_t c : probeColors) unpack(c, expected);
            unpack(skyColor, expected);
            expected.push_back(3.0f + 1.0f);  // head.energy() (count) + tail.energy()
        }
        FACET_ASSERT_OK(block.value()->commit());
        blocks.push_back(block.value());
    }
    ASSERT_EQ(expected.size(), kResultCount) << "the gEnv block was not among the program's blocks";

    auto encoder = device().createCommandEncoder();
    encoder->setPipeline(pipeline.value());
    for (uint32_t i = 0; i < blocks.size(); ++i) encoder->setBlock(i, blocks[i]);
    encoder->dispatch(1);
    auto list = encoder->finish();
    FACET_ASSERT_OK(list);
    FACET_ASSERT_OK(device().submit(list.value()));
    FACET_ASSERT_OK(device().waitIdle());
    auto bytes = device().readBuffer(result.value(), 0, kResultCount * 4);
    FACET_ASSERT_OK(bytes);
    std::vector<float> got(kResultCount);
    std::memcpy(got.data(), bytes.value().data(), kResultCount * 4);
    for (uint32_t i = 0; i < kResultCount; ++i)
        EXPECT_NEAR(got[i], expected[i], 1e-5f) << "result " << i << " (see the kernel for which value it is)";
}

FACET_GPU_TEST_SUITE(BlockCursorGpu);

}  // namespace
}  // namespace facet::test
