#pragma once
// facetc --emit=tokens|preprocessed|ast: the front end's phases in order, stopping after the one whose output
// --emit asks for. Everything else facetc does goes through the Session (Facetc.h).
#include <string>

#include "Options.h"

namespace facet::compiler::driver {

struct FrontEndResult {
    bool succeeded = false;
    std::string output;       // what --emit printed
    std::string diagnostics;  // formatted, in the order reported
};

/// Runs the front end on options.inputFiles[0] (exactly one input).
FrontEndResult runFrontEnd(const Options& options);

}  // namespace facet::compiler::driver
