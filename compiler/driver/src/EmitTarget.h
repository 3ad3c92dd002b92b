#pragma once
// facetc -target: code generation for the -entry points of a checked module, kept out of FrontEnd.cpp.
#include <string>
#include <vector>

#include "Options.h"
#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/sema/SemanticChecker.h"

namespace facet::compiler::driver {

/// Lowers `modules` (ModuleFinder::dependencyOrder of the main module), lays out the program's parameters
/// (globals of every module in that order, then each entry's
/// uniform parameters), specializes each -entry with `args` and emits the target. SPIR-V goes through
/// glslang and spirv-val. Output goes to -o (several entries: the entry's name before the extension,
/// `out.vsMain.spv`); without -o, text targets are returned for stdout. Problems are diagnostics.
std::string emitTarget(const Options& options, const std::vector<ast::ModuleDecl*>& modules,
                       const std::vector<ast::GenericArg>& args, SemanticChecker& checker, DiagnosticSink& diagnostics);

}  // namespace facet::compiler::driver
