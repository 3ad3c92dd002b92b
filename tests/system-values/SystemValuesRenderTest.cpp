// Vertex and fragment system values rendered on every backend. Two instances of a six-vertex quad, each made
// from SV_VertexID and SV_InstanceID alone (instance 0 the left half of the target, instance 1 the right half,
// wound the other way), SV_ClipDistance cutting away the half where y < 0 (in NDC) of both; the fragment
// stage writes SV_PrimitiveID (0 and 1 per instance), SV_IsFrontFace, the instance and SV_SampleIndex /
// SV_Coverage (one sample: 0 and 1). Each pixel must have the colour those values give, the clipped half the
// clear colour, and the backends the same image.
#include <gtest/gtest.h>

#include "GpuHarness.h"
#include "facet/compiler/Session.h"
#include "facet/rhi/reflect/ReflectedProgram.h"

namespace facet::test {
namespace {

using namespace rhi;
namespace fc = compiler;

constexpr uint32_t kSize = 32;

constexpr const char* kShaders = R"(
struct VsOut {
    float4 position : SV_Position;
    float clip : SV_ClipDistance;
    nointerpolation uint instance : INSTANCE;
};

static const float2 kCorners[6] = { float2(0, 0), float2(1, 0), float2(0, 1), float2(1, 0), float2(1, 1), float2(0, 1) };

[shader("vertex")]
VsOut vsMain(uint vertex : SV_VertexID, uint instance : SV_InstanceID) {
    // Instance 1 takes the corners in reverse order: the other winding.
    float2 c = kCorners[instance == 0 ? vertex : 5 - vertex];
    VsOut o;
    o.position = float4(c.x - 1.0 + float(instance), c.y * 2.0 - 1.0, 0.5, 1.0);
    o.clip = o.position.y;  // y < 0 is clipped away
    o.instance = instance;
    return o;
}

[shader("fragment")]
float4 fsMain(VsOut v, uint primitive : SV_PrimitiveID, bool front : SV_IsFrontFace, uint sample : SV_SampleIndex,
              uint coverage : SV_Coverage) : SV_Target {
    return float4(primitive == 0 ? 0.25 : 0.75, front ? 1.0 : 0.0, v.instance == 0 ? 0.0 : 1.0,
                  sample == 0 && coverage == 1u ? 1.0 : 0.0);
}
)";

Result<Image> render(Device& device, Backend backend) {
    fc::Session session;
    auto module = session.loadModuleFromSource("system-values.slang", kShaders);
    if (!module.ok()) return module.error();
    auto vertex = session.findEntryPoint(*module.value(), "vsMain");
    auto fragment = session.findEntryPoint(*module.value(), "fsMain");
    if (!vertex.ok() || !fragment.ok()) return makeError(vertex.message() + fragment.message());
    fc::ProgramRequest request;
    request.entryPoints = {vertex.value(), fragment.value()};
    request.target = backend == Backend::Vulkan ? fc::Target::Spirv : fc::Target::GlslOpenGL;
    auto compiled = session.compileProgram(request);
    if (!compiled.ok()) return compiled.error();
    const fc::CompiledProgram& program = *compiled.value();
    auto shaderProgram = reflect::createProgram(device, program, "system values");
    if (!shaderProgram.ok()) return shaderProgram.error();
    GraphicsPipelineDesc pipelineDesc;
    pipelineDesc.program = shaderProgram->program;
    pipelineDesc.label = "system values";
    auto pipeline = device.createGraphicsPipeline(pipelineDesc);
    if (!pipeline.ok()) return pipeline.error();
    TextureDesc targetDesc;
    targetDesc.width = targetDesc.height = kSize;
    targetDesc.usage = TextureUsage::RenderTarget | TextureUsage::CopySource;
    targetDesc.label = "color";
    auto target = device.createTexture(targetDesc);
    if (!target.ok()) return target.error();
    std::unique_ptr<CommandEncoder> encoder = device.createCommandEncoder();
    RenderPassDesc pass;
    ColorAttachment color;
    color.texture = target.value();
    pass.colors.push_back(color);  // cleared to transparent black
    encoder->beginRenderPass(pass);
    encoder->setPipeline(pipeline.value());
    encoder->draw(6, 2);
    encoder->endRenderPass();
    auto list = encoder->finish();
    if (!list.ok()) return list.error();
    FACET_TRY(device.submit(list.value()));
    FACET_TRY(device.waitIdle());
    return readImage(device, target.value());
}

TEST(SystemValues, VertexAndFragmentValuesOnEveryBackend) {
    std::vector<std::pair<Backend, Image>> images;
    for (Backend backend : requestedBackends()) {
        SCOPED_TRACE(std::string(backendName(backend)));
        Result<TestDevice> device = createTestDevice(backend);
        ASSERT_TRUE(device.ok()) << "backend " << backendName(backend) << " did not start: " << device.message();
        {
            Result<Image> image = render(*device.value(), backend);
            ASSERT_TRUE(image.ok()) << image.message();
            const Image& im = image.value();
            size_t clear = 0, wrong = 0;
            bool facing[2] = {}, primitives[2][2] = {};
            for (uint32_t y = 0; y < kSize; ++y)
                for (uint32_t x = 0; x < kSize; ++x) {
                    const uint8_t* p = im.pixel(x, y);
                    if (!p[0] && !p[1] && !p[2] && !p[3]) {
                        ++clear;
                        continue;
                    }
                    const uint32_t instance = x < kSize / 2 ? 0 : 1;
                    const bool primitiveOk = p[0] == 64 || p[0] == 191;
                    const bool frontOk = p[1] == 255 || p[1] == 0;
                    if (!primitiveOk || !frontOk || p[2] != instance * 255 || p[3] != 255) ++wrong;
                    if (primitiveOk) primitives[instance][p[0] == 191] = true;
                    if (frontOk) facing[instance] = p[1] == 255;
                }
            EXPECT_EQ(clear, size_t(kSize) * kSize / 2) << "SV_ClipDistance must cut away exactly half";
            EXPECT_EQ(wrong, 0u);
            EXPECT_TRUE(primitives[0][0] && primitives[0][1] && primitives[1][0] && primitives[1][1])
                << "each instance shows primitives 0 and 1";
            EXPECT_NE(facing[0], facing[1]) << "the instances are wound oppositely";
            images.emplace_back(backend, std::move(image.value()));
        }
        device.value().device.reset();
        EXPECT_EQ(device.value().problems(), "") << "the backend reported problems";
    }
    EXPECT_EQ(compareAcrossBackends("system-values", images, ImageTolerance{1, 0.0}), "");
}

}  // namespace
}  // namespace facet::test
