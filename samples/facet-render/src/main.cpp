// facet-render: renders the built-in scene or a glTF 2.0 file with one of the three shading-system designs, on
// any backend, headless to PNG or in a window, and prints what it did and where the time went.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "facet/render/BuiltInScene.h"
#include "facet/render/GltfLoader.h"
#include "facet/render/RenderOptions.h"
#include "facet/render/Renderer.h"
#include "facet/rhi/Window.h"

namespace {

using namespace facet;
using namespace facet::render;

struct Stats {
    double median = 0, minimum = 0, mean = 0;
};

Stats statsOf(std::vector<double> values) {
    Stats s;
    if (values.empty()) return s;
    std::sort(values.begin(), values.end());
    s.median = values[values.size() / 2];
    s.minimum = values.front();
    for (double v : values) s.mean += v;
    s.mean /= double(values.size());
    return s;
}

Result<Scene> loadScene(const RenderOptions& options) {
    if (options.scenePath.empty()) return builtInScene(BuiltInSceneOptions{options.builtInObjects, 1});
    auto scene = loadGltfScene(options.scenePath);
    if (!scene.ok()) return scene.error();
    if (scene.value().lights.empty()) {
        addDefaultLights(scene.value());
        scene.value().warnings.push_back("the file has no lights: added a sun, an ambient term and a point light");
    }
    return scene;
}

int run(const RenderOptions& options) {
    auto say = [&](const std::string& line) {
        if (!options.quiet) std::printf("%s\n", line.c_str());
    };
    auto sceneStart = std::chrono::steady_clock::now();
    auto scene = loadScene(options);
    if (!scene.ok()) {
        std::fprintf(stderr, "facet-render: %s\n", scene.message().c_str());
        return 1;
    }
    double sceneSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - sceneStart).count();
    for (const std::string& warning : scene.value().warnings) say("warning: " + warning);
    say("scene '" + scene.value().name + "': " + std::to_string(scene.value().draws.size()) + " draws, " +
        std::to_string(scene.value().triangleCount()) + " triangles, " +
        std::to_string(scene.value().materials.size()) + " materials, " +
        std::to_string(scene.value().lights.size()) + " lights (" + std::to_string(sceneSeconds * 1e3) + " ms)");

    std::optional<rhi::Window> window;
    if (options.window) {
        auto opened = rhi::Window::open(options.backend, options.width, options.height, "facet-render");
        if (!opened.ok()) {
            std::fprintf(stderr, "facet-render: --window: %s\n", opened.message().c_str());
            return 1;
        }
        window.emplace(std::move(opened.value()));
    }
    uint32_t backendMessages = 0;
    rhi::DeviceDesc deviceDesc;
    deviceDesc.backend = options.backend;
    deviceDesc.validation = options.validation;
    deviceDesc.window = window ? window->handle() : nullptr;
    deviceDesc.onMessage = [&](rhi::MessageSeverity severity, std::string_view message) {
        if (severity == rhi::MessageSeverity::Info) return;
        ++backendMessages;
        std::fprintf(stderr, "facet-render: %s: %.*s\n", std::string(rhi::backendName(options.backend)).c_str(),
                     int(message.size()), message.data());
    };
    auto device = rhi::createDevice(deviceDesc);
    if (!device.ok()) {
        std::fprintf(stderr, "facet-render: %s\n", device.message().c_str());
        return 1;
    }
    say("device: " + device.value()->info().deviceName + ", " + device.value()->info().apiVersion);

    int status = 0;
    {
        auto renderer = Renderer::create(*device.value(), scene.value(), options);
        if (!renderer.ok()) {
            std::fprintf(stderr, "facet-render: %s\n", renderer.message().c_str());
            return 1;
        }
        Renderer& r = *renderer.value();
        say("design '" + std::string(designName(options.design)) + "': " + std::to_string(r.design().variantCount()) +
            " pipeline variant(s), compiled in " + std::to_string(r.shaders().compileSeconds() * 1e3) +
            " ms; load " + std::to_string(r.loadSeconds() * 1e3) + " ms");
        std::vector<double> encode, submit, gpu;
        for (uint32_t frame = 0; frame < options.frames; ++frame) {
            auto timing = r.renderFrame();
            if (!timing.ok()) {
                std::fprintf(stderr, "facet-render: frame %u: %s\n", frame, timing.message().c_str());
                return 1;
            }
            encode.push_back(timing.value().encodeSeconds);
            submit.push_back(timing.value().submitToIdleSeconds);
            if (timing.value().gpuSeconds >= 0) gpu.push_back(timing.value().gpuSeconds);
            if (window) {
                Status shown = device.value()->present(r.colorTarget());
                if (!shown.ok()) {
                    std::fprintf(stderr, "facet-render: present: %s\n", shown.message().c_str());
                    return 1;
                }
                window->pollEvents();
                if (window->shouldClose()) break;
            }
        }
        const DesignCounters& c = r.design().counters();
        Stats e = statsOf(encode), s = statsOf(submit), g = statsOf(gpu);
        char line[512];
        std::snprintf(line, sizeof line,
                      "%zu frame(s): CPU encode median %.3f ms (min %.3f), submit-to-idle median %.3f ms, GPU %s; "
                      "per frame %u draws, %u pipeline binds, %u block binds, %u block uploads",
                      encode.size(), e.median * 1e3, e.minimum * 1e3, s.median * 1e3,
                      gpu.empty() ? "n/a" : (std::to_string(g.median * 1e3) + " ms").c_str(), c.draws,
                      c.pipelineBinds, c.blockBinds, c.blockCommits);
        say(line);
        if (!options.outputPath.empty()) {
            auto image = r.readColor();
            if (!image.ok()) {
                std::fprintf(stderr, "facet-render: %s\n", image.message().c_str());
                return 1;
            }
            Status written = writePng(options.outputPath, image.value());
            if (!written.ok()) {
                std::fprintf(stderr, "facet-render: %s\n", written.message().c_str());
                return 1;
            }
            say("wrote " + options.outputPath);
        }
    }
    device.value().reset();
    if (options.validation && backendMessages) {
        std::fprintf(stderr, "facet-render: the backend reported %u warning(s) or error(s)\n", backendMessages);
        status = 1;
    }
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines and errors in the order they happen, piped too
    std::vector<std::string> args(argv + 1, argv + argc);
    bool help = false;
    auto options = parseRenderOptions(args, help);
    if (help) {
        std::printf("%s", renderUsage().c_str());
        return 0;
    }
    if (!options.ok()) {
        std::fprintf(stderr, "facet-render: %s\n", options.message().c_str());
        return 2;
    }
    return run(options.value());
}
