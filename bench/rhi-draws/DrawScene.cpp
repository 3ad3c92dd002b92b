#include "DrawScene.h"

#include "facet/backends/GlslProgram.h"

namespace facet::bench {

using namespace rhi;

namespace {

const char* kVertex = R"(#version 450
layout(std140, BIND(0, 0, 0)) uniform Draw { vec4 offsetScale; vec4 color; } draw;
layout(location = 0) out vec2 vUv;
void main() {
    vec2 corner = vec2(float(VERTEX_ID == 1), float(VERTEX_ID == 2));
    vUv = corner;
    gl_Position = vec4(draw.offsetScale.xy + corner * draw.offsetScale.z, 0.0, 1.0);
}
)";

const char* kFragment = R"(#version 450
layout(std140, BIND(0, 0, 0)) uniform Draw { vec4 offsetScale; vec4 color; } draw;
#ifdef FACET_VK
layout(set = 0, binding = 1) uniform texture2D tex;
layout(set = 0, binding = 2) uniform sampler samp;
#else
layout(binding = 0) uniform sampler2D tex_samp;
#endif
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 outColor;
void main() { outColor = texture(TEX2D(tex, samp), vUv) * draw.color; }
)";

}  // namespace

DrawUniforms DrawScene::uniformsFor(uint32_t i) {
    uint32_t b = i % kPrebuiltBlocks;
    float x = -1.0f + 0.2f * float(b % 10), y = -1.0f + 0.2f * float(b / 10);
    return DrawUniforms{{x, y, 0.15f, 0.0f}, {0.3f + 0.007f * b, 0.9f - 0.008f * b, 0.5f, 1.0f}};
}

Result<DrawScene> buildDrawScene(Device& device) {
    DrawScene scene;
    TextureDesc target;
    target.width = target.height = kTargetSize;
    target.usage = TextureUsage::RenderTarget | TextureUsage::CopySource;
    target.label = "bench target";
    auto t = device.createTexture(target);
    if (!t.ok()) return t.error();
    scene.target = t.value();

    auto layout = device.createBlockLayout(
        BlockLayoutBuilder("Draw", sizeof(DrawUniforms)).texture("tex").sampler("samp").pair("tex", "samp").build());
    if (!layout.ok()) return layout.error();
    scene.layout = layout.value();
    auto program = createGlslProgram(device, {{ShaderStage::Vertex, kVertex}, {ShaderStage::Fragment, kFragment}},
                                     {scene.layout}, "bench draw");
    if (!program.ok()) return program.error();
    GraphicsPipelineDesc pipeline;
    pipeline.label = "bench draw";
    pipeline.program = program.value();
    auto p = device.createGraphicsPipeline(pipeline);
    if (!p.ok()) return p.error();
    scene.pipeline = p.value();

    auto sampler = device.createSampler(SamplerDesc{});
    if (!sampler.ok()) return sampler.error();
    scene.sampler = sampler.value();
    for (uint32_t k = 0; k < 4; ++k) {
        TextureDesc desc;
        desc.width = desc.height = 16;
        desc.usage = TextureUsage::Sampled | TextureUsage::CopyDestination;
        desc.label = "bench texture";
        auto tex = device.createTexture(desc);
        if (!tex.ok()) return tex.error();
        std::vector<uint32_t> texels(256);
        for (uint32_t i = 0; i < 256; ++i) texels[i] = ((i + k * 3) % 5 < 2) ? 0xFFFFFFFFu : 0xFF808080u;
        FACET_TRY(device.writeTexture(tex.value(), 0, 0, texels.data(), texels.size() * 4));
        scene.textures.push_back(tex.value());
    }
    for (uint32_t i = 0; i < kPrebuiltBlocks; ++i) {
        auto block = device.createParameterBlock(scene.layout);
        if (!block.ok()) return block.error();
        FACET_TRY(block.value()->setUniform(0, DrawScene::uniformsFor(i)));
        FACET_TRY(block.value()->setTexture(0, scene.textures[i % 4]));
        FACET_TRY(block.value()->setSampler(1, scene.sampler));
        FACET_TRY(block.value()->commit());
        scene.blocks.push_back(block.value());
    }
    return scene;
}

}  // namespace facet::bench
