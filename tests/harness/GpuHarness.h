#pragma once
// Shared machinery of the GPU tests: which backends to run, devices with the backend's own checking on
// (Vulkan validation layer, GL debug output) and every message captured, shaders written once for both APIs,
// and cross-backend image comparison that leaves the images behind when it fails.
#include <memory>
#include <string>
#include <vector>

#include "facet/backends/GlslProgram.h"
#include "facet/common/Image.h"
#include "facet/rhi/Rhi.h"

namespace facet::test {

/// The backends to run: FACET_BACKENDS (comma-separated names) or all three. An unknown name aborts the run,
/// so a misspelt backend is never silently skipped.
std::vector<rhi::Backend> requestedBackends();

/// A device with validation on; every message is kept so the test can fail on any warning or error.
struct TestDevice {
    std::unique_ptr<rhi::Device> device;
    std::shared_ptr<std::vector<std::string>> messages = std::make_shared<std::vector<std::string>>();
    rhi::Device* operator->() const { return device.get(); }
    rhi::Device& operator*() const { return *device; }
    /// "" when the backend reported no warning or error, else all of them, one per line.
    std::string problems() const;
};

/// Creates the device or returns the creation error (tests then fail: a requested backend must run).
Result<TestDevice> createTestDevice(rhi::Backend backend);

/// One GLSL source for both APIs; see facet/backends/GlslProgram.h for the macros it may use.
using StageSource = rhi::GlslStage;

/// Compiles the sources for the device's backend (glslang -> SPIR-V + spirv-val for Vulkan) and creates the
/// program.
inline Result<rhi::Ref<rhi::ShaderProgram>> makeProgram(rhi::Device& device, const std::vector<StageSource>& stages,
                                                        std::vector<rhi::Ref<rhi::BlockLayout>> blocks,
                                                        const std::string& label) {
    return rhi::createGlslProgram(device, stages, std::move(blocks), label);
}

/// Reads an RGBA8 texture into an Image.
Result<Image> readImage(rhi::Device& device, const rhi::Ref<rhi::Texture>& texture);

/// Directory for test artefacts: $FACET_TEST_OUTPUT or ./test-output; created on demand.
std::string artifactDirectory();

/// Compares every pair of images (by backend) with the tolerance; on failure writes each image and the
/// difference images under artifactDirectory()/testName and returns a message naming the files.
std::string compareAcrossBackends(const std::string& testName,
                                  const std::vector<std::pair<rhi::Backend, Image>>& images,
                                  const ImageTolerance& tolerance);

/// A packed RGBA8 color, for pixel expectations.
struct Rgba8 {
    int r, g, b, a;
};
/// "" when the pixel at (x, y) is within `tolerance` of `expected` on every channel, else a description.
std::string checkPixel(const Image& image, uint32_t x, uint32_t y, Rgba8 expected, int tolerance = 1);

}  // namespace facet::test
