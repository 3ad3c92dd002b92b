#pragma once
// What facetc does for one command line, apart from main() so tests run exactly what the binary runs. Every
// compile goes through one Session::compileProgram: the code, the reflection JSON and the diagnostics of a run
// come from that one program. Only --emit=tokens|preprocessed|ast take the front end alone (FrontEnd.h).
#include <string>

#include "Options.h"

namespace facet::compiler::driver {

struct FacetcResult {
    int exitCode = 0;         // 0 success, 1 the input has errors (or an output cannot be written)
    std::string output;       // what goes to stdout: text targets without -o, --emit output
    std::string diagnostics;  // what goes to stderr, formatted, warnings included
    bool succeeded() const { return exitCode == 0; }
};

FacetcResult runFacetc(const Options& options);

}  // namespace facet::compiler::driver
