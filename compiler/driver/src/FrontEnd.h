#pragma once
// What facetc runs for one input: the front end's phases in order, stopping after the one whose output
// --emit asks for. Kept apart from main() so the golden tests run exactly what the command line runs.
#include <string>

#include "Options.h"

namespace facet::compiler::driver {

struct FrontEndResult {
    bool succeeded = false;
    std::string output;       // what --emit printed
    std::string diagnostics;  // formatted, in the order reported
};

FrontEndResult runFrontEnd(const Options& options);

}  // namespace facet::compiler::driver
