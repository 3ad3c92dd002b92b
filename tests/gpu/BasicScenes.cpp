// Scenes without textures: clear, vertex-colored triangle, depth test, blending, face culling, sRGB target.
#include "Scenes.h"

namespace facet::test {

using namespace rhi;
using scene::kSize;

namespace {

const char* kColorVertex = R"(#version 450
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;
layout(location = 0) out vec4 vColor;
void main() {
    vColor = color;
    gl_Position = vec4(position, 1.0);
}
)";

const char* kColorFragment = R"(#version 450
layout(location = 0) in vec4 vColor;
layout(location = 0) out vec4 outColor;
void main() { outColor = vColor; }
)";

struct ColorVertex {
    float x, y, z;
    float r, g, b, a;
};

/// A program and pipeline for ColorVertex data; `tweak` adjusts the pipeline description.
Result<Ref<Pipeline>> colorPipeline(Device& device, Format target,
                                    const std::function<void(GraphicsPipelineDesc&)>& tweak = {}) {
    Result<Ref<ShaderProgram>> program = makeProgram(
        device, {{ShaderStage::Vertex, kColorVertex}, {ShaderStage::Fragment, kColorFragment}}, {}, "color");
    if (!program.ok()) return program.error();
    GraphicsPipelineDesc desc;
    desc.label = "color";
    desc.program = program.value();
    desc.vertexBuffers = {{sizeof(ColorVertex), false}};
    desc.attributes = {{0, 0, VertexFormat::Float3, 0}, {1, 0, VertexFormat::Float4, 12}};
    desc.colorFormats = {target};
    if (tweak) tweak(desc);
    return device.createGraphicsPipeline(desc);
}

/// Draws triangles of ColorVertex data into a fresh target and returns the image.
Result<Image> drawColored(Device& device, const std::vector<ColorVertex>& vertices, const float clear[4],
                          Format format = Format::RGBA8Unorm,
                          const std::function<void(GraphicsPipelineDesc&)>& tweak = {}, bool withDepth = false) {
    Result<Ref<Texture>> target = scene::colorTarget(device, format);
    if (!target.ok()) return target.error();
    Ref<Texture> depth;
    if (withDepth) {
        TextureDesc desc;
        desc.format = Format::Depth32Float;
        desc.width = desc.height = kSize;
        desc.usage = TextureUsage::RenderTarget;
        desc.label = "depth";
        Result<Ref<Texture>> created = device.createTexture(desc);
        if (!created.ok()) return created.error();
        depth = created.value();
    }
    Result<Ref<Pipeline>> pipeline = colorPipeline(device, format, tweak);
    if (!pipeline.ok()) return pipeline.error();
    Result<Ref<Buffer>> vb = scene::vertexBuffer(device, vertices.data(), vertices.size() * sizeof(ColorVertex));
    if (!vb.ok()) return vb.error();
    return scene::renderPass(
        device, target.value(),
        [&](CommandEncoder& e) {
            e.setPipeline(pipeline.value());
            e.setVertexBuffer(0, vb.value());
            e.draw(uint32_t(vertices.size()));
        },
        clear, depth);
}

/// Pixel of an NDC position in the image (row 0 holds NDC y = -1 on every backend).
uint32_t px(float ndc) { return uint32_t((ndc + 1.0f) * 0.5f * kSize); }

const float kBlack[4] = {0, 0, 0, 1};

RenderScene clearScene() {
    return {"Clear",
            [](Device& device) -> Result<Image> {
                Result<Ref<Texture>> target = scene::colorTarget(device);
                if (!target.ok()) return target.error();
                const float clear[4] = {0.25f, 0.5f, 0.75f, 1.0f};
                return scene::renderPass(device, target.value(), [](CommandEncoder&) {}, clear);
            },
            [](const Image& image) {
                std::string e = checkPixel(image, 0, 0, {64, 128, 191, 255});
                return e.empty() ? checkPixel(image, kSize - 1, kSize - 1, {64, 128, 191, 255}) : e;
            }};
}

RenderScene triangleScene() {
    return {"Triangle",
            [](Device& device) {
                return drawColored(device,
                                   {{-0.8f, -0.8f, 0, 1, 0, 0, 1}, {0.8f, -0.8f, 0, 0, 1, 0, 1}, {0, 0.8f, 0, 0, 0, 1, 1}},
                                   kBlack);
            },
            [](const Image& image) {
                // The centroid mixes the three vertex colors equally; the lower corners lie outside.
                std::string e = checkPixel(image, px(0.0f), px(-0.2667f), {85, 85, 85, 255}, 3);
                if (e.empty()) e = checkPixel(image, 1, kSize - 2, {0, 0, 0, 255});
                // Near the first vertex (NDC -0.8, -0.8: the top-left of the image) red dominates.
                if (e.empty()) {
                    const uint8_t* p = image.pixel(px(-0.7f), px(-0.75f));
                    if (!(p[0] > 180 && p[1] < 60 && p[2] < 60)) e = "pixel near the red vertex is not red";
                }
                return e;
            }};
}

RenderScene depthScene() {
    return {"DepthTest",
            [](Device& device) {
                const float g[4] = {0, 1, 0, 1}, r[4] = {1, 0, 0, 1};
                auto v = [](float x, float y, float z, const float* c) {
                    return ColorVertex{x, y, z, c[0], c[1], c[2], c[3]};
                };
                // The near green triangle is drawn first; the far red quad behind it must not overwrite it.
                std::vector<ColorVertex> vertices = {
                    v(-0.5f, -0.5f, 0.25f, g), v(0.5f, -0.5f, 0.25f, g), v(0.0f, 0.5f, 0.25f, g),
                    v(-1, -1, 0.75f, r),       v(1, -1, 0.75f, r),       v(1, 1, 0.75f, r),
                    v(-1, -1, 0.75f, r),       v(1, 1, 0.75f, r),        v(-1, 1, 0.75f, r),
                };
                return drawColored(
                    device, vertices, kBlack, Format::RGBA8Unorm,
                    [](GraphicsPipelineDesc& d) {
                        d.depthFormat = Format::Depth32Float;
                        d.depth = {true, true, CompareOp::Less};
                    },
                    true);
            },
            [](const Image& image) {
                std::string e = checkPixel(image, kSize / 2, kSize / 2, {0, 255, 0, 255});
                return e.empty() ? checkPixel(image, 2, 2, {255, 0, 0, 255}) : e;
            }};
}

RenderScene blendScene() {
    return {"AlphaBlend",
            [](Device& device) {
                const float blue[4] = {0, 0, 1, 1};
                return drawColored(device,
                                   {{-1, -1, 0, 1, 0, 0, 0.5f}, {3, -1, 0, 1, 0, 0, 0.5f}, {-1, 3, 0, 1, 0, 0, 0.5f}},
                                   blue, Format::RGBA8Unorm, [](GraphicsPipelineDesc& d) {
                                       BlendDesc b;
                                       b.enable = true;
                                       b.srcColor = BlendFactor::SrcAlpha;
                                       b.dstColor = BlendFactor::OneMinusSrcAlpha;
                                       b.srcAlpha = BlendFactor::One;
                                       b.dstAlpha = BlendFactor::OneMinusSrcAlpha;
                                       d.blend = {b};
                                   });
            },
            [](const Image& image) { return checkPixel(image, 10, 50, {128, 0, 128, 255}); }};
}

RenderScene cullScene() {
    return {"BackFaceCull",
            [](Device& device) {
                // Left: counter-clockwise as seen in the image (row 0 at the top). Right: clockwise.
                std::vector<ColorVertex> vertices = {
                    {-0.9f, -0.5f, 0, 1, 1, 0, 1}, {-0.5f, 0.5f, 0, 1, 1, 0, 1}, {-0.1f, -0.5f, 0, 1, 1, 0, 1},
                    {0.1f, -0.5f, 0, 0, 1, 1, 1},  {0.9f, -0.5f, 0, 0, 1, 1, 1}, {0.5f, 0.5f, 0, 0, 1, 1, 1},
                };
                return drawColored(device, vertices, kBlack, Format::RGBA8Unorm, [](GraphicsPipelineDesc& d) {
                    d.raster.cull = CullMode::Back;
                    d.raster.frontFace = FrontFace::CounterClockwise;
                });
            },
            [](const Image& image) {
                std::string e = checkPixel(image, px(-0.5f), px(-0.2f), {255, 255, 0, 255});
                return e.empty() ? checkPixel(image, px(0.5f), px(-0.2f), {0, 0, 0, 255}) : e;
            }};
}

RenderScene srgbScene() {
    return {"SrgbTarget",
            [](Device& device) {
                const float clear[4] = {0.2f, 0.2f, 0.2f, 1.0f};
                // A half-screen triangle of linear 0.5 grey; the target stores it sRGB-encoded.
                return drawColored(device,
                                   {{-1, -1, 0, 0.5f, 0.5f, 0.5f, 1}, {1, -1, 0, 0.5f, 0.5f, 0.5f, 1},
                                    {-1, 1, 0, 0.5f, 0.5f, 0.5f, 1}},
                                   clear, Format::RGBA8Srgb);
            },
            [](const Image& image) {
                std::string e = checkPixel(image, 4, 4, {188, 188, 188, 255});
                return e.empty() ? checkPixel(image, kSize - 4, kSize - 4, {124, 124, 124, 255}) : e;
            }};
}

}  // namespace

std::vector<RenderScene> basicScenes() {
    return {clearScene(), triangleScene(), depthScene(), blendScene(), cullScene(), srgbScene()};
}

}  // namespace facet::test
