#pragma once
// The pipeline stage of a shader entry point, one enumeration for the whole project: the compiler's IR and API,
// the glslang wrapper, the RHI and the backends all name stages with it, so no layer converts stages between
// enums of its own. It lives in common/ because it is the one thing the compiler and the RHI share without either
// depending on the other.
#include <cstdint>
#include <initializer_list>
#include <string_view>

namespace facet {

enum class ShaderStage : uint8_t { Vertex, Fragment, Compute };

/// "vertex", "fragment", "compute": the spelling of Slang's [shader("...")] attribute and of -stage.
constexpr const char* shaderStageName(ShaderStage stage) {
    switch (stage) {
        case ShaderStage::Vertex: return "vertex";
        case ShaderStage::Fragment: return "fragment";
        case ShaderStage::Compute: return "compute";
    }
    return "unknown";
}

/// The stage a [shader("...")] attribute names: the names above, and "pixel" (Slang's and HLSL's word for the
/// fragment stage). False for any other name.
constexpr bool parseShaderStage(std::string_view name, ShaderStage& out) {
    for (ShaderStage stage : {ShaderStage::Vertex, ShaderStage::Fragment, ShaderStage::Compute}) {
        if (name == shaderStageName(stage)) {
            out = stage;
            return true;
        }
    }
    if (name == "pixel") {
        out = ShaderStage::Fragment;
        return true;
    }
    return false;
}

}  // namespace facet
