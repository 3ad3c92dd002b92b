// SV_VertexID of an indexed draw with a vertex offset, and two SV_ClipDistance varyings with indices, rendered
// on every backend. SV_VertexID does not count the draw's vertex offset on either target (Slang's meaning:
// gl_VertexIndex - gl_BaseVertex on Vulkan, gl_VertexID - gl_BaseVertex on GL): the quad's corners come from
// it, and a value that counted the offset would put every corner off screen. SV_ClipDistance0 cuts x < 0 and
// SV_ClipDistance1 cuts y < 0 (in NDC), so exactly a quarter of the target is drawn, the same on every backend.
#include <gtest/gtest.h>

#include "GpuHarness.h"
#include "facet/compiler/Session.h"
#include "facet/rhi/reflect/ReflectedProgram.h"

namespace facet::test {
namespace {

using namespace rhi;
namespace fc = compiler;

constexpr uint32_t kSize = 32;
constexpr int32_t kVertexOffset = 7;

constexpr const char* kShaders = R"(
struct VsOut {
    float4 position : SV_Position;
    float cutX : SV_ClipDistance0;
    float2 cutY : SV_ClipDistance1;
};

static const float2 kCorners[4] = { float2(-1, -1), float2(1, -1), float2(-1, 1), float2(1, 1) };

[shader("vertex")]
VsOut vsMain(uint vertex : SV_VertexID) {
    VsOut o;
    o.position = vertex < 4 ? float4(kCorners[vertex], 0.5, 1.0) : float4(4.0, 4.0, 0.5, 1.0);
    o.cutX = o.position.x;
    o.cutY = float2(o.position.y, 1.0);
    return o;
}

[shader("fragment")]
float4 fsMain(VsOut v) : SV_Target { return float4(1.0, 0.5, 0.25, 1.0); }
)";

Result<Image> render(Device& device, Backend backend) {
    fc::Session session;
    auto module = session.loadModuleFromSource("vertex-id.slang", kShaders);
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
    auto shaderProgram = reflect::createProgram(device, program, "vertex id");
    if (!shaderProgram.ok()) return shaderProgram.error();
    GraphicsPipelineDesc pipelineDesc;
    pipelineDesc.program = shaderProgram->program;
    pipelineDesc.label = "vertex id";
    auto pipeline = device.createGraphicsPipeline(pipelineDesc);
    if (!pipeline.ok()) return pipeline.error();
    const uint16_t indices[6] = {0, 1, 2, 1, 3, 2};
    BufferDesc indexDesc;
    indexDesc.size = sizeof(indices);
    indexDesc.usage = BufferUsage::Index;
    indexDesc.label = "indices";
    auto indexBuffer = device.createBuffer(indexDesc, indices);
    if (!indexBuffer.ok()) return indexBuffer.error();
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
    encoder->setIndexBuffer(indexBuffer.value(), IndexFormat::Uint16);
    encoder->drawIndexed(6, 1, 0, kVertexOffset);
    encoder->endRenderPass();
    auto list = encoder->finish();
    if (!list.ok()) return list.error();
    FACET_TRY(device.submit(list.value()));
    FACET_TRY(device.waitIdle());
    return readImage(device, target.value());
}

TEST(SystemValues, VertexIdWithoutTheVertexOffsetAndIndexedClipDistances) {
    std::vector<Image> images;
    for (Backend backend : requestedBackends()) {
        SCOPED_TRACE(std::string(backendName(backend)));
        Result<TestDevice> device = createTestDevice(backend);
        ASSERT_TRUE(device.ok()) << "backend " << backendName(backend) << " did not start: " << device.message();
        {
            Result<Image> image = render(*device.value(), backend);
            ASSERT_TRUE(image.ok()) << image.message();
            size_t drawn = 0, wrong = 0;
            for (uint32_t y = 0; y < kSize; ++y)
                for (uint32_t x = 0; x < kSize; ++x) {
                    const uint8_t* p = image.value().pixel(x, y);
                    if (!p[0] && !p[1] && !p[2] && !p[3]) continue;
                    ++drawn;
                    if (p[0] != 255 || p[1] < 127 || p[1] > 128 || p[2] < 63 || p[2] > 64 || p[3] != 255) ++wrong;
                }
            EXPECT_EQ(drawn, size_t(kSize) * kSize / 4) << "the quad, clipped to one quarter by the two distances";
            EXPECT_EQ(wrong, 0u);
            if (!images.empty()) EXPECT_TRUE(images.front().pixels == image.value().pixels) << "backends differ";
            images.push_back(std::move(image.value()));
        }
        device.value().device.reset();
        EXPECT_EQ(device.value().problems(), "") << "the backend reported problems";
    }
}

}  // namespace
}  // namespace facet::test
