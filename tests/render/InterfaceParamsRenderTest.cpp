// The `interfaces` design (shaderlib/scene/forward_interfaces.slang): the forward pass whose material and
// light environment are interface-typed ParameterBlock globals, specialized from the host with the program's
// global arguments, one variant per (material type, light environment type) combination of the scene. On
// every requested backend it must render the stored references of the built-in scene and of the texture
// transform scene (the `blocks` design's images: the same shading code, specialized through generic entry
// points there), within the same tolerance the reference test uses.
#include <gtest/gtest.h>

#include <filesystem>

#include "GpuHarness.h"
#include "facet/render/BuiltInScene.h"
#include "facet/render/GltfLoader.h"
#include "facet/render/Renderer.h"

namespace facet::test {
namespace {

using namespace facet::render;

constexpr uint32_t kWidth = 192;
constexpr uint32_t kHeight = 108;
const std::string kReferences = std::string(FACET_SOURCE_DIR) + "/tests/render/references";
const std::string kModels = "/usr/share/assimp/models/glTF2";
// The tolerance of RenderImageTest's reference comparison: at most 3 levels per channel on at most 1% of the
// pixels (the compilers may order the same float operations differently).
const ImageTolerance kAgainstReference{3, 0.01};

struct Rendered {
    Image image;
    uint32_t variants = 0;
};

Result<Rendered> render(rhi::Device& device, const Scene& scene) {
    RenderOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.design = DesignKind::Interfaces;
    options.backend = device.backend();
    auto renderer = Renderer::create(device, scene, options);
    if (!renderer.ok()) return renderer.error();
    for (int frame = 0; frame < 2; ++frame) {  // the second frame reuses the committed blocks
        auto timing = renderer.value()->renderFrame();
        if (!timing.ok()) return timing.error();
    }
    auto image = renderer.value()->readColor();
    if (!image.ok()) return image.error();
    return Rendered{std::move(image.value()), renderer.value()->design().variantCount()};
}

void expectReference(const Image& actual, const std::string& name, const std::string& backend) {
    const std::string reference = kReferences + "/" + name + ".png";
    auto expected = readPng(reference);
    ASSERT_TRUE(expected.ok()) << expected.message();
    ImageComparison cmp = compareImages(expected.value(), actual, kAgainstReference);
    if (cmp.passes(kAgainstReference)) return;
    const std::string dir = artifactDirectory() + "/interfaces-" + name + "-" + backend;
    std::filesystem::create_directories(dir);
    (void)writePng(dir + "/actual.png", actual);
    (void)writePng(dir + "/difference.png", cmp.difference);
    ADD_FAILURE() << "against " << reference << ": " << cmp.summary() << " (images in " << dir << ")";
}

TEST(InterfaceParamsRender, SpecializedProgramsRenderTheReferencesOnEveryBackend) {
    const Scene builtIn = builtInScene(BuiltInSceneOptions{24, 1});
    std::vector<std::pair<std::string, Scene>> scenes;
    scenes.emplace_back("BuiltIn", builtIn);
    if (std::filesystem::exists(kModels)) {
        auto loaded = loadGltfScene(kModels + "/textureTransform/TextureTransformTest.gltf");
        ASSERT_TRUE(loaded.ok()) << loaded.message();
        if (loaded.value().lights.empty()) addDefaultLights(loaded.value());
        scenes.emplace_back("TextureTransform", std::move(loaded.value()));
    }
    for (rhi::Backend backend : requestedBackends()) {
        SCOPED_TRACE(std::string(rhi::backendName(backend)));
        Result<TestDevice> device = createTestDevice(backend);
        ASSERT_TRUE(device.ok()) << "backend " << rhi::backendName(backend)
                                 << " was requested but did not start: " << device.message();
        uint32_t combinations = 0;
        for (const auto& [name, scene] : scenes) {
            auto rendered = render(*device.value(), scene);
            ASSERT_TRUE(rendered.ok()) << name << ": " << rendered.message();
            combinations += rendered.value().variants;
            expectReference(rendered.value().image, name, std::string(rhi::backendName(backend)));
        }
        // Each variant is one (material type, light environment type) pair given as global arguments.
        EXPECT_GE(combinations, 3u) << "the scenes must specialize the program for at least three combinations";
        device.value().device.reset();
        EXPECT_EQ(device.value().problems(), "") << "the backend reported problems";
    }
}

}  // namespace
}  // namespace facet::test
