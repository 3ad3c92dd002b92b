// Face culling in facet-render: single-sided materials cull back faces, with the front face flipped for draws
// whose world matrix mirrors. The built-in scene has only closed meshes and a ground plane seen from above, and
// every fifth object is mirrored, so culling must not change a pixel beyond depth ties at silhouettes: a
// wrong winding (or a mirrored draw left unflipped) shows the inside of those objects instead. Every design on
// every requested backend, against the same design with --no-culling.
#include <gtest/gtest.h>

#include <filesystem>

#include "GpuHarness.h"
#include "facet/render/BuiltInScene.h"
#include "facet/render/Renderer.h"

namespace facet::test {
namespace {

using namespace facet::render;

// Silhouette pixels where a back face and a front face tie in depth may differ; nothing else.
const ImageTolerance kCullingChangesNothing{2, 0.002};

Result<Image> render(rhi::Device& device, const Scene& scene, DesignKind design, bool cullFaces) {
    RenderOptions options;
    options.width = 320;
    options.height = 180;
    options.design = design;
    options.backend = device.backend();
    options.cullFaces = cullFaces;
    auto renderer = Renderer::create(device, scene, options);
    if (!renderer.ok()) return renderer.error();
    auto timing = renderer.value()->renderFrame();
    if (!timing.ok()) return timing.error();
    return renderer.value()->readColor();
}

TEST(FaceCulling, ChangesNoPixelOfTheBuiltInSceneWithMirroredObjects) {
    const Scene scene = builtInScene(BuiltInSceneOptions{24, 1});
    size_t mirrored = 0;
    for (const DrawItem& draw : scene.draws) mirrored += glm::determinant(glm::mat3(draw.world)) < 0.0f;
    ASSERT_GE(mirrored, 4u) << "the scene must hold mirrored draws for this test to mean anything";
    for (rhi::Backend backend : requestedBackends()) {
        SCOPED_TRACE(std::string(rhi::backendName(backend)));
        Result<TestDevice> device = createTestDevice(backend);
        ASSERT_TRUE(device.ok()) << "backend " << rhi::backendName(backend)
                                 << " was requested but did not start: " << device.message();
        for (DesignKind design : {DesignKind::Blocks, DesignKind::Preprocessor, DesignKind::Uber}) {
            auto culled = render(*device.value(), scene, design, true);
            ASSERT_TRUE(culled.ok()) << designName(design) << ": " << culled.message();
            auto unculled = render(*device.value(), scene, design, false);
            ASSERT_TRUE(unculled.ok()) << designName(design) << ": " << unculled.message();
            ImageComparison cmp = compareImages(unculled.value(), culled.value(), kCullingChangesNothing);
            if (!cmp.passes(kCullingChangesNothing)) {
                const std::string dir = artifactDirectory() + "/face-culling-" + std::string(rhi::backendName(backend)) +
                                        "-" + std::string(designName(design));
                std::filesystem::create_directories(dir);
                (void)writePng(dir + "/culled.png", culled.value());
                (void)writePng(dir + "/unculled.png", unculled.value());
                (void)writePng(dir + "/difference.png", cmp.difference);
                ADD_FAILURE() << designName(design) << ": culling changed the image: " << cmp.summary() << " (images in "
                              << dir << ")";
            }
        }
        device.value().device.reset();
        EXPECT_EQ(device.value().problems(), "") << "the backend reported problems";
    }
}

}  // namespace
}  // namespace facet::test
