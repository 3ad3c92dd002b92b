#include "facet/render/RenderOptions.h"

#include <charconv>

namespace facet::render {

std::string_view designName(DesignKind design) {
    switch (design) {
        case DesignKind::Uber: return "uber";
        case DesignKind::Preprocessor: return "preprocessor";
        case DesignKind::Blocks: return "blocks";
        case DesignKind::Interfaces: return "interfaces";
    }
    return "?";
}

bool parseDesign(std::string_view name, DesignKind& out) {
    for (DesignKind d : {DesignKind::Uber, DesignKind::Preprocessor, DesignKind::Blocks, DesignKind::Interfaces})
        if (designName(d) == name) {
            out = d;
            return true;
        }
    return false;
}

std::string renderUsage() {
    return R"(facet-render: renders a glTF 2.0 scene (or the built-in one) with the Facet shader library.

usage: facet-render [options]
  --scene FILE.gltf|FILE.glb   the scene to render (default: the built-in procedural scene)
  --objects N                  objects in the built-in scene (default 64)
  --backend vulkan|gl-egl|gl-osmesa
                               the RHI backend (default vulkan)
  --width N, --height N        image size in pixels (default 960 x 540)
  --output FILE.png            where the last frame is written (default facet-render.png; "" for none)
  --frames N                   frames to render (default 1); the timing summary covers all of them
  --design uber|preprocessor|blocks|interfaces
                               the shading-system design (default blocks; docs/renderer.md)
  --camera N                   the scene camera to use (default: the first, else a view that frames the scene)
  --window                     show the frames in a window (needs a display; not with gl-osmesa)
  --validation                 Vulkan validation layer / GL debug output; any message fails the run
  --no-culling                 draw both faces of every triangle (single-sided glTF materials cull back faces)
  --quiet                      print only errors
  --help                       this text
)";
}

namespace {

Status parseUint(const std::string& option, const std::string& text, uint32_t min, uint32_t max, uint32_t& out) {
    uint32_t value = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value < min || value > max)
        return makeError(option + ": expected a whole number from " + std::to_string(min) + " to " +
                         std::to_string(max) + ", got '" + text + "'");
    out = value;
    return {};
}

}  // namespace

Result<RenderOptions> parseRenderOptions(const std::vector<std::string>& args, bool& help) {
    RenderOptions options;
    help = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        auto value = [&](std::string& out) -> Status {
            if (i + 1 >= args.size()) return makeError(arg + ": missing value (see --help)");
            out = args[++i];
            return {};
        };
        std::string text;
        if (arg == "--help" || arg == "-h") {
            help = true;
        } else if (arg == "--scene") {
            FACET_TRY(value(options.scenePath));
        } else if (arg == "--objects") {
            FACET_TRY(value(text));
            FACET_TRY(parseUint(arg, text, 1, 100000, options.builtInObjects));
        } else if (arg == "--backend") {
            FACET_TRY(value(text));
            if (!rhi::parseBackend(text, options.backend))
                return makeError("--backend: unknown backend '" + text + "' (vulkan, gl-egl or gl-osmesa)");
        } else if (arg == "--width") {
            FACET_TRY(value(text));
            FACET_TRY(parseUint(arg, text, 1, 16384, options.width));
        } else if (arg == "--height") {
            FACET_TRY(value(text));
            FACET_TRY(parseUint(arg, text, 1, 16384, options.height));
        } else if (arg == "--output") {
            FACET_TRY(value(options.outputPath));
        } else if (arg == "--frames") {
            FACET_TRY(value(text));
            FACET_TRY(parseUint(arg, text, 1, 1000000, options.frames));
        } else if (arg == "--design") {
            FACET_TRY(value(text));
            if (!parseDesign(text, options.design))
                return makeError("--design: unknown design '" + text + "' (uber, preprocessor, blocks or interfaces)");
        } else if (arg == "--camera") {
            FACET_TRY(value(text));
            uint32_t camera = 0;
            FACET_TRY(parseUint(arg, text, 0, 1000000, camera));
            options.camera = int32_t(camera);
        } else if (arg == "--window") {
            options.window = true;
        } else if (arg == "--validation") {
            options.validation = true;
        } else if (arg == "--no-culling") {
            options.cullFaces = false;
        } else if (arg == "--quiet") {
            options.quiet = true;
        } else {
            return makeError("unknown option '" + arg + "' (see --help)");
        }
    }
    if (options.window && options.backend == rhi::Backend::GlOsmesa)
        return makeError("--window: gl-osmesa renders off screen only; use vulkan or gl-egl");
    return options;
}

}  // namespace facet::render
