#pragma once
// What both glslang clients (the Vulkan compile and the OpenGL check) need of glslang itself: the stage as
// glslang's EShLanguage. Private to facet_glslang; the rest of the project names stages with facet::ShaderStage.
#include <glslang/Public/ShaderLang.h>

#include "facet/common/ShaderStage.h"

namespace facet::glsl {

inline EShLanguage glslangLanguage(ShaderStage stage) {
    switch (stage) {
        case ShaderStage::Vertex: return EShLangVertex;
        case ShaderStage::Fragment: return EShLangFragment;
        case ShaderStage::Compute: return EShLangCompute;
    }
    return EShLangVertex;
}

}  // namespace facet::glsl
