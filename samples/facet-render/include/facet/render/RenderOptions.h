#pragma once
// What one run of the renderer is asked to do: scene, backend, image size, design, camera, frames. Parsed from
// facet-render's command line (parseRenderOptions) and built directly by tests and benchmarks.
#include <cstdint>
#include <string>
#include <vector>

#include "facet/common/Result.h"
#include "facet/rhi/Types.h"

namespace facet::render {

/// The three shading-system designs compared by the paper's evaluation (docs/renderer.md).
enum class DesignKind : uint8_t {
    Uber,          // one shader, tagged-union lights, dynamic material layers, one block filled per draw
    Preprocessor,  // #define/typedef-pasted variants in a string-keyed cache, parameters at global scope
    Blocks,        // generics + parameter blocks: blocks built once, variants looked up by type IDs
    Interfaces,    // Blocks with the material and lights as interface-typed ParameterBlock globals
};
std::string_view designName(DesignKind design);
bool parseDesign(std::string_view name, DesignKind& out);

struct RenderOptions {
    std::string scenePath;             // empty: the built-in procedural scene
    uint32_t builtInObjects = 64;      // objects in the built-in scene
    rhi::Backend backend = rhi::Backend::Vulkan;
    uint32_t width = 960;
    uint32_t height = 540;
    std::string outputPath = "facet-render.png";  // empty: no image written
    uint32_t frames = 1;
    DesignKind design = DesignKind::Blocks;
    bool window = false;
    int32_t camera = -1;               // index into the scene's cameras; -1: the first, or a default view
    bool validation = false;           // Vulkan validation layer / GL debug output; any message fails the run
    bool cullFaces = true;             // false: no face culling at all (debugging; the culling test's baseline)
    bool quiet = false;                // no progress lines (tests, benchmarks)
};

/// Parses argv (without argv[0]). Returns an error naming the bad option; `help` is set for --help.
Result<RenderOptions> parseRenderOptions(const std::vector<std::string>& args, bool& help);
/// The --help text.
std::string renderUsage();

}  // namespace facet::render
