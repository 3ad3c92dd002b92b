#pragma once
// facetc -reflection-json FILE: the program the command line names (its -entry/-stage pairs and -specialize
// arguments) compiled through the compiler API, and its reflection written as JSON (docs/reflection-json.md).
#include "Options.h"
#include "facet/common/Result.h"

namespace facet::compiler::driver {

/// Writes options.reflectionJsonFile; the error carries the diagnostics (`file:line:col: error ...`).
Status writeReflectionJson(const Options& options);

}  // namespace facet::compiler::driver
