// facetc: the Facet compiler's command line. Reads a .slang file, runs the front end and prints every
// diagnostic to stderr; the exit code is 0 only when there is no error. -target emits GLSL (Vulkan or GL
// flavour) or SPIR-V for each -entry (EmitTarget.cpp).
#include <cstdio>
#include <string>
#include <vector>

#include "FrontEnd.h"
#include "Options.h"
#include "WriteReflection.h"

using namespace facet::compiler;
using namespace facet::compiler::driver;

int main(int argc, char** argv) {
    std::vector<std::string> arguments(argv + 1, argv + argc);
    auto options = parseOptions(arguments);
    if (!options.ok()) {
        std::fprintf(stderr, "facetc: error: %s\n", options.message().c_str());
        return 2;
    }
    if (options.value().help) {
        std::fputs(usageText().c_str(), stdout);
        return 0;
    }
    if (options.value().version) {
        std::puts("facetc 0.1 (Facet shading compiler; Slang-compatible HLSL dialect)");
        return 0;
    }
    FrontEndResult result = runFrontEnd(options.value());
    std::fputs(result.diagnostics.c_str(), stderr);
    std::fputs(result.output.c_str(), stdout);
    if (!result.succeeded) return 1;
    if (!options.value().reflectionJsonFile.empty()) {
        facet::Status written = writeReflectionJson(options.value());
        if (!written.ok()) {
            std::fprintf(stderr, "%s\n", written.message().c_str());
            return 1;
        }
    }
    return 0;
}
