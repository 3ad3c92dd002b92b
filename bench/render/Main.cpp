// facet-bench-render: the paper's evaluation (section 7) on Vulkan and OpenGL: the three designs of the same
// shading system (uber, preprocessor, blocks) render the built-in scene at 100, 1,000 and 10,000 draws on each
// backend. Per configuration it reports the CPU time to encode a frame (everything the design does to produce
// the frame's commands: variant lookups, block filling and uploads included), submit-to-idle time (on these
// software drivers the device's work runs there), GPU time from timestamps, the time of one variant lookup, and
// the compile time of all the scene's variants. Prints a table, and writes it as JSON and as a PNG bar chart.
//
// usage: facet-bench-render [--backends vulkan,gl-egl,gl-osmesa] [--draws 100,1000,10000] [--frames N]
//                           [--warmup N] [--width W --height H] [--json FILE] [--plot FILE.png]
// --plot writes FILE.png (CPU encode time) and FILE-submit.png (submit-to-idle time).
// Medians over --frames frames (half as many at 10,000 draws) after --warmup frames (default 10 and 2).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "facet/bench/Plot.h"
#include "facet/render/BuiltInScene.h"
#include "facet/render/Renderer.h"

namespace {

using namespace facet;
using namespace facet::render;

struct Row {
    std::string backend;
    uint32_t draws = 0;
    std::string design;
    double encodeMs = 0, submitMs = 0, gpuMs = -1, lookupNs = 0, compileMs = 0, loadMs = 0;
    uint32_t variants = 0, uploadsPerFrame = 0, pipelineBinds = 0;
};

double median(std::vector<double> v) {
    if (v.empty()) return -1;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> parts;
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, ',');)
        if (!part.empty()) parts.push_back(part);
    return parts;
}

Result<Row> measure(rhi::Device& device, const Scene& scene, DesignKind design, uint32_t warmup, uint32_t frames,
                    uint32_t width, uint32_t height) {
    RenderOptions options;
    options.backend = device.backend();
    options.design = design;
    options.width = width;
    options.height = height;
    auto renderer = Renderer::create(device, scene, options);
    if (!renderer.ok()) return renderer.error();
    Renderer& r = *renderer.value();
    for (uint32_t warm = 0; warm < warmup; ++warm)
        if (auto t = r.renderFrame(); !t.ok()) return t.error();
    std::vector<double> encode, submit, gpu;
    for (uint32_t f = 0; f < frames; ++f) {
        auto t = r.renderFrame();
        if (!t.ok()) return t.error();
        encode.push_back(t.value().encodeSeconds * 1e3);
        submit.push_back(t.value().submitToIdleSeconds * 1e3);
        if (t.value().gpuSeconds >= 0) gpu.push_back(t.value().gpuSeconds * 1e3);
    }
    Row row;
    row.backend = std::string(rhi::backendName(device.backend()));
    row.draws = uint32_t(scene.draws.size());
    row.design = std::string(designName(design));
    row.encodeMs = median(encode);
    row.submitMs = median(submit);
    row.gpuMs = median(gpu);
    row.compileMs = r.shaders().compileSeconds() * 1e3;
    row.loadMs = r.loadSeconds() * 1e3;
    row.variants = r.design().variantCount();
    row.uploadsPerFrame = r.design().counters().blockCommits;
    row.pipelineBinds = r.design().counters().pipelineBinds;
    // The lookup alone: every draw's lookup, as encodeFrame does it, repeated (no clock read per lookup).
    row.lookupNs = r.design().lookupNanoseconds(std::max(1u, 100000u / row.draws));

    return row;
}

std::string json(const std::vector<Row>& rows) {
    std::string out = "[\n";
    char line[512];
    for (size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        std::snprintf(line, sizeof line,
                      "  {\"backend\": \"%s\", \"draws\": %u, \"design\": \"%s\", \"cpuEncodeMs\": %.4f, "
                      "\"submitToIdleMs\": %.4f, \"gpuMs\": %.4f, \"variantLookupNs\": %.1f, \"variants\": %u, "
                      "\"compileMs\": %.2f, \"loadMs\": %.2f, \"blockUploadsPerFrame\": %u, \"pipelineBinds\": %u}%s\n",
                      r.backend.c_str(), r.draws, r.design.c_str(), r.encodeMs, r.submitMs, r.gpuMs, r.lookupNs,
                      r.variants, r.compileMs, r.loadMs, r.uploadsPerFrame, r.pipelineBinds,
                      i + 1 < rows.size() ? "," : "");
        out += line;
    }
    return out + "]\n";
}

/// A bar chart of one figure per design, grouped by backend and draw count; false (with a message) on failure.
template <typename Metric>
bool writeChart(const std::vector<Row>& rows, const std::string& path, const std::string& title, Metric metric) {
    bench::BarChart chart;
    chart.title = title;
    chart.yLabel = "ms (log scale)";
    chart.logScale = true;
    std::map<std::string, size_t> group;
    for (const Row& r : rows) {
        std::string g = r.backend + " " + std::to_string(r.draws);
        if (!group.count(g)) {
            group[g] = chart.groups.size();
            chart.groups.push_back(g);
        }
    }
    for (const char* design : {"uber", "preprocessor", "blocks"}) {
        bench::BarSeries series{design, std::vector<double>(chart.groups.size(), 0.0)};
        for (const Row& r : rows)
            if (r.design == design) series.values[group[r.backend + " " + std::to_string(r.draws)]] = metric(r);
        chart.series.push_back(series);
    }
    if (Status s = bench::writeBarChartPng(path, chart); !s.ok()) {
        std::fprintf(stderr, "%s\n", s.message().c_str());
        return false;
    }
    std::printf("wrote %s\n", path.c_str());
    return true;
}
}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> backends = {"vulkan", "gl-egl", "gl-osmesa"};
    std::vector<uint32_t> drawCounts = {100, 1000, 10000};
    uint32_t frames = 10, warmup = 2, width = 640, height = 360;
    std::string jsonPath = "render-bench.json", plotPath = "render-bench.png";
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        std::string value = i + 1 < argc ? argv[i + 1] : "";
        if (arg == "--backends") backends = split(value), ++i;
        else if (arg == "--draws") {
            drawCounts.clear();
            for (const std::string& d : split(value)) drawCounts.push_back(uint32_t(std::stoul(d)));
            ++i;
        } else if (arg == "--frames") frames = std::max(1u, uint32_t(std::stoul(value))), ++i;
        else if (arg == "--warmup") warmup = uint32_t(std::stoul(value)), ++i;
        else if (arg == "--width") width = uint32_t(std::stoul(value)), ++i;
        else if (arg == "--height") height = uint32_t(std::stoul(value)), ++i;
        else if (arg == "--json") jsonPath = value, ++i;
        else if (arg == "--plot") plotPath = value, ++i;
        else {
            std::fprintf(stderr, "usage: facet-bench-render [--backends LIST] [--draws LIST] [--frames N] "
                                 "[--warmup N] [--width W] [--height H] [--json FILE] [--plot FILE.png]\n");
            return 2;
        }
    }
    std::vector<Row> rows;
    std::printf("%-10s %6s %-13s %10s %10s %9s %10s %8s %10s %8s\n", "backend", "draws", "design", "CPU ms",
                "submit ms", "GPU ms", "lookup ns", "variants", "compile ms", "uploads");
    for (const std::string& name : backends) {
        rhi::DeviceDesc desc;
        if (!rhi::parseBackend(name, desc.backend)) {
            std::fprintf(stderr, "unknown backend '%s'\n", name.c_str());
            return 2;
        }
        auto device = rhi::createDevice(desc);
        if (!device.ok()) {
            std::fprintf(stderr, "%s: %s\n", name.c_str(), device.message().c_str());
            return 1;
        }
        for (uint32_t draws : drawCounts) {
            Scene scene = builtInScene(BuiltInSceneOptions{draws > 1 ? draws - 1 : 1, 1});  // + the ground plane
            for (DesignKind design : {DesignKind::Uber, DesignKind::Preprocessor, DesignKind::Blocks}) {
                uint32_t n = draws >= 10000 ? std::max(1u, frames / 2) : frames;
                auto row = measure(*device.value(), scene, design, warmup, n, width, height);
                if (!row.ok()) {
                    std::fprintf(stderr, "%s %u %s: %s\n", name.c_str(), draws, std::string(designName(design)).c_str(),
                                 row.message().c_str());
                    return 1;
                }
                const Row& r = row.value();
                std::printf("%-10s %6u %-13s %10.3f %10.3f %9.3f %10.1f %8u %10.1f %8u\n", r.backend.c_str(), r.draws,
                            r.design.c_str(), r.encodeMs, r.submitMs, r.gpuMs, r.lookupNs, r.variants, r.compileMs,
                            r.uploadsPerFrame);
                std::fflush(stdout);
                rows.push_back(r);
            }
            // The paper's comparison, side by side: blocks against the other two, in this run.
            const Row& uber = rows[rows.size() - 3];
            const Row& pre = rows[rows.size() - 2];
            const Row& blocks = rows[rows.size() - 1];
            std::printf("%-10s %6u ratios: CPU blocks/uber %.3f (%.0f%% less), blocks/preprocessor %.3f; "
                        "submit-to-idle blocks/uber %.3f, blocks/preprocessor %.3f; "
                        "GPU timestamps blocks/uber %.3f, blocks/preprocessor %.3f\n",
                        name.c_str(), blocks.draws, blocks.encodeMs / uber.encodeMs,
                        100.0 * (1.0 - blocks.encodeMs / uber.encodeMs), blocks.encodeMs / pre.encodeMs,
                        blocks.submitMs / uber.submitMs, blocks.submitMs / pre.submitMs, blocks.gpuMs / uber.gpuMs,
                        blocks.gpuMs / pre.gpuMs);
        }
    }
    std::ofstream(jsonPath) << json(rows);
    std::printf("wrote %s\n", jsonPath.c_str());

    // Two charts: the CPU figure, and submit-to-idle (where these software drivers do the device's work).
    std::string submitPath = plotPath;
    const size_t dot = submitPath.rfind(".png");
    submitPath.insert(dot == std::string::npos ? submitPath.size() : dot, "-submit");
    const bool written = writeChart(rows, plotPath, "CPU time to encode a frame (median), per design",
                                    [](const Row& r) { return r.encodeMs; }) &&
                         writeChart(rows, submitPath, "Submit-to-idle time of a frame (median), per design",
                                    [](const Row& r) { return r.submitMs; });
    return written ? 0 : 1;
}

