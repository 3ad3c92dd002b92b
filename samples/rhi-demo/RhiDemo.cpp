// facet-rhi-demo: renders the RHI demo scene on every backend (or the ones named) to PNG files, prints where
// they are, and compares the backends' images with each other.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "DemoScene.h"
#include "facet/rhi/Window.h"

using namespace facet;

namespace {

void usage() {
    std::printf(
        "usage: facet-rhi-demo [--backend vulkan|gl-egl|gl-osmesa|all]... [--output-dir DIR]\n"
        "                      [--width N] [--height N] [--frames N] [--validation] [--window]\n"
        "Renders a grid of lit, textured cubes through parameter blocks on each backend, writes\n"
        "DIR/rhi-demo-<backend>.png (default DIR: out) and compares the images across backends.\n"
        "--window also shows every frame in a window (needs a display; vulkan and gl-egl only).\n"
        "--validation turns on the Vulkan validation layer / GL debug output (default in debug builds).\n");
}

struct Options {
    std::vector<rhi::Backend> backends;
    std::string outputDir = "out";
    uint32_t width = 512, height = 512, frames = 1;
#ifdef NDEBUG
    bool validation = false;
#else
    bool validation = true;  // debug runs check every call with the backend's own validation
#endif
    bool window = false;
};

bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        if (arg == "--help" || arg == "-h") {
            usage();
            std::exit(0);
        } else if (arg == "--backend") {
            const char* v = next();
            if (!v) return false;
            if (std::strcmp(v, "all") == 0) {
                o.backends = {rhi::Backend::Vulkan, rhi::Backend::GlEgl, rhi::Backend::GlOsmesa};
                continue;
            }
            rhi::Backend b;
            if (!rhi::parseBackend(v, b)) {
                std::fprintf(stderr, "facet-rhi-demo: unknown backend '%s'\n", v);
                return false;
            }
            o.backends.push_back(b);
        } else if (arg == "--output-dir") {
            const char* v = next();
            if (!v) return false;
            o.outputDir = v;
        } else if (arg == "--width" || arg == "--height" || arg == "--frames") {
            const char* v = next();
            long n = v ? std::strtol(v, nullptr, 10) : 0;
            if (n <= 0 || n > 16384) {
                std::fprintf(stderr, "facet-rhi-demo: %s needs a positive number\n", arg.c_str());
                return false;
            }
            (arg == "--width" ? o.width : arg == "--height" ? o.height : o.frames) = uint32_t(n);
        } else if (arg == "--validation") {
            o.validation = true;
        } else if (arg == "--window") {
            o.window = true;
        } else {
            std::fprintf(stderr, "facet-rhi-demo: unknown option '%s'\n", arg.c_str());
            return false;
        }
    }
    if (o.backends.empty()) {
        o.backends = {rhi::Backend::Vulkan, rhi::Backend::GlEgl};
        if (!o.window) o.backends.push_back(rhi::Backend::GlOsmesa);  // OSMesa has no on-screen path
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    if (!parse(argc, argv, options)) {
        usage();
        return 2;
    }
    std::filesystem::create_directories(options.outputDir);
    std::vector<std::pair<rhi::Backend, Image>> images;
    int failures = 0;
    for (rhi::Backend backend : options.backends) {
        std::string name(rhi::backendName(backend));
        rhi::DeviceDesc desc;
        desc.backend = backend;
        desc.validation = options.validation;
        uint32_t warnings = 0;
        desc.onMessage = [&warnings, name](rhi::MessageSeverity severity, std::string_view text) {
            if (severity == rhi::MessageSeverity::Info) return;
            ++warnings;
            std::fprintf(stderr, "%s: %s: %.*s\n", name.c_str(),
                         severity == rhi::MessageSeverity::Error ? "error" : "warning", int(text.size()),
                         text.data());
        };
        std::optional<rhi::Window> window;
        if (options.window) {
            auto opened = rhi::Window::open(backend, options.width, options.height, "Facet RHI demo: " + name);
            if (!opened.ok()) {
                std::fprintf(stderr, "%s: %s\n", name.c_str(), opened.message().c_str());
                ++failures;
                continue;
            }
            window.emplace(std::move(opened.value()));
            desc.window = window->handle();
        }
        auto device = rhi::createDevice(desc);
        if (!device.ok()) {
            std::fprintf(stderr, "%s: %s\n", name.c_str(), device.message().c_str());
            ++failures;
            continue;
        }
        const rhi::DeviceInfo& info = device.value()->info();
        std::printf("%-9s %s on %s\n", name.c_str(), info.apiVersion.c_str(), info.deviceName.c_str());
        auto start = std::chrono::steady_clock::now();
        auto scene = demo::DemoScene::create(*device.value(), options.width, options.height);
        Status status = scene.ok() ? Status{} : Status(scene.error());
        for (uint32_t f = 0; status.ok() && f < options.frames; ++f) {
            status = scene.value()->renderFrame(0.6f + 0.05f * float(f));
            if (status.ok() && window) {
                status = device.value()->present(scene.value()->colorTarget());
                window->pollEvents();
                if (window->shouldClose()) break;
            }
        }
        Result<Image> image = status.ok() ? scene.value()->readColor() : Result<Image>(status.error());
        double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (!image.ok()) {
            std::fprintf(stderr, "%s: %s\n", name.c_str(), image.message().c_str());
            ++failures;
            continue;
        }
        std::string path = options.outputDir + "/rhi-demo-" + name + ".png";
        Status written = writePng(path, image.value());
        if (!written.ok()) {
            std::fprintf(stderr, "%s: %s\n", name.c_str(), written.message().c_str());
            ++failures;
            continue;
        }
        std::printf("          %u frame(s) of %u draws in %.1f ms (first draw compiles the shaders) -> %s\n",
                    options.frames, scene.value()->drawCount(), ms,
                    std::filesystem::absolute(path).string().c_str());
        images.emplace_back(backend, std::move(image.value()));
        scene = makeError("done");  // the scene's objects go before the device
        device.value().reset();
        if (warnings) {
            std::fprintf(stderr, "%s: the backend reported %u warning(s) or error(s)\n", name.c_str(), warnings);
            ++failures;
        }
    }
    ImageTolerance tolerance{1, 0.001};
    for (size_t i = 0; i < images.size(); ++i)
        for (size_t j = i + 1; j < images.size(); ++j) {
            ImageComparison cmp = compareImages(images[i].second, images[j].second, tolerance);
            std::printf("%s vs %s: %s -> %s\n", std::string(rhi::backendName(images[i].first)).c_str(),
                        std::string(rhi::backendName(images[j].first)).c_str(), cmp.summary().c_str(),
                        cmp.passes(tolerance) ? "match" : "MISMATCH");
            if (!cmp.passes(tolerance)) ++failures;
        }
    return failures ? 1 : 0;
}
