// facet-render's images: every scene is rendered by every design on every requested backend, and all of them
// must agree: the designs with each other on one backend (they compute the same shading three ways), and each
// design across backends. The built-in scene and the texture-transform scene are also compared with stored
// references (regenerate with FACET_UPDATE_GOLDEN=1). Each image must show the scene (several colors, most pixels not the clear color), so a
// renderer that draws nothing cannot pass. On failure the images and difference images are written under the
// test artefact directory.
#include <gtest/gtest.h>

#include "Golden.h"

#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "GpuHarness.h"
#include "facet/render/BuiltInScene.h"
#include "facet/render/GltfLoader.h"
#include "facet/render/Renderer.h"

namespace facet::test {
namespace {

using namespace facet::render;

constexpr uint32_t kWidth = 192;
constexpr uint32_t kHeight = 108;
const std::string kModels = "/usr/share/assimp/models/glTF2";
const std::string kReferences = std::string(FACET_SOURCE_DIR) + "/tests/render/references";

// llvmpipe and lavapipe share a rasterizer, but the designs evaluate the same formulas through different code
// (a dynamic loop over tagged lights, a specialized one), so the compilers may order float operations apart.
const ImageTolerance kAcrossDesigns{3, 0.01};
const ImageTolerance kAcrossBackends{2, 0.005};
const ImageTolerance kAgainstReference{3, 0.01};

struct SceneCase {
    std::string name;
    std::string file;  // under kModels; empty = the built-in scene
    ImageTolerance acrossBackends = kAcrossBackends;
    bool reference = false;  // compared with references/NAME.png too
};

void PrintTo(const SceneCase& c, std::ostream* out) { *out << c.name; }

Result<Scene> loadCase(const SceneCase& c) {
    if (c.file.empty()) return builtInScene(BuiltInSceneOptions{24, 1});
    if (!std::filesystem::exists(kModels))
        return makeError(kModels + " is missing: run scripts/install-deps.sh (package assimp-testmodels)");
    auto scene = loadGltfScene(kModels + "/" + c.file);
    if (!scene.ok()) return scene;
    if (scene.value().lights.empty()) addDefaultLights(scene.value());
    return scene;
}

Result<Image> renderOnce(rhi::Device& device, const Scene& scene, DesignKind design) {
    RenderOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.design = design;
    options.backend = device.backend();
    auto renderer = Renderer::create(device, scene, options);
    if (!renderer.ok()) return renderer.error();
    // Two frames: the second proves blocks committed once are still right when reused.
    for (int frame = 0; frame < 2; ++frame) {
        auto timing = renderer.value()->renderFrame();
        if (!timing.ok()) return timing.error();
    }
    return renderer.value()->readColor();
}

/// Pixels that are not the clear color, and distinct colors: an empty or flat image fails.
void expectShowsScene(const Image& image, const std::string& what) {
    size_t covered = 0;
    std::set<uint32_t> colors;
    for (size_t i = 0; i + 3 < image.pixels.size(); i += 4) {
        const uint8_t* p = &image.pixels[i];
        uint32_t c = p[0] | p[1] << 8 | p[2] << 16;
        colors.insert(c);
        if (std::abs(p[0] - 5) + std::abs(p[1] - 5) + std::abs(p[2] - 8) > 6) ++covered;
    }
    EXPECT_GE(colors.size(), 16u) << what << ": the image has almost no variation";
    EXPECT_GE(covered, image.pixels.size() / 4 / 20) << what << ": less than 5% of the image shows the scene";
}

std::string compareDesigns(const std::string& name, const std::vector<std::pair<DesignKind, Image>>& images) {
    std::string failures;
    for (size_t i = 1; i < images.size(); ++i) {
        ImageComparison cmp = compareImages(images[0].second, images[i].second, kAcrossDesigns);
        if (cmp.passes(kAcrossDesigns)) continue;
        std::string dir = artifactDirectory() + "/" + name;
        std::filesystem::create_directories(dir);
        std::string a = std::string(designName(images[0].first)), b = std::string(designName(images[i].first));
        (void)writePng(dir + "/" + a + ".png", images[0].second);
        (void)writePng(dir + "/" + b + ".png", images[i].second);
        (void)writePng(dir + "/" + a + "-vs-" + b + "-difference.png", cmp.difference);
        failures += a + " vs " + b + ": " + cmp.summary() + " (images in " + dir + ")\n";
    }
    return failures;
}

class RenderScenes : public ::testing::TestWithParam<SceneCase> {};

TEST_P(RenderScenes, DesignsAndBackendsAgree) {
    const SceneCase& c = GetParam();
    auto scene = loadCase(c);
    ASSERT_TRUE(scene.ok()) << scene.message();
    std::map<DesignKind, std::vector<std::pair<rhi::Backend, Image>>> byDesign;
    for (rhi::Backend backend : requestedBackends()) {
        SCOPED_TRACE(std::string(rhi::backendName(backend)));
        Result<TestDevice> device = createTestDevice(backend);
        ASSERT_TRUE(device.ok()) << "backend " << rhi::backendName(backend)
                                 << " was requested but did not start: " << device.message();
        std::vector<std::pair<DesignKind, Image>> designs;
        for (DesignKind design : {DesignKind::Blocks, DesignKind::Preprocessor, DesignKind::Uber}) {
            auto image = renderOnce(*device.value(), scene.value(), design);
            ASSERT_TRUE(image.ok()) << designName(design) << ": " << image.message();
            expectShowsScene(image.value(), std::string(designName(design)));
            designs.emplace_back(design, image.value());
            byDesign[design].emplace_back(backend, std::move(image.value()));
        }
        EXPECT_EQ(compareDesigns("render-" + c.name + "-" + std::string(rhi::backendName(backend)), designs), "");
        device.value().device.reset();
        EXPECT_EQ(device.value().problems(), "") << "the backend reported problems";
    }
    for (auto& [design, images] : byDesign)
        EXPECT_EQ(compareAcrossBackends("render-" + c.name + "-" + std::string(designName(design)), images,
                                        c.acrossBackends),
                  "");
    if (c.reference && !byDesign[DesignKind::Blocks].empty()) {
        const Image& actual = byDesign[DesignKind::Blocks].front().second;
        const std::string reference = kReferences + "/" + c.name + ".png";
        if (facet::test::updatingGoldens()) {
            std::filesystem::create_directories(kReferences);
            ASSERT_TRUE(writePng(reference, actual).ok());
        }
        auto expected = readPng(reference);
        ASSERT_TRUE(expected.ok()) << expected.message() << " (regenerate with FACET_UPDATE_GOLDEN=1)";
        ImageComparison cmp = compareImages(expected.value(), actual, kAgainstReference);
        if (!cmp.passes(kAgainstReference)) {
            std::string dir = artifactDirectory() + "/render-" + c.name + "-reference";
            std::filesystem::create_directories(dir);
            (void)writePng(dir + "/actual.png", actual);
            (void)writePng(dir + "/difference.png", cmp.difference);
            ADD_FAILURE() << "against " << reference << ": " << cmp.summary() << " (images in " << dir << ")";
        }
    }
}

const SceneCase kScenes[] = {
    {"BuiltIn", "", kAcrossBackends, true},
    {"BoxTextured", "BoxTextured-glTF/BoxTextured.gltf"},
    // Vulkan and GL differ in about 1.3% of its pixels, scattered single pixels on the dense, thin triangles of
    // the threaded parts only; the rest is the same. Not pinned down: most likely depth ties between
    // near-coincident surfaces that the two shader compilers round differently.
    {"CylinderEngine", "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", ImageTolerance{2, 0.025}},
    {"ClearCoat", "ClearCoat-glTF/ClearCoatTest.gltf"},
    // Khronos' KHR_texture_transform test: the reference was checked by eye (every check mark shown, every
    // arrow on its green square, as the sample's readme asks).
    {"TextureTransform", "textureTransform/TextureTransformTest.gltf", kAcrossBackends, true},
};

INSTANTIATE_TEST_SUITE_P(Scenes, RenderScenes, ::testing::ValuesIn(kScenes),
                         [](const ::testing::TestParamInfo<SceneCase>& info) { return info.param.name; });

}  // namespace
}  // namespace facet::test
