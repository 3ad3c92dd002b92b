#include "GpuHarness.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>


namespace facet::test {

std::vector<rhi::Backend> requestedBackends() {
    const char* env = std::getenv("FACET_BACKENDS");
    if (!env || !*env) return {rhi::Backend::Vulkan, rhi::Backend::GlEgl, rhi::Backend::GlOsmesa};
    std::vector<rhi::Backend> result;
    std::stringstream list(env);
    std::string name;
    while (std::getline(list, name, ',')) {
        rhi::Backend backend;
        if (!rhi::parseBackend(name, backend)) {
            std::fprintf(stderr, "FACET_BACKENDS names unknown backend '%s'\n", name.c_str());
            std::abort();
        }
        result.push_back(backend);
    }
    return result;
}

std::string TestDevice::problems() const {
    std::string out;
    for (const std::string& m : *messages) out += m + "\n";
    return out;
}

Result<TestDevice> createTestDevice(rhi::Backend backend) {
    TestDevice test;
    rhi::DeviceDesc desc;
    desc.backend = backend;
    desc.validation = true;
    auto messages = test.messages;
    desc.onMessage = [messages](rhi::MessageSeverity severity, std::string_view text) {
        if (severity == rhi::MessageSeverity::Info) return;
        messages->push_back(std::string(severity == rhi::MessageSeverity::Error ? "error: " : "warning: ") +
                            std::string(text));
    };
    Result<std::unique_ptr<rhi::Device>> device = rhi::createDevice(desc);
    if (!device.ok()) return device.error();
    test.device = std::move(device.value());
    return test;
}

Result<Image> readImage(rhi::Device& device, const rhi::Ref<rhi::Texture>& texture) {
    const rhi::TextureDesc& desc = texture->desc();
    if (desc.format != rhi::Format::RGBA8Unorm && desc.format != rhi::Format::RGBA8Srgb)
        return makeError("readImage: texture '" + desc.label + "' is not RGBA8");
    Result<std::vector<uint8_t>> bytes = device.readTexture(texture, 0, 0);
    if (!bytes.ok()) return bytes.error();
    return Image{desc.width, desc.height, std::move(bytes.value())};
}

std::string artifactDirectory() {
    const char* env = std::getenv("FACET_TEST_OUTPUT");
    std::string dir = env && *env ? env : "test-output";
    std::filesystem::create_directories(dir);
    return dir;
}

std::string compareAcrossBackends(const std::string& testName,
                                  const std::vector<std::pair<rhi::Backend, Image>>& images,
                                  const ImageTolerance& tolerance) {
    std::string failures;
    for (size_t i = 0; i < images.size(); ++i) {
        for (size_t j = i + 1; j < images.size(); ++j) {
            ImageComparison cmp = compareImages(images[i].second, images[j].second, tolerance);
            if (cmp.passes(tolerance)) continue;
            std::string a(rhi::backendName(images[i].first)), b(rhi::backendName(images[j].first));
            std::string dir = artifactDirectory() + "/" + testName;
            std::filesystem::create_directories(dir);
            std::string files;
            for (const auto& [backend, image] : images) {
                std::string path = dir + "/" + std::string(rhi::backendName(backend)) + ".png";
                if (writePng(path, image).ok()) files += " " + path;
            }
            std::string diffPath = dir + "/diff-" + a + "-" + b + ".png";
            if (cmp.sizesMatch && writePng(diffPath, cmp.difference).ok()) files += " " + diffPath;
            failures += testName + ": " + a + " vs " + b + ": " + cmp.summary() + "; images:" + files + "\n";
        }
    }
    return failures;
}

std::string checkPixel(const Image& image, uint32_t x, uint32_t y, Rgba8 expected, int tolerance) {
    if (x >= image.width || y >= image.height) return "pixel (" + std::to_string(x) + "," + std::to_string(y) + ") is outside the image";
    const uint8_t* p = image.pixel(x, y);
    int want[4] = {expected.r, expected.g, expected.b, expected.a};
    for (int c = 0; c < 4; ++c) {
        if (std::abs(int(p[c]) - want[c]) > tolerance) {
            std::ostringstream out;
            out << "pixel (" << x << "," << y << ") is (" << int(p[0]) << "," << int(p[1]) << "," << int(p[2]) << ","
                << int(p[3]) << "), expected (" << want[0] << "," << want[1] << "," << want[2] << "," << want[3]
                << ") +-" << tolerance;
            return out.str();
        }
    }
    return "";
}

}  // namespace facet::test
