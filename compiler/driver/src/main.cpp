// facetc: the Facet compiler's command line (Options.h lists the options, Facetc.h what a run does). Prints
// the program's output to stdout and every diagnostic to stderr; exits 0 without errors, 1 when the input has
// errors, 2 for a bad command line.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "Facetc.h"
#include "Options.h"

using namespace facet::compiler::driver;

int main(int argc, char** argv) {
    try {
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
        FacetcResult result = runFacetc(options.value());
        std::fputs(result.diagnostics.c_str(), stderr);
        std::fputs(result.output.c_str(), stdout);
        return result.exitCode;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "facetc: internal compiler error: %s (please report it)\n", e.what());
        return 1;
    }
}
