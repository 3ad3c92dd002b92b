#include "GlFunctions.h"

#include <string>

namespace facet::rhi::gl {

Status GlFunctions::load(GlGetProcAddress getProcAddress, const char* platform) {
    // Some loaders (glvnd's eglGetProcAddress) return stubs even for unknown names, so a non-null pointer does
    // not prove support; the device checks the GL version (4.5 core) right after loading for that reason.
#define FACET_GL_LOAD(type, name)                              \
    name = reinterpret_cast<type>(getProcAddress("gl" #name)); \
    if (!name) return makeError(std::string(platform) + ": GL entry point gl" #name " is missing");
    FACET_GL_FUNCTIONS(FACET_GL_LOAD)
#undef FACET_GL_LOAD
    return {};
}

}  // namespace facet::rhi::gl
