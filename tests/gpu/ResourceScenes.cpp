// Scenes that read resources through parameter blocks: an indexed, instanced, textured quad; a draw with two
// blocks holding uniform data, three textures and a storage buffer; a cube map; explicit mip levels; the
// sampler LOD range.
#include <algorithm>

#include "Scenes.h"

namespace facet::test {

using namespace rhi;
using scene::kSize;
using scene::rgba;

namespace {

const char* kFullScreenVertex = R"(#version 450
layout(location = 0) out vec2 vUv;
void main() {
    vec2 p = vec2((VERTEX_ID & 1) * 4 - 1, (VERTEX_ID & 2) * 2 - 1);
    vUv = p * 0.5 + 0.5;
    gl_Position = vec4(p, 0.0, 1.0);
}
)";

uint32_t px(float ndc) { return uint32_t((ndc + 1.0f) * 0.5f * kSize); }
const float kBlack[4] = {0, 0, 0, 1};

/// Creates a sampler with the given filter and clamp-to-edge addressing.
Result<Ref<Sampler>> sampler(Device& device, Filter filter) {
    SamplerDesc desc;
    desc.minFilter = desc.magFilter = desc.mipFilter = filter;
    desc.addressU = desc.addressV = desc.addressW = AddressMode::ClampToEdge;
    desc.label = "sampler";
    return device.createSampler(desc);
}

/// A block of one texture (slot 0) and one sampler (slot 1), paired for GL, committed.
Result<Ref<ParameterBlock>> textureBlock(Device& device, const std::string& name, TextureType type,
                                         const Ref<Texture>& texture, const Ref<Sampler>& sampler) {
    auto layout = device.createBlockLayout(
        BlockLayoutBuilder(name).texture("tex", type).sampler("samp").pair("tex", "samp").build());
    if (!layout.ok()) return layout.error();
    auto block = device.createParameterBlock(layout.value());
    if (!block.ok()) return block;
    FACET_TRY(block.value()->setTexture(0, texture));
    FACET_TRY(block.value()->setSampler(1, sampler));
    FACET_TRY(block.value()->commit());
    return block;
}

/// Draws a full-screen triangle with `fragment` and the given blocks, and returns the image.
Result<Image> fullScreen(Device& device, const std::string& label, const char* fragment,
                         const std::vector<Ref<ParameterBlock>>& blocks) {
    std::vector<Ref<BlockLayout>> layouts;
    for (const Ref<ParameterBlock>& b : blocks) layouts.push_back(b->layout());
    Result<Ref<ShaderProgram>> program = makeProgram(
        device, {{ShaderStage::Vertex, kFullScreenVertex}, {ShaderStage::Fragment, fragment}}, layouts, label);
    if (!program.ok()) return program.error();
    GraphicsPipelineDesc desc;
    desc.label = label;
    desc.program = program.value();
    Result<Ref<Pipeline>> pipeline = device.createGraphicsPipeline(desc);
    if (!pipeline.ok()) return pipeline.error();
    Result<Ref<Texture>> target = scene::colorTarget(device);
    if (!target.ok()) return target.error();
    return scene::renderPass(
        device, target.value(),
        [&](CommandEncoder& e) {
            e.setPipeline(pipeline.value());
            for (uint32_t i = 0; i < blocks.size(); ++i) e.setBlock(i, blocks[i]);
            e.draw(3);
        },
        kBlack);
}

RenderScene texturedQuadScene() {
    static const char* vertex = R"(#version 450
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec2 instanceOffset;
layout(location = 3) in vec4 instanceTint;
layout(location = 0) out vec2 vUv;
layout(location = 1) out vec4 vTint;
void main() {
    vUv = uv;
    vTint = instanceTint;
    gl_Position = vec4(position * 0.4 + instanceOffset, 0.0, 1.0);
}
)";
    static const char* fragment = R"(#version 450
#ifdef FACET_VK
layout(set = 0, binding = 1) uniform texture2D albedo;
layout(set = 0, binding = 2) uniform sampler pointSampler;
#else
layout(binding = 0) uniform sampler2D albedo_pointSampler;
#endif
layout(location = 0) in vec2 vUv;
layout(location = 1) in vec4 vTint;
layout(location = 0) out vec4 outColor;
void main() { outColor = texture(TEX2D(albedo, pointSampler), vUv) * vTint; }
)";
    return {"TexturedInstancedQuad",
            [](Device& device) -> Result<Image> {
                Result<Ref<BlockLayout>> layout = device.createBlockLayout(
                    BlockLayoutBuilder("Material").texture("albedo").sampler("pointSampler")
                        .pair("albedo", "pointSampler").build());
                if (!layout.ok()) return layout.error();
                Result<Ref<ShaderProgram>> program = makeProgram(
                    device, {{ShaderStage::Vertex, vertex}, {ShaderStage::Fragment, fragment}}, {layout.value()},
                    "textured quad");
                if (!program.ok()) return program.error();
                GraphicsPipelineDesc desc;
                desc.label = "textured quad";
                desc.program = program.value();
                desc.vertexBuffers = {{16, false}, {24, true}};
                desc.attributes = {{0, 0, VertexFormat::Float2, 0}, {1, 0, VertexFormat::Float2, 8},
                                   {2, 1, VertexFormat::Float2, 0}, {3, 1, VertexFormat::Float4, 8}};
                Result<Ref<Pipeline>> pipeline = device.createGraphicsPipeline(desc);
                if (!pipeline.ok()) return pipeline.error();

                const float quad[] = {-1, -1, 0, 0, 1, -1, 1, 0, 1, 1, 1, 1, -1, 1, 0, 1};
                const uint16_t indices[] = {0, 1, 2, 0, 2, 3};
                const float instances[] = {-0.5f, -0.5f, 1, 1, 1, 1,    0.5f, -0.5f, 0.5f, 0.5f, 0.5f, 1,
                                           -0.5f, 0.5f,  1, 0, 1, 1,    0.5f, 0.5f,  0,    1,    1,    1};
                auto vb = scene::vertexBuffer(device, quad, sizeof(quad));
                auto ib = scene::vertexBuffer(device, indices, sizeof(indices), BufferUsage::Index);
                auto inst = scene::vertexBuffer(device, instances, sizeof(instances));
                if (!vb.ok() || !ib.ok() || !inst.ok()) return makeError("buffer creation failed");

                auto tex = scene::texture(device, 2, 2,
                                          {rgba(255, 0, 0), rgba(0, 255, 0), rgba(0, 0, 255), rgba(255, 255, 255)},
                                          "checker");
                if (!tex.ok()) return tex.error();
                auto point = sampler(device, Filter::Nearest);
                if (!point.ok()) return point.error();
                auto block = device.createParameterBlock(layout.value());
                if (!block.ok()) return block.error();
                FACET_TRY(block.value()->setTexture("albedo", tex.value()));
                FACET_TRY(block.value()->setSampler("pointSampler", point.value()));
                FACET_TRY(block.value()->commit());

                Result<Ref<Texture>> target = scene::colorTarget(device);
                if (!target.ok()) return target.error();
                return scene::renderPass(
                    device, target.value(),
                    [&](CommandEncoder& e) {
                        e.setPipeline(pipeline.value());
                        e.setBlock(0, block.value());
                        e.setVertexBuffer(0, vb.value());
                        e.setVertexBuffer(1, inst.value());
                        e.setIndexBuffer(ib.value(), IndexFormat::Uint16);
                        e.drawIndexed(6, 4);
                    },
                    kBlack);
            },
            [](const Image& image) {
                for (auto [x, y, c] : {std::tuple{-0.7f, -0.7f, Rgba8{255, 0, 0, 255}},
                                       std::tuple{0.7f, -0.7f, Rgba8{0, 128, 0, 255}},
                                       std::tuple{-0.3f, 0.7f, Rgba8{255, 0, 255, 255}},
                                       std::tuple{0.3f, 0.7f, Rgba8{0, 0, 255, 255}},
                                       std::tuple{0.0f, 0.0f, Rgba8{0, 0, 0, 255}}}) {
                    std::string e = checkPixel(image, px(x), px(y), c);
                    if (!e.empty()) return e;
                }
                return std::string();
            }};
}

RenderScene twoBlocksScene() {
    static const char* fragment = R"(#version 450
layout(std140, BIND(0, 0, 0)) uniform Frame { vec4 scale; vec4 bias; } frame;
layout(std140, BIND(1, 0, 1)) uniform Material { vec4 tint; } material;
layout(std430, BIND(1, 4, 0)) readonly buffer Colors { vec4 colors[]; };
#ifdef FACET_VK
layout(set = 0, binding = 1) uniform texture2D texA;
layout(set = 0, binding = 2) uniform sampler samp;
layout(set = 1, binding = 1) uniform texture2D texB;
layout(set = 1, binding = 2) uniform texture2D texC;
layout(set = 1, binding = 3) uniform sampler samp1;
#else
layout(binding = 0) uniform sampler2D texA_samp;
layout(binding = 1) uniform sampler2D texB_samp1;
layout(binding = 2) uniform sampler2D texC_samp1;
#endif
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 outColor;
void main() {
    int column = int(gl_FragCoord.x) * 4 / 64;
    outColor = texture(TEX2D(texA, samp), vUv) * frame.scale + texture(TEX2D(texB, samp1), vUv) * material.tint +
               texture(TEX2D(texC, samp1), vUv) * frame.bias + colors[column];
}
)";
    return {"TwoBlocksThreeTexturesStorage",
            [](Device& device) -> Result<Image> {
                auto frameLayout = device.createBlockLayout(
                    BlockLayoutBuilder("Frame", 32).texture("texA").sampler("samp").pair("texA", "samp").build());
                auto materialLayout = device.createBlockLayout(BlockLayoutBuilder("Material", 16)
                                                                   .texture("texB")
                                                                   .texture("texC")
                                                                   .sampler("samp1")
                                                                   .storageBuffer("colors", false)
                                                                   .pair("texB", "samp1")
                                                                   .pair("texC", "samp1")
                                                                   .build());
                if (!frameLayout.ok()) return frameLayout.error();
                if (!materialLayout.ok()) return materialLayout.error();
                auto texA = scene::texture(device, 1, 1, {rgba(255, 0, 0)}, "texA");
                auto texB = scene::texture(device, 1, 1, {rgba(0, 255, 0)}, "texB");
                auto texC = scene::texture(device, 1, 1, {rgba(0, 0, 255)}, "texC");
                auto samp = sampler(device, Filter::Linear);
                if (!texA.ok() || !texB.ok() || !texC.ok() || !samp.ok()) return makeError("resource creation failed");
                float colors[16];
                for (int c = 0; c < 4; ++c)
                    colors[c * 4 + 0] = colors[c * 4 + 1] = colors[c * 4 + 2] = 0.1f * c, colors[c * 4 + 3] = 0.25f;
                BufferDesc storage{sizeof(colors), BufferUsage::Storage, MemoryLocation::DeviceLocal, "colors"};
                auto colorBuffer = device.createBuffer(storage, colors);
                if (!colorBuffer.ok()) return colorBuffer.error();

                auto frame = device.createParameterBlock(frameLayout.value());
                auto material = device.createParameterBlock(materialLayout.value());
                if (!frame.ok() || !material.ok()) return makeError("block creation failed");
                const float frameData[8] = {0.25f, 0, 0, 0.25f, 0, 0, 0.25f, 0.25f};
                const float tint[4] = {0, 0.5f, 0, 0.25f};
                FACET_TRY(frame.value()->setUniformBytes(0, frameData, sizeof(frameData)));
                FACET_TRY(frame.value()->setTexture("texA", texA.value()));
                FACET_TRY(frame.value()->setSampler("samp", samp.value()));
                FACET_TRY(frame.value()->commit());
                FACET_TRY(material.value()->setUniformBytes(0, tint, sizeof(tint)));
                FACET_TRY(material.value()->setTexture("texB", texB.value()));
                FACET_TRY(material.value()->setTexture("texC", texC.value()));
                FACET_TRY(material.value()->setSampler("samp1", samp.value()));
                FACET_TRY(material.value()->setStorageBuffer("colors", colorBuffer.value()));
                FACET_TRY(material.value()->commit());
                return fullScreen(device, "two blocks", fragment, {frame.value(), material.value()});
            },
            [](const Image& image) {
                std::string e = checkPixel(image, 8, 32, {64, 128, 64, 255});
                return e.empty() ? checkPixel(image, 56, 32, {140, 204, 140, 255}) : e;
            }};
}

RenderScene cubeMapScene() {
    static const char* fragment = R"(#version 450
#ifdef FACET_VK
layout(set = 0, binding = 1) uniform textureCube tex;
layout(set = 0, binding = 2) uniform sampler samp;
#else
layout(binding = 0) uniform samplerCube tex_samp;
#endif
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 outColor;
void main() {
    const vec3 directions[6] = vec3[6](vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0),
                                       vec3(0, 0, 1), vec3(0, 0, -1));
    int column = min(int(gl_FragCoord.x) * 6 / 64, 5);
    outColor = texture(TEXCUBE(tex, samp), directions[column]);
}
)";
    return {"CubeMapFaces",
            [](Device& device) -> Result<Image> {
                TextureDesc desc;
                desc.type = TextureType::TextureCube;
                desc.width = desc.height = 2;
                desc.usage = TextureUsage::Sampled | TextureUsage::CopyDestination;
                desc.label = "cube";
                auto cube = device.createTexture(desc);
                if (!cube.ok()) return cube.error();
                const uint32_t faces[6] = {rgba(255, 0, 0), rgba(0, 255, 0),   rgba(0, 0, 255),
                                           rgba(255, 255, 0), rgba(255, 0, 255), rgba(0, 255, 255)};
                for (uint32_t face = 0; face < 6; ++face) {
                    std::vector<uint32_t> texels(4, faces[face]);
                    FACET_TRY(device.writeTexture(cube.value(), 0, face, texels.data(), 16));
                }
                auto samp = sampler(device, Filter::Nearest);
                if (!samp.ok()) return samp.error();
                auto block = textureBlock(device, "Environment", TextureType::TextureCube, cube.value(), samp.value());
                if (!block.ok()) return block.error();
                return fullScreen(device, "cube map", fragment, {block.value()});
            },
            [](const Image& image) {
                const Rgba8 expected[6] = {{255, 0, 0, 255},   {0, 255, 0, 255},   {0, 0, 255, 255},
                                           {255, 255, 0, 255}, {255, 0, 255, 255}, {0, 255, 255, 255}};
                for (uint32_t face = 0; face < 6; ++face) {
                    std::string e = checkPixel(image, face * 64 / 6 + 5, 32, expected[face]);
                    if (!e.empty()) return "face " + std::to_string(face) + ": " + e;
                }
                return std::string();
            }};
}

// Samples an 8x8 texture at LOD = the column (4 columns of 16 pixels): level k of mippedTexture is one color.
const char* const kLodColumnsFragment = R"(#version 450
#ifdef FACET_VK
layout(set = 0, binding = 1) uniform texture2D tex;
layout(set = 0, binding = 2) uniform sampler samp;
#else
layout(binding = 0) uniform sampler2D tex_samp;
#endif
layout(location = 0) in vec2 vUv;
layout(location = 0) out vec4 outColor;
void main() {
    int column = int(gl_FragCoord.x) * 4 / 64;
    outColor = textureLod(TEX2D(tex, samp), vUv, float(column));
}
)";

/// An 8x8 texture with 4 levels, each filled with one color: red, green, blue, white.
Result<Ref<Texture>> mippedTexture(Device& device) {
    TextureDesc desc;
    desc.width = desc.height = 8;
    desc.mipLevels = 4;
    desc.usage = TextureUsage::Sampled | TextureUsage::CopyDestination;
    desc.label = "mipped";
    auto tex = device.createTexture(desc);
    if (!tex.ok()) return tex.error();
    const uint32_t colors[4] = {rgba(255, 0, 0), rgba(0, 255, 0), rgba(0, 0, 255), rgba(255, 255, 255)};
    for (uint32_t mip = 0; mip < 4; ++mip) {
        uint32_t side = 8 >> mip;
        std::vector<uint32_t> texels(side * side, colors[mip]);
        FACET_TRY(device.writeTexture(tex.value(), mip, 0, texels.data(), texels.size() * 4));
    }
    return tex;
}

const Rgba8 kRed{255, 0, 0, 255}, kGreen{0, 255, 0, 255}, kBlue{0, 0, 255, 255}, kWhite{255, 255, 255, 255};

RenderScene mipScene() {
    return {"ExplicitMipLevels",
            [](Device& device) -> Result<Image> {
                auto tex = mippedTexture(device);
                if (!tex.ok()) return tex.error();
                auto samp = sampler(device, Filter::Nearest);
                if (!samp.ok()) return samp.error();
                auto block = textureBlock(device, "Mipped", TextureType::Texture2D, tex.value(), samp.value());
                if (!block.ok()) return block.error();
                return fullScreen(device, "mips", kLodColumnsFragment, {block.value()});
            },
            [](const Image& image) {
                const Rgba8 expected[4] = {kRed, kGreen, kBlue, kWhite};
                for (uint32_t mip = 0; mip < 4; ++mip) {
                    std::string e = checkPixel(image, mip * 16 + 8, 32, expected[mip]);
                    if (!e.empty()) return "mip " + std::to_string(mip) + ": " + e;
                }
                return std::string();
            }};
}

// The sampler's LOD range clamps what textureLod asks for: maxLod 0 reads the base level at any LOD (glTF's
// non-mipmap minification filters, in facet-render), minLod 2 never reads above level 2.
RenderScene lodClampScene() {
    return {"SamplerLodClamp",
            [](Device& device) -> Result<Image> {
                auto tex = mippedTexture(device);
                if (!tex.ok()) return tex.error();
                // Two renderings: maxLod 0 (its top half kept) and minLod 2 (its bottom half kept).
                SamplerDesc baseOnly;
                baseOnly.minFilter = baseOnly.magFilter = baseOnly.mipFilter = Filter::Nearest;
                baseOnly.addressU = baseOnly.addressV = baseOnly.addressW = AddressMode::ClampToEdge;
                baseOnly.maxLod = 0.0f;
                baseOnly.label = "base level only";
                SamplerDesc fromTwo = baseOnly;
                fromTwo.maxLod = 1000.0f;
                fromTwo.minLod = 2.0f;
                fromTwo.label = "levels 2 and below";
                Image out;
                for (const SamplerDesc* desc : {&baseOnly, &fromTwo}) {
                    auto samp = device.createSampler(*desc);
                    if (!samp.ok()) return samp.error();
                    auto block = textureBlock(device, "Mipped", TextureType::Texture2D, tex.value(), samp.value());
                    if (!block.ok()) return block.error();
                    auto image = fullScreen(device, desc->label, kLodColumnsFragment, {block.value()});
                    if (!image.ok()) return image.error();
                    if (desc == &baseOnly) {
                        out = image.value();
                    } else {  // the bottom half from the second rendering
                        const size_t half = size_t(out.width) * 4 * (out.height / 2);
                        std::copy(image.value().pixels.begin() + half, image.value().pixels.end(), out.pixels.begin() + half);
                    }
                }
                return out;
            },
            [](const Image& image) {
                const Rgba8 lower[4] = {kBlue, kBlue, kBlue, kWhite};
                for (uint32_t column = 0; column < 4; ++column) {
                    std::string e = checkPixel(image, column * 16 + 8, 16, kRed);
                    if (!e.empty()) return "maxLod 0, LOD " + std::to_string(column) + ": " + e;
                    e = checkPixel(image, column * 16 + 8, 48, lower[column]);
                    if (!e.empty()) return "minLod 2, LOD " + std::to_string(column) + ": " + e;
                }
                return std::string();
            }};
}

}  // namespace

std::vector<RenderScene> resourceScenes() {
    return {texturedQuadScene(), twoBlocksScene(), cubeMapScene(), mipScene(), lodClampScene()};
}

}  // namespace facet::test
