// Runs every render scene on every requested backend: each image must hold the scene's expected pixels, and
// the backends' images must match each other within the tolerance of the foundation issue (max channel
// difference 1, at most 0.1% of pixels differing). On failure the images and difference images are written.
#include <gtest/gtest.h>

#include "GpuTest.h"
#include "Scenes.h"

namespace facet::test {
namespace {

std::vector<RenderScene> allScenes() {
    std::vector<RenderScene> scenes = basicScenes();
    for (RenderScene& s : resourceScenes()) scenes.push_back(std::move(s));
    return scenes;
}

class CrossBackendRender : public ::testing::TestWithParam<RenderScene> {};

TEST_P(CrossBackendRender, SameImageOnEveryBackend) {
    const RenderScene& scene = GetParam();
    std::vector<std::pair<rhi::Backend, Image>> images;
    for (rhi::Backend backend : requestedBackends()) {
        SCOPED_TRACE(std::string(rhi::backendName(backend)));
        Result<TestDevice> device = createTestDevice(backend);
        ASSERT_TRUE(device.ok()) << "backend " << rhi::backendName(backend)
                                 << " was requested but did not start: " << device.message();
        {
            Result<Image> image = scene.render(*device.value());
            ASSERT_TRUE(image.ok()) << image.message();
            std::string wrong = scene.expect(image.value());
            if (!wrong.empty()) {
                std::string path = artifactDirectory() + "/" + scene.name + "-" +
                                   std::string(rhi::backendName(backend)) + ".png";
                (void)writePng(path, image.value());
                ADD_FAILURE() << wrong << " (image written to " << path << ")";
            }
            images.emplace_back(backend, std::move(image.value()));
        }
        device.value().device.reset();
        EXPECT_EQ(device.value().problems(), "") << "the backend reported problems";
    }
    std::string mismatch = compareAcrossBackends(scene.name, images, ImageTolerance{1, 0.001});
    EXPECT_EQ(mismatch, "");
}

INSTANTIATE_TEST_SUITE_P(Scenes, CrossBackendRender, ::testing::ValuesIn(allScenes()),
                         [](const ::testing::TestParamInfo<RenderScene>& info) { return info.param.name; });

}  // namespace
}  // namespace facet::test
