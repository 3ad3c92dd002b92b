// The paper's listings on the GPU: forwardPass (listing 3) specialized for four (material, light environment)
// pairs through the compiler API (Session::compileProgram), its blocks created from reflection and filled by
// path (BlockFiller), drawn with a vertex stage written in the language, on every requested backend. The
// backends' images must match (max channel difference 2, at most 0.5% of pixels; llvmpipe and lavapipe share
// their rasterizer, the texture filtering may round apart); each image must also be lit (not the clear color),
// so a shader that writes nothing cannot pass. On failure the images and difference images are written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <set>

#include "BlockFiller.h"
#include "GpuHarness.h"
#include "facet/compiler/Session.h"
#include "facet/rhi/reflect/ReflectedProgram.h"

namespace facet::test {
namespace {

using namespace rhi;
namespace fc = compiler;

const std::string kPaper = std::string(FACET_SOURCE_DIR) + "/tests/compiler/sema/accept/paper";
const std::string kShaders = std::string(FACET_SOURCE_DIR) + "/tests/paper/shaders";
constexpr uint32_t kSize = 64;

struct Variant {
    std::string name;
    std::string material;
    std::string lights;
};

const Variant kVariants[] = {
    {"TexturedLambertian_Directional", "TexturedLambertian", "DirectionalLight"},
    {"TexturedLambertian_PointArray", "TexturedLambertian", "LightArray<PointLight, 4>"},
    {"ConstantDisney_PairDirectionalPoint", "ConstantDisney", "LightPair<DirectionalLight, PointLight>"},
    {"TexturedLambertian_PaperEnvironment", "TexturedLambertian",
     "LightPair<DirectionalLight, LightArray<PointLight, 4>>"},
    {"ConstantDisney_QuadLight", "ConstantDisney", "LightPair<QuadLight, DirectionalLight>"},
};

void PrintTo(const Variant& v, std::ostream* out) { *out << v.name; }

Result<Ref<Texture>> checkerTexture(Device& device) {
    TextureDesc desc;
    desc.width = desc.height = 4;
    desc.usage = TextureUsage::Sampled | TextureUsage::CopyDestination;
    desc.label = "albedo";
    auto texture = device.createTexture(desc);
    if (!texture.ok()) return texture;
    std::vector<uint32_t> texels(16);
    for (uint32_t i = 0; i < 16; ++i) texels[i] = ((i + i / 4) % 2) ? 0xff3080e0u : 0xffe0c040u;
    FACET_TRY(device.writeTexture(texture.value(), 0, 0, texels.data(), texels.size() * 4));
    return texture;
}

/// Compiles the variant for the device's backend, builds its blocks from reflection, draws, reads back.
Result<Image> renderVariant(Device& device, Backend backend, const Variant& variant) {
    fc::SessionDesc sessionDesc;
    sessionDesc.searchPaths = {kPaper, kShaders};
    fc::Session session(sessionDesc);
    auto scene = session.loadModuleFromFile(kShaders + "/paper_scene.slang");
    if (!scene.ok()) return scene.error();
    auto forward = session.loadModule("forward_pass");
    if (!forward.ok()) return forward.error();
    auto vertex = session.findEntryPoint(*scene.value(), "paperVertex");
    auto fragment = session.findEntryPoint(*forward.value(), "forwardPass");
    if (!vertex.ok() || !fragment.ok()) return makeError(vertex.message() + fragment.message());
    auto material = session.findType(*forward.value(), variant.material);
    auto lights = session.findType(*forward.value(), variant.lights);
    if (!material.ok() || !lights.ok()) return makeError(material.message() + lights.message());

    fc::ProgramRequest request;
    request.entryPoints = {vertex.value(), fragment.value()};
    request.args = {fc::SpecializationArg::ofType(material.value()), fc::SpecializationArg::ofType(lights.value())};
    request.target = backend == Backend::Vulkan ? fc::Target::Spirv : fc::Target::GlslOpenGL;
    // The vertex entry has no generic parameters; the arguments are the fragment's.
    auto compiled = session.compileProgram(request);
    if (!compiled.ok()) return compiled.error();
    const fc::CompiledProgram& program = *compiled.value();

    auto shaderProgram = reflect::createProgram(device, program, variant.name);
    if (!shaderProgram.ok()) return shaderProgram.error();

    auto texture = checkerTexture(device);
    if (!texture.ok()) return texture.error();
    SamplerDesc samplerDesc;
    samplerDesc.minFilter = samplerDesc.magFilter = samplerDesc.mipFilter = Filter::Nearest;
    samplerDesc.label = "albedo sampler";
    auto sampler = device.createSampler(samplerDesc);
    if (!sampler.ok()) return sampler.error();
    FillValues values{texture.value(), sampler.value(), 2};
    std::vector<Ref<ParameterBlock>> blocks;
    for (size_t i = 0; i < program.bindings.blocks.size(); ++i) {
        auto block = device.createParameterBlock(shaderProgram.value().blockLayouts[i]);
        if (!block.ok()) return block.error();
        FACET_TRY(fillBlock(*block.value(), program.bindings.blocks[i].layout, values));
        blocks.push_back(block.value());
    }

    GraphicsPipelineDesc pipelineDesc;
    pipelineDesc.program = shaderProgram.value().program;
    pipelineDesc.label = variant.name;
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
    for (uint32_t i = 0; i < blocks.size(); ++i) encoder->setBlock(i, blocks[i]);
    encoder->draw(3);
    encoder->endRenderPass();
    auto list = encoder->finish();
    if (!list.ok()) return list.error();
    FACET_TRY(device.submit(list.value()));
    FACET_TRY(device.waitIdle());
    return readImage(device, target.value());
}

/// How many pixels are not the clear color (the full-screen triangle covers every pixel when it draws).
size_t litPixels(const Image& image) {
    size_t lit = 0;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            const uint8_t* p = image.pixel(x, y);
            if (p[0] || p[1] || p[2] || p[3]) ++lit;
        }
    return lit;
}

/// How many different colors the image holds: the checker texture or lighting that varies over the plane
/// gives several; a shader that writes one constant (or saturates everywhere) gives one.
size_t distinctColors(const Image& image) {
    std::set<uint32_t> colors;
    for (size_t i = 0; i + 3 < image.pixels.size(); i += 4) {
        uint32_t c;
        std::memcpy(&c, &image.pixels[i], 4);
        colors.insert(c);
    }
    return colors.size();
}

class PaperForwardPass : public ::testing::TestWithParam<Variant> {};

TEST_P(PaperForwardPass, SameImageOnEveryBackend) {
    const Variant& variant = GetParam();
    std::vector<std::pair<Backend, Image>> images;
    for (Backend backend : requestedBackends()) {
        SCOPED_TRACE(std::string(backendName(backend)));
        Result<TestDevice> device = createTestDevice(backend);
        ASSERT_TRUE(device.ok()) << "backend " << backendName(backend)
                                 << " was requested but did not start: " << device.message();
        {
            Result<Image> image = renderVariant(*device.value(), backend, variant);
            ASSERT_TRUE(image.ok()) << image.message();
            EXPECT_EQ(litPixels(image.value()), size_t(kSize) * kSize) << "the draw left pixels at the clear color";
            EXPECT_GE(distinctColors(image.value()), 2u) << "the image is one flat color";
            // FACET_PAPER_IMAGES=DIR keeps every image, to look at them (failures always write theirs).
            if (const char* dir = std::getenv("FACET_PAPER_IMAGES"))
                (void)writePng(std::string(dir) + "/" + variant.name + "-" + std::string(backendName(backend)) + ".png",
                               image.value());
            images.emplace_back(backend, std::move(image.value()));
        }
        device.value().device.reset();
        EXPECT_EQ(device.value().problems(), "") << "the backend reported problems";
    }
    EXPECT_EQ(compareAcrossBackends("paper-" + variant.name, images, ImageTolerance{2, 0.005}), "");
}

INSTANTIATE_TEST_SUITE_P(Variants, PaperForwardPass, ::testing::ValuesIn(kVariants),
                         [](const ::testing::TestParamInfo<Variant>& info) { return info.param.name; });

}  // namespace
}  // namespace facet::test
