// Paths of the library's modules and the preprocessor design's prelude.
#include "facet/shaderlib/ShaderLibrary.h"

#include <fstream>
#include <sstream>

namespace facet::shaderlib {

std::string shaderLibraryRoot() { return FACET_SHADERLIB_DIR; }

std::vector<std::string> shaderLibrarySearchPaths() {
    const std::string root = shaderLibraryRoot();
    return {root + "/brdf", root + "/materials", root + "/lights", root + "/scene", root + "/designs"};
}

std::string forwardDesignPath() { return shaderLibraryRoot() + "/scene/forward.slang"; }
std::string uberDesignPath() { return shaderLibraryRoot() + "/designs/uber.slang"; }
std::string preprocessorDesignPath() { return shaderLibraryRoot() + "/designs/preprocessor.slang"; }

std::string standardMaterialType(uint32_t features) {
    return "StandardMaterialT<" + std::to_string(features & kAllStandardFeatures) + ">";
}

std::string preprocessorPrelude(std::string_view materialType, std::string_view lightEnvironment, bool useQuadLights) {
    std::string prelude;
    prelude += "#define MATERIAL_TYPE " + std::string(materialType) + "\n";
    prelude += "#define LIGHT_ENV_TYPE " + std::string(lightEnvironment) + "\n";
    if (useQuadLights) prelude += "#define USE_QUAD_LIGHTS 1\n";
    return prelude;
}

Result<std::string> preprocessorSource(std::string_view materialType, std::string_view lightEnvironment,
                                       bool useQuadLights) {
    const std::string path = preprocessorDesignPath();
    std::ifstream file(path, std::ios::binary);
    if (!file) return makeError("cannot read the preprocessor design '" + path + "'");
    std::ostringstream text;
    text << file.rdbuf();
    // A #line would keep diagnostics on the file's own lines; the prelude's few lines are simply counted in.
    return preprocessorPrelude(materialType, lightEnvironment, useQuadLights) + text.str();
}

}  // namespace facet::shaderlib
