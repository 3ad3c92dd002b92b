// facet-bench-rhi-draws: records and submits N draws that each bind one of 100 prebuilt blocks, the same draws
// with a fresh block allocated, filled and committed per draw, and the same draws in raw API calls (the
// floor), on every backend. Prints encode time and submit-to-idle time per frame, microseconds per draw and
// the ratios to the floor (medians over interleaved rounds, after a warm-up past the shader JIT).
#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "DrawScene.h"
#include "facet/common/Image.h"

using namespace facet;
using namespace facet::bench;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

struct Figures {
    double encodeUs, submitUs, totalUs;
};

struct Options {
    std::vector<rhi::Backend> backends{rhi::Backend::Vulkan, rhi::Backend::GlEgl, rhi::Backend::GlOsmesa};
    std::vector<uint32_t> drawCounts{1000, 10000};
    uint32_t rounds = 11;
    uint32_t warmup = 3;
};

bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
        if (arg == "--backend" && value) {
            rhi::Backend b;
            if (!rhi::parseBackend(value, b)) return false;
            if (o.backends.size() == 3 && i == 1) o.backends.clear();
            o.backends.push_back(b);
            ++i;
        } else if (arg == "--rounds" && value) {
            o.rounds = uint32_t(std::max(1, std::atoi(value)));
            ++i;
        } else if (arg == "--draws" && value) {
            o.drawCounts = {uint32_t(std::max(1, std::atoi(value)))};
            ++i;
        } else {
            return false;
        }
    }
    return true;
}

/// The image a mode rendered, to check that every mode drew the same thing.
Result<Image> readTarget(rhi::Device& device, DrawScene& scene) {
    auto bytes = device.readTexture(scene.target);
    if (!bytes.ok()) return bytes.error();
    return Image{kTargetSize, kTargetSize, std::move(bytes.value())};
}

int runBackend(rhi::Backend backend, const Options& options) {
    rhi::DeviceDesc desc;
    desc.backend = backend;
    auto device = rhi::createDevice(desc);
    if (!device.ok()) {
        std::fprintf(stderr, "%s\n", device.message().c_str());
        return 1;
    }
    rhi::Device& d = *device.value();
    auto scene = buildDrawScene(d);
    if (!scene.ok()) {
        std::fprintf(stderr, "%s\n", scene.message().c_str());
        return 1;
    }
    std::vector<Mode> modes{rhiPrebuiltMode(d, scene.value()), rhiFreshBlockMode(d, scene.value())};
    auto raw = backend == rhi::Backend::Vulkan ? rawVulkanMode(d, scene.value()) : rawGlMode(d, scene.value());
    if (!raw.ok()) {
        std::fprintf(stderr, "%s\n", raw.message().c_str());
        return 1;
    }
    modes.push_back(raw.value());
    const size_t floorIndex = modes.size() - 1;

    std::printf("\n%s: %s, %s\n", std::string(rhi::backendName(backend)).c_str(), d.info().apiVersion.c_str(),
                d.info().deviceName.c_str());
    std::printf("  %-26s %7s %14s %14s %12s %10s %10s\n", "mode", "draws", "encode us/fr", "submit us/fr",
                "us/draw", "x floor", "enc x fl");
    for (uint32_t draws : options.drawCounts) {
        std::vector<std::vector<double>> encode(modes.size()), submit(modes.size()), total(modes.size());
        std::vector<Image> images(modes.size());
        for (uint32_t round = 0; round < options.warmup + options.rounds; ++round) {
            for (size_t m = 0; m < modes.size(); ++m) {  // interleaved, so drift hits every mode alike
                // One unmeasured frame after each switch of mode absorbs what the previous mode left behind
                // (driver caches, allocator state), so a mode is measured in its own steady state.
                Result<FrameTime> frame = makeError("not run");
                for (int repeat = 0; repeat < 2; ++repeat) {
                    frame = modes[m].frame(draws);
                    if (!frame.ok()) {
                        std::fprintf(stderr, "%s: %s\n", modes[m].name.c_str(), frame.message().c_str());
                        return 1;
                    }
                }
                if (round < options.warmup) continue;
                encode[m].push_back(frame.value().encodeUs);
                submit[m].push_back(frame.value().submitUs);
                total[m].push_back(frame.value().totalUs());
                if (round + 1 == options.warmup + options.rounds) {
                    auto image = readTarget(d, scene.value());
                    if (!image.ok()) return std::fprintf(stderr, "%s\n", image.message().c_str()), 1;
                    images[m] = std::move(image.value());
                }
            }
        }
        std::vector<Figures> figures;
        for (size_t m = 0; m < modes.size(); ++m)
            figures.push_back({median(encode[m]), median(submit[m]), median(total[m])});
        for (size_t m = 0; m < modes.size(); ++m) {
            const Figures& f = figures[m];
            std::printf("  %-26s %7u %14.0f %14.0f %12.3f %10.3f %10.3f\n", modes[m].name.c_str(), draws, f.encodeUs,
                        f.submitUs, f.totalUs / draws, f.totalUs / figures[floorIndex].totalUs,
                        f.encodeUs / figures[floorIndex].encodeUs);
        }
        for (size_t m = 0; m < floorIndex; ++m) {
            ImageComparison cmp = compareImages(images[m], images[floorIndex], ImageTolerance{0, 0.0});
            if (!cmp.passes(ImageTolerance{0, 0.0}))
                std::printf("  WARNING: %s rendered a different image than the floor: %s\n", modes[m].name.c_str(),
                            cmp.summary().c_str());
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    if (!parse(argc, argv, options)) {
        std::fprintf(stderr,
                     "usage: facet-bench-rhi-draws [--backend NAME]... [--draws N] [--rounds N]\n"
                     "Default: every backend, 1000 and 10000 draws, 11 measured rounds after 3 warm-up rounds.\n");
        return 2;
    }
    // glibc's default trimming returns Mesa's per-draw allocations to the OS and faults them back in, which
    // distorts per-draw figures 10-30x between runs (platform.md pitfall 7); keep freed memory instead.
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TOP_PAD, 64 << 20);
    const char* threads = std::getenv("LP_NUM_THREADS");
    const char* cache = std::getenv("MESA_SHADER_CACHE_DISABLE");
    std::printf("facet-bench-rhi-draws: malloc trim_threshold=1 GiB, mmap_threshold=32 MiB, top_pad=64 MiB; "
                "LP_NUM_THREADS=%s; MESA_SHADER_CACHE_DISABLE=%s\n",
                threads ? threads : "(default: cores)", cache ? cache : "(unset)");
    std::printf("Frame = record + submit + wait for idle, %ux%u target, one UBO range + one texture per draw.\n"
                "Ratios: 'x floor' = frame time / raw floor frame time; 'enc x fl' = encode time / floor encode time.\n",
                kTargetSize, kTargetSize);
    int failures = 0;
    for (rhi::Backend backend : options.backends) failures += runBackend(backend, options);
    return failures ? 1 : 0;
}
